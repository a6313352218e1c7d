// rigd's sensor hub on real byte streams: a GNSS receiver (the real bu353s4.log) and a WXT
// station on pseudo-terminals, read through the serial path a rig uses; states, batches,
// gaps when a sensor goes quiet, and a device that disappears.
#include <doctest/doctest.h>

#include <boost/asio/io_context.hpp>

#include <cstdio>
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
    if (line.empty() || line[0] == '#')
      continue;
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

std::int64_t now() {
  return fw::transport::monotonic_now_ns();
}

// "$BODY*hh\n" with the NMEA checksum (XOR of the body's bytes, NMEA 0183 §5.2.1).
std::string nmea_sentence(const std::string& body) {
  unsigned char sum = 0;
  for (const char c : body)
    sum ^= static_cast<unsigned char>(c);
  char tail[8];
  std::snprintf(tail, sizeof tail, "*%02X\n", sum);
  return "$" + body + tail;
}

// hhmmss.sss of 03:07:00 UTC + `second` (negative: earlier).
std::string utc_text(int second) {
  const int t = 3 * 3600 + 7 * 60 + second;
  char text[16];
  std::snprintf(text, sizeof text, "%02d%02d%02d.000", (t / 3600) % 24, (t / 60) % 60, t % 60);
  return text;
}

// An RMC with a valid fix at 03:07:00 + `second` on 31 Dec 2014.
std::string rmc_sentence(int second) {
  return nmea_sentence("GPRMC," + utc_text(second) +
                       ",A,3747.0873,S,17518.8938,E,0.69,181.39,311214,,,A");
}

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
  REQUIRE(rv::test::run_until(
      io, [&] { return hub.state(fw::HistorySensor::gnss, now()) == "waiting"; }));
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
  REQUIRE(rv::test::run_until(
      io, [&] { return hub.state(fw::HistorySensor::met, now()) == "waiting"; }));
  const fw::SensorBatch at_start = hub.take_batch(now());
  int opened = 0;
  for (const auto& gap : at_start.gaps)
    opened += gap.opened ? 1 : 0;
  CHECK(opened == 2);  // neither sensor has delivered yet: both histories start with a gap

  REQUIRE(rv::test::write_all(io, rig.met_pty, kWxt));
  REQUIRE(
      rv::test::run_until(io, [&] { return hub.state(fw::HistorySensor::met, now()) == "ok"; }));
  const fw::SensorBatch resumed = hub.take_batch(now());
  REQUIRE(resumed.gaps.size() == 1);
  CHECK_FALSE(resumed.gaps[0].opened);
  CHECK(resumed.gaps[0].at_ns == resumed.met.at(0).monotonic_ns);  // closed at the sample

  REQUIRE(
      rv::test::run_until(io, [&] { return hub.state(fw::HistorySensor::met, now()) == "stale"; }));
  const auto problems = hub.problems(now());
  bool named = false;
  for (const auto& problem : problems)
    named |= problem.find("met station") != std::string::npos &&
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
  REQUIRE(rv::test::run_until(
      io, [&] { return hub.state(fw::HistorySensor::gnss, now()) == "waiting"; }));
  rig.gnss_pty.close_master();
  REQUIRE(rv::test::run_until(
      io, [&] { return hub.state(fw::HistorySensor::gnss, now()) == "disconnected"; }));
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

TEST_CASE("sensor hub: a babbling receiver is garbled, not stale, and its gap says so") {
  // Issue 22's outages of every shape: a receiver at the wrong baud rate (or speaking another
  // protocol) sends lines all the time, none of them a sentence. It must not look "waiting"
  // for ever, nor "stale" as if it had gone quiet: the technician is told it is garbled.
  boost::asio::io_context io;
  Rig rig;
  fw::SensorHubOptions options;
  options.gnss_stale_ns = 80'000'000;  // 80 ms
  fw::SensorHub hub(io, rig.config, options);
  hub.start();
  REQUIRE(rv::test::run_until(
      io, [&] { return hub.state(fw::HistorySensor::gnss, now()) == "waiting"; }));
  // Line noise from the start: wrong baud rate.
  REQUIRE(rv::test::write_all(io, rig.gnss_pty,
                              "\x8f\xfe~x\x01\n$G\xd0G\xaa,,\n\xf0\xf0\xf0\n?~~??\n"));
  REQUIRE(rv::test::run_until(
      io, [&] { return hub.state(fw::HistorySensor::gnss, now()) == "garbled"; }));
  bool told = false;
  for (const auto& problem : hub.problems(now()))
    told |= problem.find("receiving but not understood") != std::string::npos &&
            problem.find("wrong baud rate") != std::string::npos;
  CHECK(told);
  // It comes right (the baud rate fixed): ok, with the epoch recorded.
  REQUIRE(rv::test::write_all(
      io, rig.gnss_pty,
      "$GPGGA,030719.000,3747.0873,S,17518.8938,E,1,08,1.1,59.9,M,23.7,M,,0000*7D\n"
      "$GPRMC,030719.000,A,3747.0873,S,17518.8938,E,0.69,181.39,311214,,,A*7D\n"
      "$GPGGA,030720.000,3747.0875,S,17518.8938,E,1,08,1.1,59.8,M,23.7,M,,0000*70\n"));
  REQUIRE(
      rv::test::run_until(io, [&] { return hub.state(fw::HistorySensor::gnss, now()) == "ok"; }));
  (void)hub.take_batch(now());
  // Then it babbles again (a loose connector): the gap opened is "garbled", at the last fix.
  const std::int64_t babble_from = now();
  for (int i = 0; i < 12; ++i) {
    REQUIRE(rv::test::write_all(io, rig.gnss_pty, "\xfe\xfe\x13garbage\xff\n"));
    std::this_thread::sleep_for(10ms);
  }
  REQUIRE(rv::test::run_until(
      io, [&] { return hub.state(fw::HistorySensor::gnss, now()) == "garbled"; }));
  const fw::SensorBatch batch = hub.take_batch(now());
  REQUIRE(batch.gaps.size() == 1);
  CHECK(batch.gaps[0].opened);
  CHECK(batch.gaps[0].reason == "garbled");
  CHECK(batch.gaps[0].at_ns < babble_from);  // the history stops at the last good fix
  CHECK(batch.fixes.empty());                // nothing was made of the noise
  const auto status = hub.status(now());
  CHECK(status["gnss"]["state"] == "garbled");
  CHECK(status["gnss"]["lines_since_sample"].get<int>() >= 3);
  MESSAGE(
      "fault figures: a babbling receiver: 2 babbles injected, state garbled both times, 1 gap "
      "recorded as garbled, 0 fixes made of noise");
  hub.stop();
}

