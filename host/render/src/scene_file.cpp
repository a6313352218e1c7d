#include "rv/render/scene_file.hpp"

#include <cmath>

#include "rv/core/toml_reader.hpp"
#include "scene_file_composite.hpp"

namespace rv::render {
namespace {
namespace fs = std::filesystem;

fs::path resolve(const fs::path& base, const std::string& value) {
  const fs::path p(value);
  return p.is_absolute() ? p : base / p;
}

Vec3 read_vec3(const TomlTable& table, std::string_view key) {
  const auto values = table.required<std::vector<double>>(key);
  if (values.size() != 3)
    table.fail(key, "bad vector", "three numbers [x, y, z]",
               std::to_string(values.size()) + " numbers");
  return {values[0], values[1], values[2]};
}

std::optional<Vec3> optional_vec3(const TomlTable& table, std::string_view key) {
  if (!table.contains(key))
    return std::nullopt;
  return read_vec3(table, key);
}

std::map<std::string, std::string> read_string_map(const TomlTable& table) {
  std::map<std::string, std::string> out;
  for (const auto& key : table.keys())
    out[key] = table.required<std::string>(key);
  return out;
}

VehicleSpec read_vehicle(const TomlTable& t, const fs::path& base) {
  VehicleSpec v;
  const auto mesh = t.optional<std::string>("mesh");
  const auto builtin = t.optional<std::string>("builtin");
  if (mesh && builtin)
    t.fail("builtin", "give either a mesh file or a built-in model", "one of 'mesh', 'builtin'");
  if (!mesh && !builtin)
    t.fail("mesh", "no vehicle", "a mesh file (OBJ, PLY, glTF) or builtin = \"tank\"");
  if (mesh) {
    v.mesh = resolve(base, *mesh);
    t.forbid("triangles", "only the built-in model is generated at a chosen size");
  } else {
    if (*builtin != "tank")
      t.fail("builtin", "unknown built-in model", "\"tank\"", quote_for_message(*builtin));
    v.builtin_triangles =
        static_cast<std::size_t>(t.optional_int("triangles", 20000, 100, 100'000'000));
  }
  v.position_m = optional_vec3(t, "position_m").value_or(Vec3{});
  v.heading_deg = t.optional_double("heading_deg", 0.0, NumberRange::closed(-360, 360, "deg"));
  if (const auto coatings = t.optional_table("coatings"))
    v.coatings = read_string_map(*coatings);
  if (const auto c = t.optional_table("camouflage")) {
    CamouflageSpec spec;
    spec.materials = c->required<std::vector<std::string>>("materials");
    spec.coatings = c->required<std::vector<std::string>>("coatings");
    if (spec.coatings.empty() || spec.coatings.size() > 256)
      c->fail("coatings", "bad coating list", "1 to 256 coating names (texel value 0, 1, …)");
    const std::string map = c->optional<std::string>("map", "builtin");
    if (map != "builtin") {
      spec.map = resolve(base, map);
      c->forbid("size_px", "only the built-in pattern is generated");
      c->forbid("seed", "only the built-in pattern is generated");
    } else {
      spec.builtin_size_px = static_cast<std::size_t>(c->optional_int("size_px", 512, 16, 8192));
      spec.builtin_seed = static_cast<std::uint64_t>(c->optional_int("seed", 1, 0, 1'000'000'000));
    }
    for (const auto& material : spec.materials)
      if (v.coatings.count(material) != 0)
        c->fail(
            "materials",
            "material '" + material + "' has a coating in [vehicle.coatings] and a camouflage map",
            "each material in one of the two");
    v.camouflage = std::move(spec);
  }
  if (const auto temps = t.optional_table("temperature_k"))
    for (const auto& key : temps->keys())
      v.material_temperature_k[key] = temps->required_double(key, NumberRange::positive(6000, "K"));
  if (const auto file = t.optional<std::string>("temperature_file")) {
    if (!v.material_temperature_k.empty())
      t.fail("temperature_file", "temperatures given twice",
             "either [vehicle.temperature_k] or temperature_file");
    v.temperature_file = resolve(base, *file);
  }
  return v;
}

CameraSpec read_camera(const TomlTable& t) {
  CameraSpec c;
  c.position_m = read_vec3(t, "position_m");
  c.look_at_m = read_vec3(t, "look_at_m");
  c.up = optional_vec3(t, "up").value_or(Vec3{0, 0, 1});
  c.fov_deg = t.required_double("fov_deg", NumberRange{0.0, 179.0, true, true, "deg"});
  c.width_px = static_cast<std::size_t>(t.required_int("width_px", 1, 16384));
  c.height_px = static_cast<std::size_t>(t.required_int("height_px", 1, 16384));
  if (!(norm(c.look_at_m - c.position_m) > 0))
    t.fail("look_at_m", "the camera looks at its own position", "another point");
  return c;
}

LwirSpec read_lwir(const TomlTable& t, const fs::path& base) {
  LwirSpec l;
  l.lower_um = t.required_double("lower_um", NumberRange::closed(3, 14, "um"));
  l.upper_um = t.required_double("upper_um", NumberRange::closed(3, 14, "um"));
  if (!(l.upper_um > l.lower_um))
    t.fail("upper_um", "empty band", "upper_um > lower_um");
  const auto map = t.optional<std::string>("sky_map");
  l.sky_temperature_k = t.optional_double("sky_temperature_k", NumberRange::positive(6000, "K"));
  if (map && l.sky_temperature_k)
    t.fail("sky_temperature_k", "the LWIR field given twice",
           "either sky_map or sky_temperature_k");
  if (!map && !l.sky_temperature_k)
    t.fail("sky_map", "no LWIR field", "sky_map (rview lwir stitch) or sky_temperature_k");
  if (map) {
    l.sky_map = resolve(base, *map);
    t.forbid("ground_temperature_k", "the LWIR map holds the ground");
  } else {
    l.ground_temperature_k =
        t.optional_double("ground_temperature_k", NumberRange::positive(6000, "K"));
  }
  return l;
}

RenderSettings read_settings(const TomlTable& t, bool& interreflection) {
  RenderSettings s;
  s.mode = t.optional_choice("mode", "sampled", {"sampled", "reference"}) == "reference"
               ? RenderMode::reference
               : RenderMode::sampled;
  const std::optional<std::int64_t> spp = t.optional_int("spp", 1, 1 << 20);
  s.time_limit_s = t.optional_double("time_s", NumberRange::positive(1e7, "s"));
  s.target_error = t.optional_double("target_error", NumberRange{0.0, 1.0, true, false, ""});
  // A time or an error asked for decides, not the default sample count: the cap is lifted
  // unless spp is given too (as on the command line).
  s.max_spp =
      spp ? static_cast<std::size_t>(*spp)
          : (s.time_limit_s || s.target_error ? kLiftedSampleCap : RenderSettings{}.max_spp);
  s.threads = static_cast<unsigned>(t.optional_int("threads", 0, 0, 1024));
  s.seed = static_cast<std::uint64_t>(t.optional_int("seed", 0, 0, 1'000'000'000));
  s.control_variate = t.optional<bool>("control_variate", true);
  s.reference_map_height =
      static_cast<std::size_t>(t.optional_int("reference_map_height", 64, 2, 4096));
  s.reference_sun_rings =
      static_cast<std::size_t>(t.optional_int("reference_sun_rings", 32, 1, 1024));
  s.reference_pixel_grid =
      static_cast<std::size_t>(t.optional_int("reference_pixel_grid", 1, 1, 16));
  interreflection = t.optional<bool>("interreflection", false);
  if (interreflection && s.mode == RenderMode::reference)
    t.fail("interreflection", "the reference quadrature computes direct light only",
           "false with mode = \"reference\"");
  return s;
}

SceneDescription read_scene(const TomlTable& root, const fs::path& path, const fs::path& base) {
  SceneDescription scene;
  scene.file = path;
  scene.bundle = resolve(base, root.required<std::string>("bundle"));
  if (const auto c = root.optional<std::string>("coatings"))
    scene.coatings = resolve(base, *c);
  if (const auto c = root.optional<std::string>("colour_calibration"))
    scene.colour_calibration = resolve(base, *c);
  scene.vehicle = read_vehicle(root.table("vehicle"), base);
  if (const auto composite = root.optional_table("composite")) {
    root.forbid("camera", "with [composite] the camera is the bundle's at-range camera");
    root.table("vehicle").forbid(
        "position_m",
        "with [composite] the placement (pixel + range_m, or latitude/longitude) puts the vehicle");
    scene.composite = read_composite(*composite, base);
  } else {
    scene.camera = read_camera(root.table("camera"));
  }
  if (const auto bands = root.optional_table("bands")) {
    scene.visible_bands = bands->optional<std::vector<std::string>>("visible");
    if (const auto lwir = bands->optional_table("lwir"))
      scene.lwir = read_lwir(*lwir, base);
  }
  if (const auto render = root.optional_table("render"))
    scene.settings = read_settings(*render, scene.interreflection);
  if (scene.visible_bands && scene.visible_bands->empty() && !scene.lwir)
    root.fail("bands", "nothing to render", "visible bands or [bands.lwir]");
  root.finish();
  return scene;
}
}  // namespace

SceneDescription read_scene_file(const fs::path& path) {
  return read_scene(TomlTable::parse_file(path), path, path.parent_path());
}

SceneDescription read_scene_text(std::string_view text, const std::string& display_name,
                                 const fs::path& base_dir) {
  return read_scene(TomlTable::parse_string(text, display_name), display_name, base_dir);
}

}  // namespace rv::render
