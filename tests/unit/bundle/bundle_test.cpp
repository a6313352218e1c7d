// rv_bundle's parts that need no capture: the UTC conversion of the session's stamps, the
// strict calibration set, and the reader the renderer validates a bundle with. The whole
// chain (a session from rigd, calibrations from the virtual rig, rview bundle) runs in
// tools/validate/unwarp_validation.sh and tools/demo.sh.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "rv/bundle/bundle.hpp"
#include "rv/bundle/calibration_set.hpp"
#include "rv/core/error.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/sphere/sphere_map.hpp"
#include "scratch_dir.hpp"
#include "sun_profile.hpp"
#include "time_conversion.hpp"

using namespace rv::bundle;
namespace fs = std::filesystem;

namespace {

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

// A minimal valid bundle: bundle.json with the fields the reader needs and a sphere map.
nlohmann::json minimal_bundle(const fs::path& dir) {
  rv::image::RadianceImage map = rv::sphere::make_sphere_map(
      rv::sphere::LatLongGrid::with_height(8), {{.name = "R"}, {.name = "G"}, {.name = "B"}});
  rv::image::write_exr(dir / "sky.exr", map);
  nlohmann::json band{
      {"name", "R"},
      {"spectral_response", {{"wavelength_nm", {400, 700}}, {"response", {0.1, 0.9}}}}};
  nlohmann::json bands = nlohmann::json::array({band, band, band});
  bands[1]["name"] = "G";
  bands[2]["name"] = "B";
  return {{"schema", "rv.bundle"},
          {"version", 1},
          {"time", {{"utc", "2026-06-21T14:30:00.000Z"}}},
          {"place", {{"latitude_deg", 42.5}, {"longitude_deg", -83.0}, {"height_m", 155.0}}},
          {"sun", {{"zenith_deg", 42.4}, {"azimuth_deg", 101.8}}},
          {"bands", bands},
          {"files", {{"sky", "sky.exr"}, {"at_range", nullptr}}}};
}

}  // namespace

