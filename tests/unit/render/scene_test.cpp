// Scene files: strict parsing, the plan (what is computed, what is left out and why), loading
// from a bundle with the sun disk taken out of the map, and the files a render writes.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <set>

#include <unistd.h>

#include "rv/core/error.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/image/sidecar.hpp"
#include "rv/render/render_outputs.hpp"
#include "rv/render/scene_file.hpp"
#include "rv/render/scene_loader.hpp"
#include "test_bundle.hpp"

namespace {
namespace fs = std::filesystem;
namespace render = rv::render;

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("rv-render-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  static int& counter() {
    static int c = 0;
    return c;
  }
};

const char* kScene = R"(bundle = "bundle"

[vehicle]
builtin = "tank"
triangles = 2000
position_m = [0, 40, 0]
heading_deg = 90
[vehicle.coatings]
track = "track_rubber"
barrel = "gunmetal"
[vehicle.camouflage]
materials = ["hull"]
coatings = ["camo_green", "camo_brown", "camo_black"]
size_px = 64

[camera]
position_m = [0, 0, 2]
look_at_m = [0, 40, 1.2]
fov_deg = 14
width_px = 48
height_px = 32

[render]
spp = 4
)";

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const rv::Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("scene files: unknown keys, conflicting and missing values are errors naming the key") {
  TempDir dir;
  const auto bad = [&](const std::string& text) {
    return message_of([&] { render::read_scene_file(write(dir.path, "s.toml", text)); });
  };
  CHECK(bad(std::string(kScene) + "colour = 3\n").find("colour") != std::string::npos);
  CHECK(bad(std::string(kScene) + "[bands]\nvisble = [\"R\"]\n").find("visble") !=
        std::string::npos);
  std::string both = kScene;
  both.replace(both.find("builtin = \"tank\""), 16, "builtin = \"tank\"\nmesh = \"x.obj\"");
  CHECK(bad(both).find("builtin") != std::string::npos);
  std::string no_camera = kScene;
  no_camera.erase(no_camera.find("[camera]"));
  CHECK(bad(no_camera).find("camera") != std::string::npos);
  CHECK(bad(std::string(kScene) + "[bands.lwir]\nlower_um = 8\nupper_um = 12\n").find("sky_map") !=
        std::string::npos);
  std::string fov = kScene;
  fov.replace(fov.find("fov_deg = 14"), 12, "fov_deg = 190");
  CHECK(bad(fov).find("camera.fov_deg") != std::string::npos);
}

TEST_CASE(
    "[render] target_error or time_s without spp lift the sample cap, as on the command line") {
  TempDir dir;
  std::string base = kScene;
  base.erase(base.find("[render]"));
  const auto settings = [&](const std::string& render) {
    return render::read_scene_file(write(dir.path, "s.toml", base + "[render]\n" + render))
        .settings;
  };
  CHECK(settings("").max_spp == 64);
  CHECK(settings("target_error = 0.02\n").max_spp == render::kLiftedSampleCap);
  CHECK(settings("target_error = 0.02\n").target_error == doctest::Approx(0.02));
  CHECK(settings("time_s = 30\n").max_spp == render::kLiftedSampleCap);
  CHECK(settings("target_error = 0.02\nspp = 16\n").max_spp == 16);  // an explicit spp still caps
}

