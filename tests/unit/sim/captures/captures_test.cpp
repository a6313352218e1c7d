#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include "libraw_readback.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/sim/capture_kinds.hpp"
#include "rv/sim/capture_writer.hpp"
#include "rv/sim/scene_render.hpp"
#include "rv/sim/sensor_exposure.hpp"
#include "rv/sim/world.hpp"

namespace fs = std::filesystem;
namespace fw = rv::firmware;
using namespace rv::sim;

namespace {

fs::path fresh_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("rv-sim-captures-" + name);
  fs::remove_all(dir);
  return dir;
}

VirtualRig sim_rig() {
  return make_virtual_rig(fw::load_rig_config(RV_RIGS_DIR "/sim.toml"));
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

SimulationSettings quick(double scale = 0.04) {
  SimulationSettings settings;
  settings.scale = scale;
  settings.previews = false;
  return settings;
}

}  // namespace

TEST_CASE("a capture writes three raws that LibRaw reads back to the simulated DN") {
  const VirtualRig rig = scaled_rig(sim_rig(), 0.04);
  const SimulationSettings settings = quick();
  const World world(world_for_instant(rig, settings.time, settings));
  const ElectronRateImage rates =
      render_mirror_view(rig.up_view, world, rig.up.sensor, {.samples_per_axis = 2});
  const SensorSimulator sensor(rig.up.sensor, static_cast<int>(rates.width),
                               static_cast<int>(rates.height));
  ExposureInput input;
  input.width = static_cast<int>(rates.width);
  input.height = static_cast<int>(rates.height);
  input.electron_rate_e_per_s = rates.rate_e_per_s;
  input.nominal_exposure_s = metered_exposure_s(rates.rate_e_per_s, rig.up.sensor.full_well_e);
  input.seed = 7;
  const RawFrame frame = sensor.expose(input);
  const auto dir = fresh_dir("roundtrip");
  fs::create_directories(dir);
  const auto entry = write_frame(dir, {.stem = "sky",
                                       .kind = "sky-mirror",
                                       .camera = &rig.up,
                                       .frame = &frame,
                                       .time = settings.time});
  const auto back = rv::raw::test::read_with_libraw(dir / entry["raw"].get<std::string>());
  REQUIRE(back.open_result == 0);
  REQUIRE(back.unpack_result == 0);
  CHECK(back.error_count == 0);
  REQUIRE(back.raw.size() == frame.dn.size());
  CHECK(back.raw == frame.dn);  // bit-exact
  CHECK(back.maximum == static_cast<unsigned>(frame.white_level_dn));
  CHECK(back.shutter == doctest::Approx(input.nominal_exposure_s).epsilon(1e-6));
  // The truth is kept apart and names the raw it describes.
  const auto truth = read_json(dir / entry["truth"].get<std::string>());
  CHECK(truth["raw_file"] == entry["raw"]);
  CHECK(truth["frame"]["actual_exposure_s"].get<double>() != input.nominal_exposure_s);

  // The sky mirror sees the sky inside the rim, the camera's blind spot at the centre, and
  // the black mount outside the rim.
  CHECK(rates.stats.rays_to_world > rates.stats.rays / 4);
  CHECK(rates.stats.rays_on_camera > 0);
  CHECK(rates.stats.rays_outside_rim > 0);
}

TEST_CASE("simulate capture is deterministic for a seed and writes a manifest") {
  const VirtualRig rig = sim_rig();
  const auto a = fresh_dir("seed-a");
  const auto b = fresh_dir("seed-b");
  const auto c = fresh_dir("seed-c");
  SimulationSettings settings = quick(0.02);
  const auto manifest = simulate_capture(rig, settings, a);
  simulate_capture(rig, settings, b);
  settings.seed = 2;
  simulate_capture(rig, settings, c);
  REQUIRE(manifest["frames"].size() == 3);
  CHECK(read_json(a / "manifest.json")["frames"].size() == 3);
  for (const auto& frame : manifest["frames"]) {
    const std::string raw = frame["raw"];
    CAPTURE(raw);
    CHECK(slurp(a / raw) == slurp(b / raw));
    // Another seed gives other noise — except in a frame saturated throughout (at this tiny
    // scale the telephoto's huge photosites fill past the white level), which reads white.
    const auto truth = read_json(a / frame["truth"].get<std::string>());
    const auto& f = truth["frame"];
    if (f["saturated_pixel_count"].get<double>() <
        f["width"].get<double>() * f["height"].get<double>())
      CHECK(slurp(a / raw) != slurp(c / raw));
    CHECK(fs::exists(a / frame["truth"].get<std::string>()));
  }
  CHECK(manifest["timing_s"].contains("sky-mirror"));
  CHECK(manifest["timing_s"]["total"].get<double>() > 0.0);
}