TEST_CASE("session UTC stamps become civil UTC times, leap years and before 1970 included") {
  const auto t = civil_utc_from_ns(0);
  CHECK(t.year == 1970);
  CHECK(t.month == 1);
  CHECK(t.day == 1);
  // 2024-02-29T23:59:59.5Z = 1709251199.5 s.
  const auto leap = civil_utc_from_ns(1709251199'500000000LL);
  CHECK(leap.year == 2024);
  CHECK(leap.month == 2);
  CHECK(leap.day == 29);
  CHECK(leap.hour == 23);
  CHECK(leap.minute == 59);
  CHECK(leap.second == doctest::Approx(59.5).epsilon(1e-12));
  CHECK(format_utc(leap) == "2024-02-29T23:59:59.500Z");
  // 1969-12-31T23:59:59Z = −1 s; 2000-03-01 = 951868800 s (after a leap day of a century year).
  const auto before = civil_utc_from_ns(-1'000000000LL);
  CHECK(before.year == 1969);
  CHECK(before.month == 12);
  CHECK(before.day == 31);
  CHECK(before.hour == 23);
  const auto march = civil_utc_from_ns(951868800'000000000LL);
  CHECK(march.year == 2000);
  CHECK(march.month == 3);
  CHECK(march.day == 1);
  // The demo session's capture: 1797113352117464860 ns = 2026-12-12T22:09:12.117Z.
  CHECK(format_utc(civil_utc_from_ns(1797113352117464860LL)) == "2026-12-12T22:09:12.117Z");
}

TEST_CASE("the calibration set is strict: files must exist, keys must be known") {
  rv::test::TempDir dir("bundle-calib");
  for (const char* f : {"r.json", "m.json", "o.json"})
    write(dir.path() / f, "{}");
  write(dir.path() / "calibration.toml",
        "[up]\nradiometric = \"r.json\"\nmirror = \"m.json\"\norientation = \"o.json\"\nmounts = "
        "[\"89,8\"]\n"
        "[down]\nradiometric = \"r.json\"\nmirror = \"m.json\"\n");
  const CalibrationSet s = load_calibration_set(dir.path() / "calibration.toml");
  CHECK(s.up.orientation.has_value());
  REQUIRE(s.up.mounts.size() == 1);
  CHECK(s.up.mounts[0].azimuth_deg == 89.0);
  CHECK(s.up.mounts[0].half_width_deg == 8.0);
  CHECK_FALSE(s.down.orientation.has_value());
  CHECK_FALSE(s.range_radiometric.has_value());

  write(dir.path() / "unknown.toml",
        "[up]\nradiometric = \"r.json\"\nmirror = \"m.json\"\ncolour = 1\n"
        "[down]\nradiometric = \"r.json\"\nmirror = \"m.json\"\n");
  CHECK_THROWS_WITH_AS(load_calibration_set(dir.path() / "unknown.toml"),
                       doctest::Contains("colour"), rv::Error);
  write(dir.path() / "missing.toml",
        "[up]\nradiometric = \"nope.json\"\nmirror = \"m.json\"\n"
        "[down]\nradiometric = \"r.json\"\nmirror = \"m.json\"\n");
  CHECK_THROWS_WITH_AS(load_calibration_set(dir.path() / "missing.toml"),
                       doctest::Contains("nope.json"), rv::Error);
  write(dir.path() / "strut.toml",
        "[up]\nradiometric = \"r.json\"\nmirror = \"m.json\"\nmounts = [\"89\"]\n"
        "[down]\nradiometric = \"r.json\"\nmirror = \"m.json\"\n");
  CHECK_THROWS_WITH_AS(load_calibration_set(dir.path() / "strut.toml"), doctest::Contains("mounts"),
                       rv::Error);
  write(dir.path() / "no-down.toml", "[up]\nradiometric = \"r.json\"\nmirror = \"m.json\"\n");
  CHECK_THROWS_WITH_AS(load_calibration_set(dir.path() / "no-down.toml"), doctest::Contains("down"),
                       rv::Error);
}

TEST_CASE("a bundle reads back, and a damaged one is named by file and field") {
  rv::test::TempDir dir("bundle-read");
  const nlohmann::json good = minimal_bundle(dir.path());
  write(dir.path() / "bundle.json", good.dump());
  const BundleSummary s = read_bundle(dir.path());
  CHECK(s.bands == std::vector<std::string>{"R", "G", "B"});
  CHECK(s.sun_zenith_deg == 42.4);
  CHECK(s.at_range.empty());

  auto damaged = [&](auto&& edit, const char* expect) {
    nlohmann::json j = good;
    edit(j);
    write(dir.path() / "bundle.json", j.dump());
    CHECK_THROWS_WITH_AS(read_bundle(dir.path()), doctest::Contains(expect), rv::Error);
  };
  damaged([](nlohmann::json& j) { j["schema"] = "rv.other"; }, "schema");
  damaged([](nlohmann::json& j) { j["version"] = 2; }, "version");
  damaged([](nlohmann::json& j) { j["place"].erase("latitude_deg"); }, "place.latitude_deg");
  damaged([](nlohmann::json& j) { j["sun"]["zenith_deg"] = "high"; }, "sun.zenith_deg");
  damaged([](nlohmann::json& j) { j["bands"][0]["spectral_response"]["response"] = {1.0}; },
          "bands[0].spectral_response");
  damaged([](nlohmann::json& j) { j["bands"].erase(2); }, "bands");
  damaged(
      [](nlohmann::json& j) {
        j["files"]["at_range"] = {{"image", "at-range.exr"}, {"camera", "c.json"}};
      },
      "at-range.exr");
  write(dir.path() / "bundle.json", good.dump().substr(0, 40));
  CHECK_THROWS_WITH_AS(read_bundle(dir.path()), doctest::Contains("bundle.json"), rv::Error);

  // The header-only check (planning): the same summary, and a band list the sky map does not
  // hold is still refused — from sky.exr's header alone.
  write(dir.path() / "bundle.json", good.dump());
  const BundleSummary h = read_bundle(dir.path(), nullptr, SkyCheck::header);
  CHECK(h.bands == s.bands);
  CHECK(h.sky == s.sky);
  nlohmann::json renamed = good;
  renamed["bands"][2]["name"] = "NIR";
  write(dir.path() / "bundle.json", renamed.dump());
  CHECK_THROWS_WITH_AS(read_bundle(dir.path(), nullptr, SkyCheck::header),
                       doctest::Contains("sky.exr"), rv::Error);
  rv::image::RadianceImage map;
  CHECK_THROWS_AS(read_bundle(dir.path(), &map, SkyCheck::header), rv::Error);
}

TEST_CASE("the sun fit profile separates measured and modelled rings and draws the fitted law") {
  rv::image::RadianceImage map =
      rv::sphere::make_sphere_map(rv::sphere::LatLongGrid::with_height(512), {{.name = "R"}});
  const rv::sphere::LatLongGrid grid = rv::sphere::LatLongGrid::with_height(512);
  const double el = 40.0 * M_PI / 180, az = 135.0 * M_PI / 180;
  const rv::Vec3 sun{std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el)};
  for (std::size_t y = 0; y < grid.height(); ++y)
    for (std::size_t x = 0; x < grid.width(); ++x) {
      const auto d = grid.direction(x, y);
      const double chi =
          std::acos(std::fmin(1.0, d[0] * sun.x + d[1] * sun.y + d[2] * sun.z)) * 180 / M_PI;
      const std::size_t i = y * grid.width() + x;
      const bool model = chi < 1.0;
      map.plane(0)[i] = model ? 100.0F : 1.0F;
      rv::sphere::set_pixel(
          map, i, model ? rv::sphere::Provenance::sun_model : rv::sphere::Provenance::measured);
    }
  const nlohmann::json aureole{{"bands", {{"R", {{"amplitude_at_1deg", 2.0}, {"exponent", 1.0}}}}}};
  const nlohmann::json p = sun_profile(map, sun, aureole);
  REQUIRE(p["bands"].size() == 1);
  const auto& band = p["bands"][0];
  std::size_t modelled = 0, measured = 0;
  for (std::size_t k = 0; k < band["angle_deg"].size(); ++k) {
    const double a = band["angle_deg"][k].get<double>();
    CHECK(band["law"][k].get<double>() == doctest::Approx(2.0 / a).epsilon(1e-12));
    if (band["modelled"][k].is_number()) {
      CHECK(band["modelled"][k].get<double>() == doctest::Approx(100.0));
      ++modelled;
    }
    if (band["measured"][k].is_number()) {
      CHECK(band["measured"][k].get<double>() == doctest::Approx(1.0));
      ++measured;
    }
  }
  // 0.35° pixels: the rings inside 1° hold modelled pixels, those beyond hold measured ones.
  CHECK(modelled >= 3);
  CHECK(measured >= 8);
  rv::test::TempDir dir("bundle-sun-fit");
  const auto files = write_sun_profile(dir.path(), p);
  CHECK(files.size() == 3);
  for (const auto& f : files)
    CHECK(fs::file_size(dir.path() / f) > 100);
  // The sun below the horizon: no profile.
  CHECK(sun_profile(map, {0.0, 0.6, -0.8}, aureole).is_null());
}