TEST_CASE("the plan lists what is computed and what is left out, and loads nothing heavy") {
  TempDir dir;
  rv::test::write_test_bundle(dir.path / "bundle");
  const auto scene = render::read_scene_file(write(dir.path, "s.toml", kScene));
  const auto planned = render::LoadedScene::load(scene, true);
  const auto j = planned->plan().to_json();
  CHECK(j["bands"] == nlohmann::json({"R", "G", "B"}));
  std::set<std::string> left;
  for (const auto& e : j["left_out"])
    left.insert(e["stage"].get<std::string>());
  CHECK(left.count("LWIR band") == 1);
  CHECK(left.count("thermal emission") == 1);
  CHECK(left.count("interreflection") == 1);
  std::set<std::string> computed;
  for (const auto& e : j["computed"])
    computed.insert(e["stage"].get<std::string>());
  CHECK(computed.count("sun disk") == 1);
  CHECK(computed.count("ground hemisphere") == 1);
  CHECK_THROWS_AS(planned->scene(), rv::Error);

  // Visible left out, LWIR with temperatures: the sun is left out and emission computed.
  const auto lwir = render::read_scene_file(write(dir.path, "l.toml", std::string(kScene) + R"(
[bands]
visible = []
[bands.lwir]
lower_um = 8
upper_um = 12
sky_temperature_k = 240
ground_temperature_k = 290
)"));
  std::string with_temps = kScene;
  with_temps.replace(with_temps.find("[camera]"), 8,
                     "[vehicle.temperature_k]\nhull = 300\ntrack = 310\nbarrel = 305\n[camera]");
  const auto lwir_t = render::read_scene_file(write(dir.path, "t.toml", with_temps + R"(
[bands]
visible = []
[bands.lwir]
lower_um = 8
upper_um = 12
sky_temperature_k = 240
)"));
  const auto plan_l = render::LoadedScene::load(lwir, true)->plan().to_text();
  CHECK(plan_l.find("no temperatures given") != std::string::npos);
  const auto plan_t = render::LoadedScene::load(lwir_t, true)->plan();
  CHECK(plan_t.bands == std::vector<std::string>{"LWIR"});
  bool emission = false, sun_left = false, lwir_sun_left = false;
  for (const auto& e : plan_t.entries) {
    if (e.stage == "thermal emission")
      emission = e.computed;
    if (e.stage == "sun disk")
      sun_left = !e.computed;
    if (e.stage == "sun disk (LWIR)")
      lwir_sun_left = !e.computed && e.reason.find("not modelled") != std::string::npos;
  }
  CHECK(emission);
  CHECK(sun_left);
  CHECK(lwir_sun_left);  // the plan says the LWIR band has no sun, as the renderer's page does
}

TEST_CASE("an unknown coating is named with the database a user knows and the names it holds") {
  TempDir dir;
  rv::test::write_test_bundle(dir.path / "bundle");
  std::string text = kScene;
  text.replace(text.find("gunmetal"), 8, "gunmetall");
  const auto scene = render::read_scene_file(write(dir.path, "s.toml", text));
  const std::string m = message_of([&] { (void)render::LoadedScene::load(scene, false); });
  INFO(m);
  CHECK(m.find("unknown coating") != std::string::npos);
  CHECK(m.find("gunmetall") != std::string::npos);
  CHECK(m.find("the built-in coatings database") != std::string::npos);
  CHECK(m.find("gunmetal,") != std::string::npos);         // the valid names are listed
  CHECK(m.find(RV_SOURCE_DATA_DIR) == std::string::npos);  // not the absolute source path
}

TEST_CASE(
    "without a colour calibration render.png is on a stated fixed scale, not an automatic "
    "exposure") {
  TempDir dir;
  rv::test::write_test_bundle(dir.path / "bundle");
  const auto description = render::read_scene_file(write(dir.path, "s.toml", kScene));
  const auto loaded = render::LoadedScene::load(description, false);
  const auto result = render::render(loaded->scene(), loaded->camera(), description.settings);
  const fs::path out = dir.path / "out";
  render::prepare_output_dir(out);
  const auto files = render::write_render_outputs(out, *loaded, result);
  const auto& srgb = files.summary["files"]["srgb"];
  CHECK(srgb["colour_calibration"].is_null());
  CHECK(srgb["scale"].get<std::string>().find("white Lambertian facet") != std::string::npos);
  // The test bundle: a uniform sky of 0.05 over the upper hemisphere (E = 0.05 π) and a
  // 2000 disk of 0.2666° at 40° zenith: white = 0.05 + 2000 Ω cos 40° / π.
  const double omega = 2 * std::numbers::pi * (1 - std::cos(0.2666 * std::numbers::pi / 180));
  const double white =
      0.05 + 2000 * omega * std::cos(40 * std::numbers::pi / 180) / std::numbers::pi;
  CHECK(srgb["white_facet_radiance"]["G"].get<double>() == doctest::Approx(white).epsilon(0.02));
}

TEST_CASE(
    "a scene renders from a bundle and writes radiance, sRGB, LWIR temperature and the convergence "
    "report") {
  TempDir dir;
  rv::test::write_test_bundle(dir.path / "bundle");
  std::string text = kScene;
  text.replace(text.find("[camera]"), 8,
               "[vehicle.temperature_k]\nhull = 300\ntrack = 310\nbarrel = 305\n[camera]");
  text +=
      "[bands.lwir]\nlower_um = 8\nupper_um = 12\nsky_temperature_k = 240\nground_temperature_k = "
      "290\n";
  const auto description = render::read_scene_file(write(dir.path, "s.toml", text));
  const auto loaded = render::LoadedScene::load(description, false);
  CHECK(loaded->plan().bands == std::vector<std::string>{"R", "G", "B", "LWIR"});
  // The filled disk came out of the map: what was removed is the disk's own L Ω (to the
  // subsampling's ~0.5 %).
  const auto& sun = loaded->facts()["sun"];
  CHECK(sun["removed_normal_irradiance"][0].get<double>() ==
        doctest::Approx(sun["disk_normal_irradiance"][0].get<double>()).epsilon(0.02));
  const auto result = render::render(loaded->scene(), loaded->camera(), description.settings);
  const fs::path out = dir.path / "out";
  render::prepare_output_dir(out);
  const auto files = render::write_render_outputs(out, *loaded, result);
  for (const char* f :
       {"render.exr", "render.png", "apparent-temperature.exr", "apparent-temperature.png",
        "convergence.json", "convergence.csv", "convergence.png", "render.json"})
    CHECK_MESSAGE(fs::exists(out / f), f);
  const auto exr = rv::image::read_exr(out / "render.exr");
  CHECK(exr.has_extra_plane("coverage"));
  CHECK(exr.has_extra_plane("sigma.LWIR"));
  // The tank covers part of the frame; its apparent temperature lies between the coldest
  // reflected field (240 K) and the hottest part (310 K).
  const double t = files.summary["image"]["lwir_mean_apparent_temperature_k"].get<double>();
  CHECK(t > 280.0);
  CHECK(t < 310.0);
  CHECK(files.summary["image"]["covered_pixels"].get<double>() > 20);
  // A second render into the same folder is refused.
  CHECK_THROWS_AS(render::prepare_output_dir(out), rv::Error);
}

TEST_CASE(
    "hyperspectral bands render like camera bands, and the colour calibration feeds the sRGB "
    "picture") {
  TempDir dir;
  rv::test::TestBundleOptions hyper;
  hyper.bands = {"b450", "b550", "b650", "b750"};
  hyper.band_centres_nm = {450, 550, 650, 750};
  rv::test::write_test_bundle(dir.path / "bundle", hyper);
  // Per-band coating tables name R, G, B and LWIR: hyperspectral bands need spectral coatings.
  const auto description = render::read_scene_file(write(dir.path, "h.toml", R"(bundle = "bundle"
[vehicle]
builtin = "tank"
triangles = 2000
position_m = [0, 40, 0]
[vehicle.coatings]
hull = "reference_grey"
track = "reference_grey"
barrel = "reference_grey"
[camera]
position_m = [0, 0, 2]
look_at_m = [0, 40, 1.2]
fov_deg = 14
width_px = 48
height_px = 32
[render]
spp = 2
)"));
  const auto loaded = render::LoadedScene::load(description, false);
  CHECK(loaded->plan().bands == std::vector<std::string>{"b450", "b550", "b650", "b750"});
  CHECK(loaded->plan().to_text().find("the rendered bands are not R, G and B") !=
        std::string::npos);
  const auto result = render::render(loaded->scene(), loaded->camera(), description.settings);
  const fs::path out = dir.path / "out";
  render::prepare_output_dir(out);
  render::write_render_outputs(out, *loaded, result);
  CHECK_FALSE(fs::exists(out / "render.png"));
  const auto exr = rv::image::read_exr(out / "render.exr");
  CHECK(exr.band_names() == std::vector<std::string>{"b450", "b550", "b650", "b750"});
  double sum = 0;
  for (const float v : exr.plane("b650"))
    sum += double(v);
  CHECK(sum > 0);

  // R, G, B with a colour calibration whose matrix is the sRGB primaries' (so that the
  // calibrated picture equals the plain R, G, B picture at exposure 1).
  TempDir rgb;
  rv::test::write_test_bundle(rgb.path / "bundle");
  std::ofstream(rgb.path / "colour.json")
      << R"({"schema": "rv.calib.colour/1", "models": [{"name": "linear", "model": "linear-3x3",
    "input_scale": 1.0, "matrix": [[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]]}]})";
  const auto with_colour = render::read_scene_file(
      write(rgb.path, "c.toml", std::string("colour_calibration = \"colour.json\"\n") + kScene));
  const auto loaded_rgb = render::LoadedScene::load(with_colour, false);
  bool planned = false;
  for (const auto& e : loaded_rgb->plan().entries)
    if (e.stage == "sRGB through the colour calibration")
      planned = e.computed;
  CHECK(planned);
  const auto rgb_result =
      render::render(loaded_rgb->scene(), loaded_rgb->camera(), with_colour.settings);
  const auto files = render::write_render_outputs_staged(rgb.path / "out", *loaded_rgb, rgb_result);
  CHECK(fs::exists(rgb.path / "out" / "render.png"));
  CHECK(files.summary["files"]["srgb"]["colour_calibration"].is_string());
  CHECK_FALSE(fs::exists(rgb.path / ("out.partial-" + std::to_string(::getpid()))));
}
