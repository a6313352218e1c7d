// GpsdLineSource against the real gpsd: gpsfake replays the BU-353-S4 log through a pty
// into gpsd, and the source must receive TPV reports whose position is the log's first fix.
#include <doctest/doctest.h>

#include <boost/asio/ip/tcp.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gpsfake_process.hpp"
#include "pty_pair.hpp"
#include "rv/firmware/transport/gpsd_line_source.hpp"
#include "scratch_dir.hpp"

namespace transport = rv::firmware::transport;

TEST_CASE("gpsd through gpsfake: TPV reports of bu353s4.log arrive with the log's position") {
  const std::filesystem::path log = std::filesystem::path(RV_SHARED_DATA_DIR) / "gnss/bu353s4.log";
  if (!std::filesystem::exists(log)) {
    MESSAGE("skipped: " << log << " is absent");
    return;
  }
  if (const std::string missing = rv::test::GpsfakeProcess::missing_tools(); !missing.empty()) {
    MESSAGE("skipped: " << missing << " (install gpsd and gpsd-clients to run this test)");
    return;
  }
  rv::test::TempDir dir("transport-gpsfake");
  const std::uint16_t port = rv::test::free_loopback_port();
  rv::test::GpsfakeProcess gpsfake(log, port, dir);

  boost::asio::io_context io;
  std::vector<nlohmann::json> tpv;
  std::vector<std::string> classes;
  transport::GpsdLineOptions options;
  options.port = port;
  options.backoff = {.initial_ms = 20, .max_ms = 100, .factor = 2.0};  // until gpsd listens
  transport::GpsdLineSource source(io, options, [&](std::string_view line, std::int64_t) {
    const auto report = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    REQUIRE_FALSE(report.is_discarded());
    classes.push_back(report.value("class", ""));
    if (report.value("class", "") == "TPV" && report.contains("lat") && report.contains("lon"))
      tpv.push_back(report);
  });
  source.start();
  std::string why;
  constexpr std::size_t kWanted = 5;
  rv::test::run_until(
      io, [&] { return tpv.size() >= kWanted || gpsfake.exited(why); },
      std::chrono::milliseconds(8000));
  if (gpsfake.exited(why) && source.stats().connects == 0) {
    MESSAGE("skipped: gpsfake did not start a gpsd: " << why);
    return;
  }
  const auto stats = source.stats();
  MESSAGE("gpsd: " << stats.lines << " lines, " << tpv.size() << " TPV with a position, "
                   << stats.failures << " refused connects before gpsd listened");
  REQUIRE(tpv.size() >= kWanted);
  REQUIRE(!classes.empty());
  CHECK(classes.front() == "VERSION");  // the banner came first, then WATCH was sent
  // First fix of the log: $GPGGA,030719.000,3747.0873,S,17518.8938,E,1,08,1.1,59.9,M,23.7,M
  // = 37 deg 47.0873' S, 175 deg 18.8938' E. gpsd may skip the first sentences while it
  // identifies the receiver; the rig moved less than a metre over the log, so every fix is
  // within 1e-4 deg (about 10 m).
  const double first_lat_deg = -(37.0 + 47.0873 / 60.0);
  const double first_lon_deg = 175.0 + 18.8938 / 60.0;
  for (const auto& report : tpv) {
    CHECK(std::abs(report["lat"].get<double>() - first_lat_deg) < 1e-4);
    CHECK(std::abs(report["lon"].get<double>() - first_lon_deg) < 1e-4);
    CHECK(report.value("mode", 0) >= 2);
  }
}