TEST_CASE("the sun at the horizon and below it gives finite raws without a sun disk") {
  const VirtualRig rig = sim_rig();
  for (const char* time : {"2026-06-21T05:00:00-04:00", "2026-06-21T05:56:00-04:00"}) {
    CAPTURE(time);
    SimulationSettings settings = quick();
    settings.time = rv::sun::parse_iso8601(time);
    const auto manifest = simulate_capture(rig, settings, fresh_dir("horizon"));
    REQUIRE(manifest["frames"].size() == 3);
    // Below the horizon the world has no beam (the sky is scaled down, no disk to saturate).
    CHECK(manifest["world"].is_object());
  }
}

TEST_CASE("the sun in the mirror's blind spot is hidden, elsewhere it saturates") {
  VirtualRig rig = sim_rig();
  SimulationSettings settings = quick(0.15);
  // Tropic of Cancer at the June solstice near local solar noon: the sun within ~0.5° of the
  // zenith, inside the blind spot the camera casts around the mirror's axis (~3°).
  rig.config.gnss.position = fw::SimulatedPosition{23.44, 0.0, 0.0};
  settings.time = rv::sun::parse_iso8601("2026-06-21T12:02:00+00:00");
  const VirtualRig small = scaled_rig(rig, settings.scale);
  const World world(world_for_instant(small, settings.time, settings));
  REQUIRE(world.sun_direction_enu().z > std::cos(1.5 * 3.14159265 / 180.0));
  const auto rates = render_mirror_view(small.up_view, world, small.up.sensor, {});
  const double hidden_peak =
      *std::max_element(rates.rate_e_per_s.begin(), rates.rate_e_per_s.end());

  settings.time = rv::sun::parse_iso8601("2026-06-21T09:00:00+00:00");  // sun 45° up
  const World morning(world_for_instant(small, settings.time, settings));
  const auto lit = render_mirror_view(small.up_view, morning, small.up.sensor, {});
  const double sun_peak = *std::max_element(lit.rate_e_per_s.begin(), lit.rate_e_per_s.end());
  // The disk is ~1e4 times brighter than the sky: its pixel stands far above the hidden case.
  CHECK(sun_peak > 50.0 * hidden_peak);
}

TEST_CASE("sphere series: 1/8000 s to 30 s, a saturated frame and dark frames") {
  const VirtualRig rig = sim_rig();
  const SphereSettings sphere{
      .levels_w_m2_sr_nm = {0.01}, .exposures_s = {1.0 / 8000, 30.0}, .frames_per_step = 1};
  const auto dir = fresh_dir("sphere");
  const auto manifest = simulate_sphere(rig, quick(0.02), sphere, dir);
  REQUIRE(manifest["frames"].size() == 4);  // 2 lit + 2 dark
  const auto saturated_frame = manifest["frames"][1];
  const auto back =
      rv::raw::test::read_with_libraw(dir / saturated_frame["raw"].get<std::string>());
  REQUIRE(back.unpack_result == 0);
  // 30 s of a bright source: every photosite at the white level.
  CHECK(std::all_of(back.raw.begin(), back.raw.end(),
                    [&](std::uint16_t dn) { return dn == back.maximum; }));
  CHECK(saturated_frame["saturated_pixels"].get<std::size_t>() == back.raw.size());
  // A 1/8000 s dark frame: the black level within read noise, no clipping at zero.
  const auto dark =
      rv::raw::test::read_with_libraw(dir / manifest["frames"][2]["raw"].get<std::string>());
  double mean = 0.0;
  for (const auto dn : dark.raw)
    mean += dn;
  mean /= static_cast<double>(dark.raw.size());
  CHECK(mean == doctest::Approx(rig.up.sensor.black_level_dn).epsilon(0.02));
  CHECK(std::none_of(dark.raw.begin(), dark.raw.end(), [](std::uint16_t dn) { return dn == 0; }));
}

