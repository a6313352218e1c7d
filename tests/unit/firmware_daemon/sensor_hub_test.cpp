// rigd's sensor hub on real byte streams: a GNSS receiver (the real bu353s4.log) and a WXT
// station on pseudo-terminals, read through the serial path a rig uses; states, batches,
// gaps when a sensor goes quiet, and a device that disappears.
#include <doctest/doctest.h>

#include <boost/asio/io_context.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "pty_pair.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/sensor_hub.hpp"
#include "rv/firmware/transport/line_source.hpp"

namespace fw = rv::firmware;
using namespace std::chrono_literals;

namespace {

const char* const kWxt =
    "0R0,Dn=236D,Dm=283D,Dx=031D,Sn=0.0M,Sm=1.0M,Sx=2.2M,Ta=23.6C,Ua=14.2P,Pa=1026.6H,"
    "Rc=0.00M,Rd=0s,Ri=0.0M,Hc=0.0M,Hd=0s,Hi=0.0M,Th=24.2C,Vh=0.0N,Vs=12.4V,Vr=3.500V\r\n";

// The first `lines` lines of the real receiver log (several epochs).
std::string log_head(std::size_t lines) {
  std::ifstream in(RV_SHARED_DATA_DIR "/gnss/bu353s4.log");
  std::string line;
  std::string out;
  for (std::size_t i = 0; i < lines && std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    out += line + "\n";
    ++i;
  }
  return out;
}

struct Rig {
  rv::test::PtyPair gnss_pty;
  rv::test::PtyPair met_pty;
  fw::RigConfig config = fw::load_rig_config(RV_RIGS_DIR "/sim.toml");
  Rig() {
    config.gnss.source = fw::GnssSource::nmea_serial;
    config.gnss.device = gnss_pty.slave_path();
    config.met.source = fw::MetSource::wxt_serial;
    config.met.device = met_pty.slave_path();
    config.targets.push_back({"north_board", -37.7847883 + 0.0090045, 175.3148967, 100.0});
  }
};

std::int64_t now() { return fw::transport::monotonic_now_ns(); }

}  // namespace

TEST_CASE("sensor hub: a receiver and a station on serial lines are read, stored, ok") {
  const std::string log = log_head(40);
  if (log.empty()) {
    MESSAGE("skipped: ../shared/data/gnss/bu353s4.log is not here");
    return;
  }
  boost::asio::io_context io;
  Rig rig;
  fw::SensorHub hub(io, rig.config);
  hub.start();
  CHECK(hub.state(fw::HistorySensor::gnss, now()) == "connecting");
  REQUIRE(rv::test::run_until(io, [&] { return hub.state(fw::HistorySensor::gnss, now()) == "waiting"; }));
  REQUIRE(rv::test::write_all(io, rig.gnss_pty, log));
  REQUIRE(rv::test::write_all(io, rig.met_pty, kWxt));
  REQUIRE(rv::test::run_until(io, [&] {
    return hub.state(fw::HistorySensor::gnss, now()) == "ok" &&
           hub.state(fw::HistorySensor::met, now()) == "ok";
  }));
  CHECK(hub.problems(now()).empty());
  const fw::SensorBatch batch = hub.take_batch(now());
  REQUIRE_FALSE(batch.fixes.empty());
  // The log's first fix (checked by hand in the parser's tests): 37.7847883 S, 175.3148967 E.
  CHECK(batch.fixes.front().latitude_deg.value() == doctest::Approx(-37.7847883).epsilon(1e-9));
  CHECK(batch.fixes.front().longitude_deg.value() == doctest::Approx(175.3148967).epsilon(1e-9));
  REQUIRE(batch.met.size() == 1);
  CHECK(batch.met[0].air_temperature_c.value() == doctest::Approx(23.6));
  CHECK(batch.met[0].pressure_pa.value() == doctest::Approx(102660.0));
  // Nothing new since: the next batch is empty (no gap was seen: both were ok at once).
  CHECK(hub.take_batch(now()).empty());
  const auto status = hub.status(now());
  CHECK(status["gnss"]["state"] == "ok");
  CHECK(status["gnss"]["parser"]["decoded"].get<int>() > 0);
  CHECK(status["met"]["source"] == "wxt-serial");
  CHECK(hub.latest_fix().has_value());
  // UTM/MGRS of the fix and a named target 1 km due north of it (geodesic, WGS84: 1 km north
  // at 37.78 S is 0.0090045 deg of latitude).
  CHECK(status["gnss"]["latest"]["utm"]["zone"] == "60s");
  CHECK(status["gnss"]["latest"]["mgrs"].get<std::string>().rfind("60H", 0) == 0);
  REQUIRE(status["targets"].size() == 1);
  CHECK(status["targets"][0]["name"] == "north_board");
  CHECK(status["targets"][0]["range_m"].get<double>() == doctest::Approx(1000.0).epsilon(0.002));
  const double azimuth = status["targets"][0]["azimuth_deg"].get<double>();
  CHECK((azimuth < 0.5 || azimuth > 359.5));
  hub.stop();
}

