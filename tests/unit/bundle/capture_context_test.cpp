// What rview bundle reads from a session, on sessions written by the real session store:
// time with its source (free-running included), the GNSS fix and the met values chosen for
// the capture, the images by camera role; and the refusals: no such capture, an incomplete
// capture, a capture without a position (the sun needs the place), an existing output.
#include <doctest/doctest.h>

#include <filesystem>

#include "rv/bundle/bundle.hpp"
#include "rv/bundle/capture_context.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/session.hpp"
#include "scratch_dir.hpp"

namespace fs = std::filesystem;
namespace fw = rv::firmware;
using namespace rv::bundle;

namespace {

constexpr std::int64_t kMono = 5'000'000'000;
constexpr std::int64_t kUtc = 1781000000'000000000LL;  // 2026-06-09T10:13:20Z

fw::CaptureId add_capture(fw::Session& s, std::int64_t mono, fw::UtcSource source,
                          bool with_sensors) {
  const fw::CaptureTime time{.monotonic_ns = mono, .utc_ns = kUtc + mono, .utc_source = source};
  const auto id = s.begin_capture({.requested = time});
  for (const char* cam : {"sky", "ground", "range"})
    s.record_camera(id, {.camera_id = cam});
  s.add_file(id, "sky", "DSC_1.NEF", "not a raw: never decoded by these tests");
  s.add_file(id, "ground", "DSC_2.NEF", "not a raw either");
  s.set_download_state(id, "range", fw::DownloadState::absent);
  if (with_sensors)
    s.record_capture_sensors(id, s.sensors_at(mono), time);
  (void)s.finish_capture(id, {});
  return id;
}

}  // namespace

TEST_CASE("the capture's time, place, weather and images come from the session, read-only") {
  const rv::test::TempDir tmp("bundle-context");
  fs::path dir;
  {
    fw::Session s = fw::Session::create(tmp.path(), RV_TEST_RIG, "day");
    dir = s.directory();
    rv::firmware::sensors::GnssFix fix;
    fix.monotonic_ns = kMono - 1'000'000'000;
    fix.latitude_deg = 42.5128;
    fix.longitude_deg = -83.0353;
    fix.ellipsoidal_height_m = 155.0;
    s.record_gnss({fix});
    rv::firmware::sensors::MetSample met;
    met.monotonic_ns = kMono - 2'000'000'000;
    met.air_temperature_c = 21.5;
    met.pressure_pa = 99'000.0;
    s.record_met({met});
    add_capture(s, kMono, fw::UtcSource::free_running, true);
  }
  const auto before = fs::last_write_time(dir / "session.sqlite");
  const CaptureContext c = read_capture_context(dir, 1);
  CHECK(fs::last_write_time(dir / "session.sqlite") == before);
  CHECK(c.utc_ns == kUtc + kMono);
  CHECK(c.utc_source == "free_running");
  REQUIRE(c.site.has_value());
  CHECK(c.site->latitude_deg == doctest::Approx(42.5128));
  CHECK(c.site->height_m == doctest::Approx(155.0));
  CHECK(c.site->height_reference == "ellipsoid");
  CHECK(c.site->age_ns == 1'000'000'000);
  REQUIRE(c.met.is_object());
  CHECK(c.met["pressure_pa"].get<double>() == doctest::Approx(99'000.0));
  CHECK_FALSE(c.met.contains("relative_humidity_percent"));  // absent stays absent
  CHECK(c.images_by_role.size() == 2);                       // the range camera did not fire
  CHECK(c.images_by_role.at("up").filename() == "sky-DSC_1.NEF");
  CHECK(c.images_by_role.at("down").filename() == "ground-DSC_2.NEF");
  CHECK_THROWS_WITH_AS(read_capture_context(dir, 7), doctest::Contains("no such capture"),
                       rv::Error);
}

TEST_CASE("a capture without a position, without sensors or incomplete is refused, naming why") {
  const rv::test::TempDir tmp("bundle-refusals");
  fs::path dir;
  {
    fw::Session s = fw::Session::create(tmp.path(), RV_TEST_RIG, "night");
    dir = s.directory();
    add_capture(s, kMono, fw::UtcSource::gnss, true);       // 1: no GNSS fix in the session
    add_capture(s, 2 * kMono, fw::UtcSource::gnss, false);  // 2: no capture_sensors row
    const auto id = s.begin_capture({.requested = {.monotonic_ns = 3 * kMono, .utc_ns = kUtc}});
    s.mark_incomplete(id, "test: the range camera never answered");  // 3
  }
  const CaptureContext c = read_capture_context(dir, 1);
  CHECK_FALSE(c.site.has_value());
  CHECK(c.met.is_null());
  CalibrationSet none;
  none.file = tmp.path() / "calibration.toml";
  CHECK_THROWS_WITH_AS(build_bundle(c, none, RV_TEST_RIG, tmp.path() / "bundle", {}),
                       doctest::Contains("capture without a position"), rv::Error);
  CHECK_FALSE(fs::exists(tmp.path() / "bundle"));
  CHECK_THROWS_WITH_AS(read_capture_context(dir, 2),
                       doctest::Contains("capture without its time and sensors"), rv::Error);
  CHECK_THROWS_WITH_AS(read_capture_context(dir, 3), doctest::Contains("is not complete"),
                       rv::Error);
  fs::create_directories(tmp.path() / "exists");
  CHECK_THROWS_WITH_AS(build_bundle(c, none, RV_TEST_RIG, tmp.path() / "exists", {}),
                       doctest::Contains("will not overwrite"), rv::Error);
}