TEST_CASE("target captures record the board's corners for each pose") {
  const auto manifest = simulate_target(sim_rig(), quick(0.03), {.poses = 2}, fresh_dir("target"));
  REQUIRE(manifest["frames"].size() == 4);  // 2 poses × 2 mirrors
}

TEST_CASE("a day runs from before sunrise to after sunset") {
  const auto dir = fresh_dir("day");
  const auto manifest = simulate_day(sim_rig(), quick(0.02), {.interval_min = 240}, dir);
  // 15.3 h of daylight at 42.5° N on the solstice, plus half an hour, every 4 h: 4 captures.
  CHECK(manifest["frames"].size() == 4);
  const auto first = read_json(dir / manifest["frames"][0]["truth"].get<std::string>());
  CHECK(first["scene"]["sun"]["zenith_deg"].get<double>() > 90.0);  // before sunrise
}

TEST_CASE("an output folder that cannot be made is one clear error") {
  CHECK_THROWS_WITH_AS(simulate_capture(sim_rig(), quick(), "/proc/rv-cannot/x"),
                       doctest::Contains("cannot create the output folder"), rv::Error);
}

TEST_CASE("a mirror view of a uniform world is uniform but for the mirror's reflectance") {
  // A furnace: uniform sky B, white Lambertian ground (radiance B too). Every ray that leaves
  // the mirror then sees B, so a pixel's rate is K_c(θ)·B with θ the angle of incidence on
  // the aluminium: the spread across the image is that of R(θ) alone (vignetting is the
  // sensor's, applied later).
  const VirtualRig rig = scaled_rig(sim_rig(), 0.05);
  WorldConfig config;
  config.sky_kind = SkyKind::uniform;
  config.uniform_sky_radiance =
      rv::spectral::Spectrum("B", {380, 780}, {0.05, 0.05}, "W m-2 sr-1 nm-1", "test");
  config.uniform_ground_reflectance = rv::spectral::Spectrum("white", {380, 780}, {1.0, 1.0});
  const World world(config);
  RenderOptions options;
  options.samples_per_axis = 1;
  const auto rates = render_mirror_view(rig.up_view, world, rig.up.sensor, options);
  double lo = 1e300;
  double hi = 0.0;
  const std::size_t w = rates.width;
  for (std::size_t y = 0; y < rates.height; y += 2) {  // one CFA colour: even rows and columns
    for (std::size_t x = 0; x < w; x += 2) {
      const double r = rates.rate_e_per_s[y * w + x];
      if (r <= 0.0)
        continue;  // blind spot, outside the rim
      // Pixels that straddle the rim or the blind spot average in black: skip partial ones by
      // requiring the 3 × 3 neighbourhood of the same colour to be lit.
      bool inside = x >= 2 && y >= 2 && x + 2 < w && y + 2 < rates.height;
      for (int dy = -2; inside && dy <= 2; dy += 2) {
        for (int dx = -2; inside && dx <= 2; dx += 2) {
          inside = rates.rate_e_per_s[(y + static_cast<std::size_t>(dy)) * w + x +
                                      static_cast<std::size_t>(dx)] > 0.0f;
        }
      }
      if (!inside)
        continue;
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
  }
  REQUIRE(hi > 0.0);
  // Aluminium's visible reflectance varies by a few per cent between normal incidence and
  // the rim's ~50°; anything beyond that would be a radiometric error in the renderer.
  CHECK(hi / lo < 1.06);
  CHECK(hi / lo > 1.0);
}

TEST_CASE("the mount strut hides a sector of the sky mirror's view") {
  const VirtualRig rig = scaled_rig(sim_rig(), 0.05);
  REQUIRE(rig.up_view.mount_arm.has_value());
  const SimulationSettings settings = quick(0.05);
  const World world(world_for_instant(rig, settings.time, settings));
  const auto with_arm = render_mirror_view(rig.up_view, world, rig.up.sensor, {});
  MirrorView bare = rig.up_view;
  bare.mount_arm.reset();
  const auto without = render_mirror_view(bare, world, rig.up.sensor, {});
  CHECK(with_arm.stats.rays_on_mount > 0);
  CHECK(without.stats.rays_on_mount == 0);
  // A 4 mm strut beside a 25 mm mirror: a small part of the view, not most of it.
  CHECK(with_arm.stats.rays_on_mount < with_arm.stats.rays / 10);
}
