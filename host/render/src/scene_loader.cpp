#include "rv/render/scene_loader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

#include "rv/brdf/coating_database.hpp"
#include "rv/bundle/bundle_reader.hpp"
#include "rv/core/angles.hpp"
#include "rv/core/data_path.hpp"
#include "rv/core/error.hpp"
#include "rv/geometry/coating_map.hpp"
#include "rv/geometry/mesh_io.hpp"
#include "rv/geometry/ray_scene.hpp"
#include "rv/geometry/rigid_transform.hpp"
#include "rv/geometry/tank_model.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/image/sidecar.hpp"
#include "rv/sphere/sphere_map.hpp"
#include "rv/thermal/planck.hpp"

namespace rv::render {
namespace {
namespace fs = std::filesystem;
constexpr const char* kLwirBand = "LWIR";
constexpr const char* kLwirUnit = "W m-2 sr-1";
constexpr std::size_t kUniformFieldHeight = 32;

// Per-triangle or per-vertex temperatures: a CSV with a header line "temperature_k" and one
// value per line.
std::vector<double> read_temperature_file(const fs::path& path) {
  std::ifstream in(path);
  if (!in)
    throw Error({.file = path.string()}, "cannot open the temperature file");
  std::string line;
  std::getline(in, line);
  if (line.rfind("temperature_k", 0) != 0)
    throw Error(
        {.file = path.string(), .line = 1, .expected = "the header 'temperature_k'", .got = line},
        "bad temperature file");
  std::vector<double> values;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty())
      continue;
    std::size_t used = 0;
    double t = 0;
    try {
      t = std::stod(line, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || !(t > 0 && t <= 6000))
      throw Error({.file = path.string(),
                   .line = number,
                   .expected = "a temperature in (0, 6000] K",
                   .got = line},
                  "bad temperature");
    values.push_back(t);
  }
  return values;
}

struct BundleFacts {
  std::vector<std::string> bands;
  std::vector<brdf::BandSpec> specs;  // per bundle band
  Vec3 sun_direction{0, 0, 1};
  double sun_zenith_deg = 0;
  std::optional<double> sun_radius_deg;
  std::vector<double> sun_radiance;  // per bundle band, when the bundle filled the disk
  fs::path sky;
  image::RadianceImage sky_map;  // sky.exr as read_bundle validated it
};

// plan_only: the sky map's header is checked, its pixels are neither read nor kept.
BundleFacts read_bundle_facts(const fs::path& dir, bool plan_only) {
  BundleFacts f;
  const bundle::BundleSummary summary =
      plan_only ? bundle::read_bundle(dir, nullptr, bundle::SkyCheck::header)
                : bundle::read_bundle(dir, &f.sky_map);  // validated
  f.bands = summary.bands;
  f.sky = summary.sky;
  f.sun_zenith_deg = summary.sun_zenith_deg;
  const double z = summary.sun_zenith_deg * kRadiansPerDegree,
               a = summary.sun_azimuth_deg * kRadiansPerDegree;
  f.sun_direction = {std::sin(z) * std::sin(a), std::sin(z) * std::cos(a), std::cos(z)};
  for (std::size_t k = 0; k < summary.bands.size(); ++k) {
    brdf::BandSpec spec;
    spec.name = summary.bands[k];
    spec.weight_wavelength_nm = summary.responses[k].wavelength_nm;
    spec.weight = summary.responses[k].response;
    spec.lower_nm = spec.weight_wavelength_nm.front();
    spec.upper_nm = spec.weight_wavelength_nm.back();
    f.specs.push_back(std::move(spec));
  }
  if (summary.filled_sun) {
    f.sun_radius_deg = summary.filled_sun->angular_radius_deg;
    f.sun_radiance = summary.filled_sun->mean_radiance;
  }
  return f;
}

// The temperature file's values, one per triangle or one per vertex of `mesh`, else rv::Error.
std::vector<double> temperatures_for(const geometry::Mesh& mesh, const fs::path& file) {
  auto values = read_temperature_file(file);
  if (values.size() != mesh.triangle_count() && values.size() != mesh.positions_m.size())
    throw Error(
        {.file = file.string(),
         .expected = std::to_string(mesh.triangle_count()) + " (one per triangle) or " +
                     std::to_string(mesh.positions_m.size()) + " (one per vertex) temperatures",
         .got = std::to_string(values.size())},
        "wrong number of temperatures");
  return values;
}

// Every coating the scene names is in the database; else one sentence naming the key, the
// database as a user knows it and the names it holds.
void check_coating_names(const SceneDescription& d, const brdf::CoatingDatabase& database) {
  const auto check = [&](const std::string& name, const std::string& field) {
    if (database.contains(name))
      return;
    std::string known;
    for (const auto& n : database.names())
      known += (known.empty() ? "" : ", ") + n;
    const std::string which =
        d.coatings.empty() ? "the built-in coatings database (calib/data/coatings/default.toml)"
                           : d.coatings.string();
    throw Error({.file = d.file.string(),
                 .field = field,
                 .expected = "a coating of " + which + ": " + known,
                 .got = name},
                "unknown coating");
  };
  for (const auto& [material, name] : d.vehicle.coatings)
    check(name, "vehicle.coatings." + material);
  if (d.vehicle.camouflage)
    for (const auto& name : d.vehicle.camouflage->coatings)
      check(name, "vehicle.camouflage.coatings");
}

std::string kelvin(double t) {
  std::ostringstream out;
  out << t << " K";
  return out.str();
}

image::RadianceImage uniform_lwir_map(double sky_k, double ground_k,
                                      const thermal::WavelengthBand& band) {
  const auto grid = sphere::LatLongGrid::with_height(kUniformFieldHeight);
  image::RadianceImage map(grid.width(), grid.height(), {{.name = kLwirBand, .unit = kLwirUnit}});
  const auto sky = static_cast<float>(thermal::band_radiance_w_m2_sr(band, sky_k));
  const auto ground = static_cast<float>(thermal::band_radiance_w_m2_sr(band, ground_k));
  auto& plane = map.plane(std::string_view(kLwirBand));
  for (std::size_t y = 0; y < grid.height(); ++y)
    for (std::size_t x = 0; x < grid.width(); ++x)
      plane[y * grid.width() + x] = y < grid.height() / 2 ? sky : ground;
  return map;
}
}  // namespace

