// start_simulated_sensors: gnss.tty and met.tty in a directory, read through SerialLineSource
// and parsed by the rig's own parsers, as rigd --sim reads them; replay instead of the
// generated NMEA; stop() removes the devices.
#include <doctest/doctest.h>

#include <boost/asio/io_context.hpp>

#include <filesystem>
#include <memory>
#include <vector>

#include "pty_pair.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/sensor_sim/simulated_sensors.hpp"
#include "rv/firmware/sensors/nmea_reader.hpp"
#include "rv/firmware/sensors/wxt_parser.hpp"
#include "scratch_dir.hpp"
#include "sim_test_support.hpp"

namespace sim = rv::firmware::sensor_sim;
namespace sensors = rv::firmware::sensors;
namespace transport = rv::firmware::transport;
using namespace std::chrono_literals;

namespace {

rv::firmware::RigConfig sim_rig() {
  rv::firmware::RigConfig config;
  config.source_file = "rigs/sim.toml";
  config.gnss.source = rv::firmware::GnssSource::sim;
  config.gnss.position = rv::firmware::SimulatedPosition{
      .latitude_deg = 42.5128, .longitude_deg = -83.0353, .height_m = 155.0};
  config.met.source = rv::firmware::MetSource::sim;
  return config;
}

// A clock that advances one second per call, from midsummer noon UTC.
sim::UtcClock stepping_clock() {
  auto t = std::make_shared<std::int64_t>(sim::unix_ms_of_date(2024, 6, 21) + 43'200'000);
  return [t] { return *t += 1000; };
}

}  // namespace

TEST_CASE("rigd --sim's devices: NMEA fixes on gnss.tty and WXT samples on met.tty") {
  rv::test::TempDir dir("sensor-sim-facade");
  boost::asio::io_context io;
  // Options set member by member: GCC 12 -O3 warns (maybe-uninitialized, a false positive)
  // on a designated-initializer temporary of this nested aggregate.
  sim::SimulatedSensorsOptions options;
  options.gnss_period = 10ms;
  options.met_period = 20ms;
  options.utc_clock = stepping_clock();
  auto sensors_sim = sim::start_simulated_sensors(io, sim_rig(), dir / "dev", options);
  const sim::SimulatedSensorPaths paths = sensors_sim->paths();
  REQUIRE(paths.gnss);
  REQUIRE(paths.met);
  CHECK(*paths.gnss == dir / "dev" / "gnss.tty");
  CHECK(*paths.met == dir / "dev" / "met.tty");

  std::vector<sensors::GnssFix> fixes;
  std::vector<sensors::MetSample> samples;
  sensors::NmeaReader nmea({.on_fix = [&](const sensors::GnssFix& f) { fixes.push_back(f); }});
  sensors::WxtParser wxt([&](const sensors::MetSample& s) { samples.push_back(s); });
  transport::SerialLineSource gnss_source(
      io, rv::test::serial_options(paths.gnss->string(), sim::kSimulatedGnssBaud),
      [&](std::string_view line, std::int64_t t) { nmea.feed_line(line, t); });
  transport::SerialLineSource met_source(
      io, rv::test::serial_options(paths.met->string(), sim::kSimulatedMetBaud),
      [&](std::string_view line, std::int64_t t) { wxt.feed_line(line, t); });
  gnss_source.start();
  met_source.start();
  REQUIRE(rv::test::run_until(io, [&] { return fixes.size() >= 3 && samples.size() >= 3; }));
  CHECK(nmea.counters().rejected_total() == 0);
  CHECK(wxt.counters().rejected_total() == 0);
  for (const auto& fix : fixes) {
    REQUIRE(fix.has_position());
    CHECK(rv::test::distance_m(42.5128, -83.0353, *fix.latitude_deg, *fix.longitude_deg) < 5.0);
    REQUIRE(fix.utc_unix_ms);
    CHECK(*fix.utc_unix_ms % 1000 == 0);
  }
  CHECK(samples.back().air_temperature_c.has_value());
  gnss_source.stop();
  met_source.stop();
  sensors_sim->stop();
  CHECK_FALSE(std::filesystem::exists(std::filesystem::symlink_status(*paths.gnss)));
  CHECK_FALSE(std::filesystem::exists(std::filesystem::symlink_status(*paths.met)));
}