TEST_CASE("sensor hub: a jump of the receiver's clock is reported until it runs steadily") {
  // The other shape: the receiver's UTC leaps (a week-number rollover, a bad almanac) while
  // its positions stay good. The jump is measured against the rig's monotonic clock; the
  // fixes are kept as given (the history keeps samples as received) and the rig is told.
  boost::asio::io_context io;
  Rig rig;
  fw::SensorHub hub(io, rig.config);
  hub.start();
  REQUIRE(rv::test::run_until(
      io, [&] { return hub.state(fw::HistorySensor::gnss, now()) == "waiting"; }));
  const auto epoch = [](int second) {
    return nmea_sentence(std::string("GPGGA,") + utc_text(second) +
                         ",3747.0873,S,17518.8938,E,1,08,1.1,59.9,M,23.7,M,,0000") +
           rmc_sentence(second);
  };
  // Three steady epochs, 100 ms apart in the rig's time but 1 s apart in the receiver's: the
  // test runs faster than a receiver; the jump threshold (2 s) is well above that skew.
  for (int s = 0; s < 3; ++s) {
    REQUIRE(rv::test::write_all(io, rig.gnss_pty, epoch(s)));
    std::this_thread::sleep_for(100ms);
  }
  REQUIRE(
      rv::test::run_until(io, [&] { return hub.state(fw::HistorySensor::gnss, now()) == "ok"; }));
  for (const auto& problem : hub.problems(now()))
    CHECK(problem.find("jumped") == std::string::npos);
  // One hour forward, then steady again.
  for (int s = 3; s < 3 + 12; ++s) {
    REQUIRE(rv::test::write_all(io, rig.gnss_pty, epoch(s + 3600)));
    std::this_thread::sleep_for(20ms);
    if (s == 5) {
      (void)rv::test::run_until(
          io, [&] { return hub.status(now())["gnss"]["time_jumps"]["count"] == 1; });
      bool told = false;
      for (const auto& problem : hub.problems(now()))
        told |= problem.find("clock jumped by +") != std::string::npos;
      CHECK(told);
    }
  }
  REQUIRE(rv::test::run_until(io, [&] {
    return hub.status(now())["gnss"]["time_jumps"]["steady_fixes_since"].get<int>() >= 10;
  }));
  const auto status = hub.status(now());
  CHECK(status["gnss"]["time_jumps"]["count"] == 1);
  CHECK(status["gnss"]["time_jumps"]["last_jump_s"].get<double>() > 3000.0);
  for (const auto& problem : hub.problems(now()))
    CHECK(problem.find("jumped") == std::string::npos);
  MESSAGE("fault figures: a receiver clock jump of +1 h: 1 injected, 1 detected ("
          << status["gnss"]["time_jumps"]["last_jump_s"].get<double>()
          << " s), reported until 10 steady fixes, then cleared");
  hub.stop();
}

TEST_CASE("sensor hub: a clock that goes backwards is a jump, a serial stall is not") {
  boost::asio::io_context io;
  Rig rig;
  fw::SensorHub hub(io, rig.config);
  hub.start();
  REQUIRE(rv::test::run_until(
      io, [&] { return hub.state(fw::HistorySensor::gnss, now()) == "waiting"; }));
  const auto rmc = rmc_sentence;
  const auto jumps = [&] { return hub.status(now())["gnss"]["time_jumps"]["count"].get<int>(); };
  // A stall: epoch 0, then 2.5 s of rig time with nothing, then epochs 1-4 in one burst.
  REQUIRE(rv::test::write_all(io, rig.gnss_pty, rmc(0)));
  std::this_thread::sleep_for(2500ms);
  REQUIRE(rv::test::write_all(io, rig.gnss_pty, rmc(1) + rmc(2) + rmc(3) + rmc(4)));
  REQUIRE(rv::test::run_until(
      io, [&] { return hub.status(now())["gnss"]["parser"]["decoded"].get<int>() >= 4; }));
  CHECK(jumps() == 0);
  // Backwards by a minute: a jump.
  REQUIRE(rv::test::write_all(io, rig.gnss_pty, rmc(-60) + rmc(-59)));
  REQUIRE(rv::test::run_until(io, [&] { return jumps() == 1; }));
  CHECK(hub.status(now())["gnss"]["time_jumps"]["last_jump_s"].get<double>() < -60.0);
  hub.stop();
}