nlohmann::json ScenePlan::to_json() const {
  nlohmann::json computed = nlohmann::json::array(), left_out = nlohmann::json::array();
  for (const auto& e : entries)
    (e.computed ? computed : left_out).push_back({{"stage", e.stage}, {"reason", e.reason}});
  return {{"bands", bands}, {"computed", computed}, {"left_out", left_out}};
}

std::string ScenePlan::to_text() const {
  std::ostringstream out;
  if (!bands.empty()) {
    out << "bands: ";
    for (std::size_t i = 0; i < bands.size(); ++i)
      out << (i ? ", " : "") << bands[i];
    out << '\n';
  }
  out << "computed:\n";
  for (const auto& e : entries)
    if (e.computed)
      out << "  " << e.stage << ": " << e.reason << '\n';
  out << "left out:\n";
  for (const auto& e : entries)
    if (!e.computed)
      out << "  " << e.stage << ": " << e.reason << '\n';
  return out.str();
}

struct LoadedScene::State {
  SceneDescription description;
  ScenePlan plan;
  nlohmann::json facts = nlohmann::json::object();
  geometry::Mesh mesh;  // in the vehicle's own frame
  geometry::RigidTransform to_world;
  std::unique_ptr<geometry::RayScene> rays;
  std::vector<std::unique_ptr<brdf::Brdf>> coatings;
  std::vector<const brdf::Brdf*> triangle_coating;  // null where the camouflage map decides
  std::optional<geometry::CoatingMap> camouflage;
  std::vector<const brdf::Brdf*> camouflage_coatings;
  std::optional<EnvironmentLight> visible_field, lwir_field;
  std::optional<ThermalEmission> emission;
  std::optional<PinholeCamera> camera;
  RenderScene scene;
  bool loaded = false;
};