TEST_CASE("sensor hub: a quiet sensor goes stale, opens a gap, closes it when it talks again") {
  boost::asio::io_context io;
  Rig rig;
  fw::SensorHubOptions options;
  options.met_stale_ns = 60'000'000;  // 60 ms, so the test need not wait two minutes
  fw::SensorHub hub(io, rig.config, options);
  hub.start();
  REQUIRE(rv::test::run_until(io, [&] { return hub.state(fw::HistorySensor::met, now()) == "waiting"; }));
  const fw::SensorBatch at_start = hub.take_batch(now());
  int opened = 0;
  for (const auto& gap : at_start.gaps) opened += gap.opened ? 1 : 0;
  CHECK(opened == 2);  // neither sensor has delivered yet: both histories start with a gap

  REQUIRE(rv::test::write_all(io, rig.met_pty, kWxt));
  REQUIRE(rv::test::run_until(io, [&] { return hub.state(fw::HistorySensor::met, now()) == "ok"; }));
  const fw::SensorBatch resumed = hub.take_batch(now());
  REQUIRE(resumed.gaps.size() == 1);
  CHECK_FALSE(resumed.gaps[0].opened);
  CHECK(resumed.gaps[0].at_ns == resumed.met.at(0).monotonic_ns);  // closed at the sample

  REQUIRE(rv::test::run_until(io, [&] { return hub.state(fw::HistorySensor::met, now()) == "stale"; }));
  const auto problems = hub.problems(now());
  bool named = false;
  for (const auto& problem : problems) named |= problem.find("met station") != std::string::npos &&
                                                problem.find("stale") != std::string::npos;
  CHECK(named);
  const fw::SensorBatch quiet = hub.take_batch(now());
  REQUIRE(quiet.gaps.size() == 1);
  CHECK(quiet.gaps[0].opened);
  CHECK(quiet.gaps[0].at_ns == resumed.met.at(0).monotonic_ns);  // the history stops there
  hub.stop();
}

TEST_CASE("sensor hub: an outage after a partial NMEA epoch is a gap as long as the outage") {
  // Issue 22: a GGA without its RMC, then silence, was recorded as a 1 s gap: the reader holds
  // the partial epoch and emits it, stamped before the outage, only when the next sentence
  // comes — and that old fix closed the gap. It must close at the first fix after it.
  boost::asio::io_context io;
  Rig rig;
  fw::SensorHubOptions options;
  options.gnss_stale_ns = 60'000'000;  // 60 ms
  fw::SensorHub hub(io, rig.config, options);
  hub.start();
  REQUIRE(rv::test::run_until(
      io, [&] { return hub.state(fw::HistorySensor::gnss, now()) == "waiting"; }));
  REQUIRE(rv::test::write_all(
      io, rig.gnss_pty,
      "$GPGGA,030719.000,3747.0873,S,17518.8938,E,1,08,1.1,59.9,M,23.7,M,,0000*7D\n"
      "$GPGSA,A,3,17,28,06,01,30,20,26,13,,,,,1.8,1.1,1.5*33\n"
      "$GPRMC,030719.000,A,3747.0873,S,17518.8938,E,0.69,181.39,311214,,,A*7D\n"
      "$GPGGA,030720.000,3747.0875,S,17518.8938,E,1,08,1.1,59.8,M,23.7,M,,0000*70\n"));
  REQUIRE(
      rv::test::run_until(io, [&] { return hub.state(fw::HistorySensor::gnss, now()) == "ok"; }));
  (void)hub.take_batch(now());
  REQUIRE(
      rv::test::run_until(io, [&] { return hub.state(fw::HistorySensor::gnss, now()) != "ok"; }));
  const std::int64_t outage_seen = now();
  const fw::SensorBatch quiet = hub.take_batch(outage_seen);
  REQUIRE(quiet.gaps.size() == 1);
  CHECK(quiet.gaps[0].opened);
  std::this_thread::sleep_for(200ms);  // the outage goes on
  const std::int64_t resumed_at = now();
  REQUIRE(rv::test::write_all(
      io, rig.gnss_pty,
      "$GPGGA,030721.000,3747.0876,S,17518.8934,E,1,08,1.1,60.1,M,23.7,M,,0000*7D\n"
      "$GPRMC,030721.000,A,3747.0876,S,17518.8934,E,0.89,181.39,311214,,,A*71\n"));
  REQUIRE(
      rv::test::run_until(io, [&] { return hub.state(fw::HistorySensor::gnss, now()) == "ok"; }));
  const fw::SensorBatch back = hub.take_batch(now());
  REQUIRE(back.gaps.size() == 1);
  CHECK_FALSE(back.gaps[0].opened);
  // Closed at the new epoch, after the outage — not at the held one stamped before it.
  CHECK(back.gaps[0].at_ns >= resumed_at);
  CHECK(back.gaps[0].at_ns - quiet.gaps[0].at_ns >= 200'000'000);
  MESSAGE("fault figures: an outage after a partial NMEA epoch: 1 gap injected, 1 recorded, "
          << (back.gaps[0].at_ns - quiet.gaps[0].at_ns) / 1'000'000
          << " ms long (the outage: over 200 ms)");
  hub.stop();
}

TEST_CASE("sensor hub: a receiver that disappears is reported disconnected, naming it") {
  boost::asio::io_context io;
  Rig rig;
  fw::SensorHub hub(io, rig.config);
  hub.start();
  REQUIRE(rv::test::run_until(io, [&] { return hub.state(fw::HistorySensor::gnss, now()) == "waiting"; }));
  rig.gnss_pty.close_master();
  REQUIRE(rv::test::run_until(io, [&] { return hub.state(fw::HistorySensor::gnss, now()) == "disconnected"; }));
  bool named = false;
  for (const auto& problem : hub.problems(now()))
    named |= problem.find(rig.gnss_pty.slave_path()) != std::string::npos;
  CHECK(named);
  hub.stop();
}

TEST_CASE("sensor hub: a rig without sensors has nothing to report") {
  boost::asio::io_context io;
  fw::RigConfig config = fw::load_rig_config(RV_RIGS_DIR "/sim.toml");
  config.gnss.source = fw::GnssSource::none;
  config.met.source = fw::MetSource::none;
  fw::SensorHub hub(io, config);
  hub.start();
  CHECK(hub.state(fw::HistorySensor::gnss, now()) == "absent");
  CHECK(hub.problems(now()).empty());
  CHECK(hub.take_batch(now()).empty());
}
