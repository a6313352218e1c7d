// The two ways rigd reads a receiver must agree: the real bu353s4.log replayed (a) through a
// pseudo-terminal into SerialLineSource and rv_sensors' NmeaReader, and (b) through gpsfake
// into a real gpsd, then GpsdLineSource and GpsdJsonParser. Fixes of the same UTC epoch must
// give the same position: gpsd parses the same sentences, so they agree to rounding.
#include <doctest/doctest.h>

#include <boost/asio/ip/tcp.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "gpsfake_process.hpp"
#include "pty_pair.hpp"
#include "rv/firmware/sensors/gpsd_json.hpp"
#include "rv/firmware/sensors/nmea_reader.hpp"
#include "rv/firmware/transport/gpsd_line_source.hpp"
#include "rv/firmware/transport/serial_line_source.hpp"
#include "scratch_dir.hpp"

namespace transport = rv::firmware::transport;
namespace sensors = rv::firmware::sensors;

TEST_CASE("receiver log: the serial path and the gpsd path give the same fixes") {
  const std::filesystem::path log = std::filesystem::path(RV_SHARED_DATA_DIR) / "gnss/bu353s4.log";
  if (!std::filesystem::exists(log)) {
    MESSAGE("skipped: " << log << " is absent");
    return;
  }
  if (const std::string missing = rv::test::GpsfakeProcess::missing_tools(); !missing.empty()) {
    MESSAGE("skipped: " << missing << " (install gpsd and gpsd-clients to run this test)");
    return;
  }
  boost::asio::io_context io;

  // (a) The serial path.
  std::map<std::int64_t, sensors::GnssFix> by_serial;
  sensors::NmeaReader nmea({[&](const sensors::GnssFix& fix) {
                              if (fix.utc_unix_ms && fix.has_position())
                                by_serial[*fix.utc_unix_ms] = fix;
                            },
                            {}});
  rv::test::PtyPair pty;
  transport::SerialLineOptions serial_options;
  serial_options.device = pty.slave_path();
  transport::SerialLineSource serial(
      io, serial_options, [&](std::string_view line, std::int64_t t) { nmea.feed_line(line, t); });
  serial.start();
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  REQUIRE(rv::test::run_until(io, [&] { return serial.stats().connects == 1; }));
  REQUIRE(rv::test::write_all(io, pty, text.str()));
  rv::test::run_until(
      io, [&] { return false; }, std::chrono::milliseconds(200));
  nmea.flush();
  REQUIRE(by_serial.size() >= 20);

  // (b) The gpsd path.
  rv::test::TempDir dir("receiver-paths");
  const std::uint16_t port = rv::test::free_loopback_port();
  rv::test::GpsfakeProcess gpsfake(log, port, dir);
  std::map<std::int64_t, sensors::GnssFix> by_gpsd;
  sensors::GpsdJsonParser gpsd_parser({[&](const sensors::GnssFix& fix) {
                                         if (fix.utc_unix_ms && fix.has_position())
                                           by_gpsd[*fix.utc_unix_ms] = fix;
                                       },
                                       {}});
  transport::GpsdLineOptions gpsd_options;
  gpsd_options.port = port;
  gpsd_options.backoff = {.initial_ms = 20, .max_ms = 100, .factor = 2.0};
  transport::GpsdLineSource gpsd(io, gpsd_options, [&](std::string_view line, std::int64_t t) {
    gpsd_parser.feed_line(line, t);
  });
  gpsd.start();
  std::string why;
  rv::test::run_until(
      io, [&] { return by_gpsd.size() >= 8 || gpsfake.exited(why); },
      std::chrono::milliseconds(10000));
  if (by_gpsd.empty() && gpsfake.exited(why)) {
    MESSAGE("skipped: gpsfake did not start a gpsd: " << why);
    return;
  }
  REQUIRE(by_gpsd.size() >= 8);

  // Epochs are matched by content, not by time: gpsd 3.22 moves this 2014 log's dates 1024
  // GPS weeks (plus the 13 s of leap seconds since) into the future — its GPS week-rollover
  // heuristic for dates older than its build — so its UTC cannot be compared with the log's.
  // (A receiver in the field reports the current date, which gpsd leaves alone.)
  int matched = 0;
  for (const auto& [utc_ms, from_gpsd] : by_gpsd) {
    bool found = false;
    for (const auto& [serial_utc_ms, from_serial] : by_serial) {
      // The sentences carry 1e-4 arc minutes (1.7e-6 deg): both parse the same digits.
      const bool same_position =
          std::abs(*from_gpsd.latitude_deg - *from_serial.latitude_deg) < 1e-8 &&
          std::abs(*from_gpsd.longitude_deg - *from_serial.longitude_deg) < 1e-8;
      // gpsd's altHAE is GGA's altitude plus its geoid separation, as ours is (0.1 m digits).
      // gpsd's first report of a replay may come from RMC alone (no height), depending on
      // how gpsfake's pacing met gpsd's epoch logic: then only the position is compared.
      const bool same_height =
          !from_gpsd.ellipsoidal_height_m || !from_serial.ellipsoidal_height_m ||
          std::abs(*from_gpsd.ellipsoidal_height_m - *from_serial.ellipsoidal_height_m) < 1e-3;
      const bool same_second = (utc_ms - serial_utc_ms) % 1000 == 0;
      if (same_position && same_height && same_second) {
        found = true;
        break;
      }
    }
    CAPTURE(utc_ms);
    // gpsd's first report of a replay is made from whatever part of the first epoch it had
    // seen when gpsfake's pacing let it report (seen once under ASan: it matched no serial
    // fix); every later one must be one of ours.
    if (utc_ms != by_gpsd.begin()->first)
      CHECK(found);
    matched += found ? 1 : 0;
  }
  const std::int64_t shift_s = (by_gpsd.begin()->first - by_serial.begin()->first) / 1000;
  MESSAGE(by_serial.size() << " fixes by the serial path, " << by_gpsd.size() << " by gpsd, "
                           << matched << " of them found in the serial path; gpsd's dates are "
                           << shift_s << " s later than the log's");
  CHECK(matched >= static_cast<int>(by_gpsd.size()) - 1);
}