TEST_CASE("a GNSS log replayed on gnss.tty instead of the generated stream") {
  const std::filesystem::path log = std::filesystem::path(RV_SHARED_DATA_DIR) / "gnss/bu353s4.log";
  if (!std::filesystem::exists(log)) {
    MESSAGE("skipped: " << log << " is absent");
    return;
  }
  rv::test::TempDir dir("sensor-sim-facade-replay");
  boost::asio::io_context io;
  rv::firmware::RigConfig config;  // a field rig: no simulated sources
  sim::SimulatedSensorsOptions options;
  options.gnss_replay_log = log;
  options.gnss_period = 10ms;
  auto sensors_sim = sim::start_simulated_sensors(io, config, dir, options);
  REQUIRE(sensors_sim->paths().gnss);
  CHECK_FALSE(sensors_sim->paths().met);
  std::vector<sensors::GnssFix> fixes;
  sensors::NmeaReader nmea({.on_fix = [&](const sensors::GnssFix& f) { fixes.push_back(f); }});
  transport::SerialLineSource source(
      io, rv::test::serial_options(sensors_sim->paths().gnss->string()),
      [&](std::string_view line, std::int64_t t) { nmea.feed_line(line, t); });
  source.start();
  REQUIRE(rv::test::run_until(io, [&] { return fixes.size() >= 3; }));
  // The first fix of bu353s4.log: 37 47.0873 S, 175 18.8938 E.
  CHECK(*fixes[0].latitude_deg == doctest::Approx(-(37.0 + 47.0873 / 60.0)));
  CHECK(*fixes[0].longitude_deg == doctest::Approx(175.0 + 18.8938 / 60.0));
  source.stop();
}

TEST_CASE("an NMEA weather log replayed on met.tty, read by the NMEA station parser") {
  // The project's copy of gpsd's bundg_zeus_9.log (rigs/replay/), which the main job
  // replays: its weather is MWV wind (XDR temperature and barometer come empty).
  const std::filesystem::path log = std::filesystem::path(RV_RIGS_DIR) / "replay/bundg_zeus_9.log";
  rv::test::TempDir dir("sensor-sim-facade-met-replay");
  boost::asio::io_context io;
  rv::firmware::RigConfig config;  // a field rig: no simulated sources
  sim::SimulatedSensorsOptions options;
  options.met_replay_log = log;
  options.met_replay_period = 10ms;
  auto sensors_sim = sim::start_simulated_sensors(io, config, dir, options);
  CHECK_FALSE(sensors_sim->paths().gnss);
  REQUIRE(sensors_sim->paths().met);
  std::vector<sensors::MetSample> samples;
  sensors::NmeaReader nmea({.on_met = [&](const sensors::MetSample& m) { samples.push_back(m); }});
  transport::SerialLineSource source(
      io, rv::test::serial_options(sensors_sim->paths().met->string()),
      [&](std::string_view line, std::int64_t t) { nmea.feed_line(line, t); });
  source.start();
  REQUIRE(rv::test::run_until(io, [&] { return samples.size() >= 3; }));
  // Wind arrives (MWV), and the empty XDR temperature stays absent rather than becoming 0.
  bool wind = false;
  for (const auto& m : samples)
    wind = wind || m.wind_speed_m_s.has_value();
  CHECK(wind);
  for (const auto& m : samples)
    CHECK_FALSE(m.air_temperature_c.has_value());  // sent empty
  source.stop();
  sensors_sim->stop();
}

TEST_CASE("a generated GNSS stream without a position is one clear error") {
  rv::test::TempDir dir("sensor-sim-facade-error");
  boost::asio::io_context io;
  rv::firmware::RigConfig config = sim_rig();
  config.gnss.position.reset();
  CHECK_THROWS_WITH_AS(sim::start_simulated_sensors(io, config, dir),
                       doctest::Contains("gives no position"), rv::Error);
  config.gnss.source = rv::firmware::GnssSource::none;
  sim::SimulatedSensorsOptions replay;
  replay.gnss_replay_log = dir / "none.log";
  CHECK_THROWS_WITH_AS(sim::start_simulated_sensors(io, config, dir, replay),
                       doctest::Contains("none.log"), rv::Error);
}