LoadedScene::LoadedScene() : state_(std::make_unique<State>()) {}
LoadedScene::~LoadedScene() = default;
const ScenePlan& LoadedScene::plan() const noexcept {
  return state_->plan;
}
const SceneDescription& LoadedScene::description() const noexcept {
  return state_->description;
}
const nlohmann::json& LoadedScene::facts() const noexcept {
  return state_->facts;
}
const EnvironmentLight* LoadedScene::visible_field() const noexcept {
  return state_->visible_field ? &*state_->visible_field : nullptr;
}
const RenderScene& LoadedScene::scene() const {
  if (!state_->loaded)
    throw Error("render: the scene was only planned, not loaded");
  return state_->scene;
}
const PinholeCamera& LoadedScene::camera() const {
  if (!state_->loaded)
    throw Error("render: the scene was only planned, not loaded");
  return *state_->camera;
}

std::unique_ptr<LoadedScene> LoadedScene::load(const SceneDescription& d, bool plan_only,
                                               bool check_inputs) {
  std::unique_ptr<LoadedScene> loaded(new LoadedScene());
  State& s = *loaded->state_;
  s.description = d;
  ScenePlan& plan = s.plan;
  const std::string scene_file = d.file.string();

  // Bands.
  BundleFacts bundle = read_bundle_facts(d.bundle, plan_only && !check_inputs);
  std::vector<std::size_t> visible;  // indices into bundle.bands
  if (d.visible_bands) {
    for (const auto& name : *d.visible_bands) {
      const auto it = std::find(bundle.bands.begin(), bundle.bands.end(), name);
      if (it == bundle.bands.end())
        throw Error({.file = scene_file,
                     .field = "bands.visible",
                     .expected = "bands of the bundle",
                     .got = name},
                    "the bundle has no such band");
      visible.push_back(static_cast<std::size_t>(it - bundle.bands.begin()));
    }
  } else {
    for (std::size_t i = 0; i < bundle.bands.size(); ++i)
      visible.push_back(i);
  }
  std::vector<brdf::BandSpec> specs;
  for (const std::size_t i : visible) {
    plan.bands.push_back(bundle.bands[i]);
    specs.push_back(bundle.specs[i]);
  }
  for (const auto& name : bundle.bands)
    if (std::find(plan.bands.begin(), plan.bands.end(), name) == plan.bands.end())
      plan.entries.push_back({"band " + name, false, "not requested in [bands] visible"});
  if (!visible.empty())
    plan.entries.push_back(
        {"visible bands", true, "lit by the bundle's sky map " + bundle.sky.filename().string()});
  std::optional<thermal::WavelengthBand> lwir_band;
  if (d.lwir) {
    lwir_band = thermal::WavelengthBand{d.lwir->lower_um * 1000.0, d.lwir->upper_um * 1000.0};
    plan.bands.push_back(kLwirBand);
    specs.push_back(
        {.name = kLwirBand, .lower_nm = lwir_band->lower_nm, .upper_nm = lwir_band->upper_nm});
    plan.entries.push_back(
        {"LWIR band", true,
         d.lwir->sky_map.empty()
             ? "reflected field: a uniform sky of " + kelvin(*d.lwir->sky_temperature_k) +
                   " and ground of " +
                   kelvin(d.lwir->ground_temperature_k.value_or(*d.lwir->sky_temperature_k))
             : "reflected field: the LWIR map " + d.lwir->sky_map.filename().string()});
  } else {
    plan.entries.push_back({"LWIR band", false, "no [bands.lwir] in the scene file"});
  }

  // The sun.
  const bool sun_up = bundle.sun_zenith_deg < 90.0 + bundle.sun_radius_deg.value_or(0.27);
  const bool analytic_sun = !visible.empty() && bundle.sun_radius_deg.has_value() && sun_up;
  if (visible.empty())
    plan.entries.push_back({"sun disk", false, "no visible band rendered"});
  else if (!sun_up)
    plan.entries.push_back({"sun disk", false, "the sun is below the horizon"});
  else if (!analytic_sun)
    plan.entries.push_back({"sun disk", false,
                            "the bundle did not fill the sun (nothing saturated): the measured "
                            "pixels stay in the map"});
  else
    plan.entries.push_back(
        {"sun disk", true,
         "analytic disk of the bundle's radius and radiance, taken out of the map"});
  // In 8–12 µm the sun's disk (a 5778 K blackbody over 6.8e-5 sr) gives ~1 W m⁻², against
  // ~70 W m⁻² of a 240 K sky; reflected by a paint of ρ ≤ 0.1 it is ~0.1 % of the paint's own
  // emission at 300 K (under 0.1 K).
  if (d.lwir)
    plan.entries.push_back(
        {"sun disk (LWIR)", false,
         "not modelled in the LWIR band: its reflection is ~0.1 % of a paint's own emission"});

  // Geometry.
  if (d.vehicle.mesh.empty()) {
    const auto subdivisions = geometry::tank_subdivisions_for(d.vehicle.builtin_triangles);
    s.mesh = geometry::make_tank_model({.subdivisions = subdivisions});
  } else {
    s.mesh = geometry::load_mesh(d.vehicle.mesh);
  }
  // The mesh keeps its own frame (its float vertices as precise as at the origin); the
  // placement in the world is a rigid transform in double that the ray queries apply
  // (rigid_transform.hpp): a vehicle kilometres out renders as one at the origin.
  s.to_world =
      geometry::RigidTransform::heading_placement(d.vehicle.position_m, d.vehicle.heading_deg);
  std::size_t facing_ground = 0;
  for (std::size_t t = 0; t < s.mesh.triangle_count(); ++t) {
    const auto& tri = s.mesh.triangles[t];
    const auto p = [&](int k) {
      const auto& v = s.mesh.positions_m[tri[static_cast<std::size_t>(k)]];
      return Vec3{v[0], v[1], v[2]};
    };
    const Vec3 n = s.to_world.direction_to_world(cross(p(1) - p(0), p(2) - p(0)));
    const double length = norm(n);
    // A facet's hemisphere reaches below the horizon unless it faces straight up.
    if (length > 0 && n.z / length < 1.0 - 1e-9)
      ++facing_ground;
  }
  {
    Vec3 lower{1e300, 1e300, 1e300}, upper{-1e300, -1e300, -1e300};
    for (const auto& v : s.mesh.positions_m) {
      const Vec3 w = s.to_world.point_to_world({v[0], v[1], v[2]});
      lower = {std::min(lower.x, w.x), std::min(lower.y, w.y), std::min(lower.z, w.z)};
      upper = {std::max(upper.x, w.x), std::max(upper.y, w.y), std::max(upper.z, w.z)};
    }
    s.facts["bounds_m"] = {{"lower", {lower.x, lower.y, lower.z}},
                           {"upper", {upper.x, upper.y, upper.z}}};
  }
  s.facts["triangles"] = s.mesh.triangle_count();
  s.facts["materials"] = s.mesh.materials;
  if (!visible.empty()) {
    if (facing_ground > 0)
      plan.entries.push_back({"ground hemisphere", true,
                              std::to_string(facing_ground) + " of " +
                                  std::to_string(s.mesh.triangle_count()) +
                                  " facets see below the horizon"});
    else
      plan.entries.push_back({"ground hemisphere", false,
                              "no facet sees below the horizon: the map's ground is not loaded"});
  }

  // Temperatures and emission.
  const bool temperatures =
      !d.vehicle.material_temperature_k.empty() || !d.vehicle.temperature_file.empty();
  if (!d.lwir)
    plan.entries.push_back(
        {"thermal emission", false,
         temperatures ? "temperatures given but no LWIR band rendered" : "no LWIR band rendered"});
  else if (!temperatures)
    plan.entries.push_back({"thermal emission", false,
                            "no temperatures given ([vehicle.temperature_k] or temperature_file): "
                            "the LWIR image shows reflected field only"});
  else
    plan.entries.push_back(
        {"thermal emission", true, "ε(θ) B(T) with ε = 1 − directional-hemispherical reflectance"});
  plan.entries.push_back({"interreflection", d.interreflection,
                          d.interreflection ? "one bounce between vehicle parts"
                                            : "off (render.interreflection = false, as the seed)"});
  plan.entries.push_back({"mode", true,
                          d.settings.mode == RenderMode::reference
                              ? "reference quadrature (deterministic)"
                              : "sampled (MIS of map, sun and BRDF)"});
  const auto has = [&](const char* band) {
    return std::find(plan.bands.begin(), plan.bands.end(), band) != plan.bands.end();
  };
  if (!(has("R") && has("G") && has("B")))
    plan.entries.push_back(
        {"sRGB picture", false, "the rendered bands are not R, G and B (radiance EXR only)"});
  else
    plan.entries.push_back(
        {"sRGB through the colour calibration", !d.colour_calibration.empty(),
         d.colour_calibration.empty()
             ? "no colour_calibration in the scene file: the PNG maps R, G, B to sRGB directly"
             : d.colour_calibration.filename().string()});
  if (d.composite)
    plan.entries.push_back(
        {"insertion into the at-range image", true,
         "[composite]: the vehicle on the at-range camera, inserted into the bundle's photograph"});
  else
    plan.entries.push_back({"insertion into the at-range image", false,
                            "no [composite] table: the render stands alone"});
  s.facts["sun"] = {{"zenith_deg", bundle.sun_zenith_deg}, {"analytic_disk", analytic_sun}};
  if (plan_only) {
    // The checked plan (rview render --plan): every input the render would refuse, refused
    // now — the sky map's pixels (read above), the coating names, the temperature file and the
    // LWIR map — without instantiating a coating or building the BVH.
    if (check_inputs) {
      check_coating_names(
          d, brdf::CoatingDatabase::load(d.coatings.empty() ? data_file("coatings/default.toml")
                                                            : d.coatings));
      if (d.lwir && temperatures && d.vehicle.material_temperature_k.empty())
        (void)temperatures_for(s.mesh, d.vehicle.temperature_file);
      if (d.lwir && !d.lwir->sky_map.empty()) {
        const image::RadianceImage map = image::read_exr(d.lwir->sky_map);
        sphere::check_sphere_map(map, d.lwir->sky_map.string());
      }
    }
    return loaded;
  }

  // Coatings: one Brdf per coating name used (every name checked first, as the checked plan does).
  const fs::path db_path = d.coatings.empty() ? data_file("coatings/default.toml") : d.coatings;
  const brdf::CoatingDatabase database = brdf::CoatingDatabase::load(db_path);
  check_coating_names(d, database);
  std::map<std::string, const brdf::Brdf*> by_name;
  const auto coating = [&](const std::string& name, const std::string&) -> const brdf::Brdf* {
    if (const auto it = by_name.find(name); it != by_name.end())
      return it->second;
    s.coatings.push_back(database.instantiate(name, specs));
    return by_name[name] = s.coatings.back().get();
  };
  std::vector<const brdf::Brdf*> material_coating(s.mesh.materials.size(), nullptr);
  std::vector<bool> material_camouflaged(s.mesh.materials.size(), false);
  for (const auto& [material, name] : d.vehicle.coatings) {
    const auto it = std::find(s.mesh.materials.begin(), s.mesh.materials.end(), material);
    if (it == s.mesh.materials.end())
      throw Error({.file = scene_file,
                   .field = "vehicle.coatings." + material,
                   .expected = "a material of the mesh"},
                  "the mesh has no such material");
    material_coating[static_cast<std::size_t>(it - s.mesh.materials.begin())] =
        coating(name, "vehicle.coatings." + material);
  }
  if (d.vehicle.camouflage) {
    const CamouflageSpec& c = *d.vehicle.camouflage;
    if (s.mesh.texcoords.empty())
      throw Error({.file = scene_file,
                   .field = "vehicle.camouflage",
                   .expected = "a mesh with texture coordinates"},
                  "the camouflage map needs texture coordinates");
    for (const auto& material : c.materials) {
      const auto it = std::find(s.mesh.materials.begin(), s.mesh.materials.end(), material);
      if (it == s.mesh.materials.end())
        throw Error({.file = scene_file,
                     .field = "vehicle.camouflage.materials",
                     .expected = "materials of the mesh",
                     .got = material},
                    "the mesh has no such material");
      material_camouflaged[static_cast<std::size_t>(it - s.mesh.materials.begin())] = true;
    }
    for (std::size_t i = 0; i < c.coatings.size(); ++i)
      s.camouflage_coatings.push_back(coating(c.coatings[i], "vehicle.camouflage.coatings"));
    s.camouflage = c.map.empty() ? geometry::make_camouflage_map(c.builtin_size_px, c.builtin_seed)
                                 : geometry::CoatingMap::load(c.map, c.coatings.size());
  }
  for (std::size_t m = 0; m < s.mesh.materials.size(); ++m)
    if (material_coating[m] == nullptr && !material_camouflaged[m])
      throw Error({.file = scene_file,
                   .field = "vehicle.coatings." + s.mesh.materials[m],
                   .expected = "a coating for every material of the mesh"},
                  "material without a coating");
  s.triangle_coating.resize(s.mesh.triangle_count());
  for (std::size_t t = 0; t < s.mesh.triangle_count(); ++t) {
    const std::uint32_t m = s.mesh.triangle_material[t];
    s.triangle_coating[t] = material_camouflaged[m] ? nullptr : material_coating[m];
  }

  // Temperatures.
  if (d.lwir && temperatures) {
    ThermalEmission e;
    e.band = *lwir_band;
    if (!d.vehicle.material_temperature_k.empty()) {
      std::vector<double> per_material(s.mesh.materials.size(), -1.0);
      for (const auto& [material, t] : d.vehicle.material_temperature_k) {
        const auto it = std::find(s.mesh.materials.begin(), s.mesh.materials.end(), material);
        if (it == s.mesh.materials.end())
          throw Error({.file = scene_file,
                       .field = "vehicle.temperature_k." + material,
                       .expected = "a material of the mesh"},
                      "the mesh has no such material");
        per_material[static_cast<std::size_t>(it - s.mesh.materials.begin())] = t;
      }
      for (std::size_t m = 0; m < per_material.size(); ++m)
        if (per_material[m] < 0)
          throw Error({.file = scene_file,
                       .field = "vehicle.temperature_k." + s.mesh.materials[m],
                       .expected = "a temperature for every material"},
                      "material without a temperature");
      for (std::size_t t = 0; t < s.mesh.triangle_count(); ++t)
        e.triangle_temperature_k.push_back(per_material[s.mesh.triangle_material[t]]);
    } else {
      auto values = temperatures_for(s.mesh, d.vehicle.temperature_file);
      if (values.size() == s.mesh.triangle_count())
        e.triangle_temperature_k = std::move(values);
      else
        e.vertex_temperature_k = std::move(values);
    }
    s.emission = std::move(e);
  }

  // Light fields.
  std::vector<std::string> visible_names(
      plan.bands.begin(), plan.bands.begin() + static_cast<std::ptrdiff_t>(visible.size()));
  std::optional<SunDisk> sun;
  if (!visible.empty()) {
    image::RadianceImage sky = std::move(bundle.sky_map);
    if (analytic_sun) {
      SunDisk disk{bundle.sun_direction, *bundle.sun_radius_deg * kRadiansPerDegree, {}};
      for (const std::size_t i : visible)
        disk.radiance.push_back(bundle.sun_radiance[i]);
      const SunRemoval removal = remove_sun_disk(sky, visible_names, disk);
      s.facts["sun"]["bundle_disk_radiance"] = disk.radiance;
      s.facts["sun"]["removed_normal_irradiance"] = removal.removed_normal_irradiance;
      s.facts["sun"]["disk_normal_irradiance"] = removal.disk_normal_irradiance;
      s.facts["sun"]["pixels_clamped"] = removal.pixels_clamped;
      // The analytic disk carries exactly what left the map, so the field's irradiance is
      // conserved: where the bundle painted a limb-darkened disk, subtracting its mean
      // radiance leaves a little in the centre pixels (still in the map) and clamps at the
      // limb; the disk's radiance is then the removed irradiance over its solid angle.
      for (std::size_t k = 0; k < disk.radiance.size(); ++k)
        disk.radiance[k] = removal.removed_normal_irradiance[k] / disk.solid_angle_sr();
      s.facts["sun"]["disk_radiance"] = disk.radiance;
      sun = std::move(disk);
    }
    if (facing_ground == 0) {
      const sphere::LatLongGrid grid(sky.width(), sky.height());
      for (const auto& name : visible_names) {
        auto& plane = sky.plane(name);
        for (std::size_t y = 0; y < grid.height(); ++y)
          if (grid.elevation_rad(y) < 0)
            std::fill_n(plane.begin() + static_cast<std::ptrdiff_t>(y * grid.width()), grid.width(),
                        0.0f);
      }
    }
    s.visible_field.emplace(sky, visible_names);
  }
  if (d.lwir) {
    image::RadianceImage map;
    if (!d.lwir->sky_map.empty()) {
      map = image::read_exr(d.lwir->sky_map);
      sphere::check_sphere_map(map, d.lwir->sky_map.string());
      if (map.band_count() != 1)
        throw Error({.file = d.lwir->sky_map.string(), .expected = "one band (LWIR band radiance)"},
                    "bad LWIR map");
      const std::string name = map.band_names().front();
      map.add_band({.name = kLwirBand, .unit = kLwirUnit}, map.plane(name));
      s.lwir_field.emplace(map, std::vector<std::string>{kLwirBand});
    } else {
      const double sky_k = *d.lwir->sky_temperature_k;
      map = uniform_lwir_map(sky_k, d.lwir->ground_temperature_k.value_or(sky_k), *lwir_band);
      s.lwir_field.emplace(map, std::vector<std::string>{kLwirBand});
    }
  }

  // The scene.
  s.rays = std::make_unique<geometry::RayScene>(s.mesh, s.to_world);
  RenderScene& scene = s.scene;
  scene.mesh = &s.mesh;
  scene.rays = s.rays.get();
  State* state = &s;
  scene.coating_at = [state](std::uint32_t triangle, float u, float v) -> const brdf::Brdf& {
    if (const brdf::Brdf* fixed = state->triangle_coating[triangle])
      return *fixed;
    const auto st = geometry::texcoord_at(state->mesh, triangle, u, v);
    return *state->camouflage_coatings[std::min<std::size_t>(
        state->camouflage->index_at(st[0], st[1]), state->camouflage_coatings.size() - 1)];
  };
  scene.band_names = plan.bands;
  for (std::size_t i = 0; i < visible.size(); ++i)
    scene.band_units.push_back(std::string(image::kSpectralRadianceUnit));
  if (d.lwir)
    scene.band_units.push_back(kLwirUnit);
  if (!visible.empty()) {
    BandGroup g{.name = "visible",
                .bands = {},
                .environment = &*s.visible_field,
                .sun = sun,
                .emission = nullptr};
    for (std::size_t i = 0; i < visible.size(); ++i)
      g.bands.push_back(i);
    scene.groups.push_back(std::move(g));
  }
  if (d.lwir)
    scene.groups.push_back({.name = "lwir",
                            .bands = {visible.size()},
                            .environment = &*s.lwir_field,
                            .sun = std::nullopt,
                            .emission = s.emission ? &*s.emission : nullptr});
  scene.interreflection = d.interreflection;
  // Secondary rays start off the surface by 1e-6 of the vehicle's size (at least 10 µm) and
  // by at least 16 float spacings of its vertices (rigid_transform.hpp), which in the
  // vehicle's own frame stays ~1e-4 m for a vehicle of 100 m.
  const auto bounds = s.rays->bounds_m();
  scene.ray_offset_m = std::max(
      {1e-5, 1e-6 * norm(bounds.upper_m - bounds.lower_m), 16.0 * s.rays->vertex_spacing_m()});
  scene.clip_below_z_m = d.clip_below_z_m;
  if (d.camera.intrinsics)
    s.camera.emplace(d.camera.position_m, d.camera.look_at_m - d.camera.position_m, d.camera.up,
                     *d.camera.intrinsics, d.camera.width_px, d.camera.height_px);
  else
    s.camera.emplace(d.camera.position_m, d.camera.look_at_m, d.camera.up, d.camera.fov_deg,
                     d.camera.width_px, d.camera.height_px);
  s.loaded = true;
  return loaded;
}

}  // namespace rv::render
