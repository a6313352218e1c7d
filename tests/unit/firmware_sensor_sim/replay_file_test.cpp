// ReplayFile: the real BU-353-S4 log grouped into its epochs, replayed through a pty and
// SerialLineSource complete and in order; looping; plain files a line per tick.
#include <doctest/doctest.h>

#include <boost/asio/io_context.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "pty_pair.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/sensor_sim/pty_stream.hpp"
#include "rv/firmware/sensor_sim/replay_file.hpp"
#include "scratch_dir.hpp"
#include "sim_test_support.hpp"

namespace sim = rv::firmware::sensor_sim;
namespace transport = rv::firmware::transport;
using namespace std::chrono_literals;

namespace {

const std::filesystem::path kLog = std::filesystem::path(RV_SHARED_DATA_DIR) / "gnss/bu353s4.log";

std::vector<std::string> log_sentences(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (!line.empty() && line[0] != '#')
      lines.push_back(line);
  }
  return lines;
}

}  // namespace

TEST_CASE("bu353s4.log is grouped into one-second epochs, and loops") {
  if (!std::filesystem::exists(kLog)) {
    MESSAGE("skipped: " << kLog << " is absent");
    return;
  }
  sim::ReplayFile replay(kLog);
  const auto expected = log_sentences(kLog);
  CHECK(replay.line_count() == expected.size());
  REQUIRE(replay.groups().size() >= 25);
  for (const auto& group : replay.groups()) {
    REQUIRE_FALSE(group.empty());
    // Each epoch starts with its GGA (the receiver's cycle is GGA, GSA, [GSV], RMC).
    CHECK(group.front().rfind("$GPGGA,", 0) == 0);
  }
  CHECK(replay.groups()[0] == std::vector<std::string>(expected.begin(), expected.begin() + 3));
  std::size_t lines = 0;
  for (std::size_t i = 0; i < replay.groups().size(); ++i)
    lines += replay.next().size();
  CHECK(lines == expected.size());
  CHECK(replay.loops() == 1);
  CHECK(replay.next() == replay.groups()[0]);  // looping

  sim::ReplayFile once(kLog, {.loop = false});
  for (std::size_t i = 0; i < once.groups().size(); ++i)
    once.next();
  CHECK(once.next().empty());
}

TEST_CASE("the replay of bu353s4.log through a pty arrives complete and in order") {
  if (!std::filesystem::exists(kLog)) {
    MESSAGE("skipped: " << kLog << " is absent");
    return;
  }
  rv::test::TempDir dir("sensor-sim-replay");
  boost::asio::io_context io;
  sim::PtyStream stream(io, {.link = dir / "gnss.tty", .period = 10ms},
                        sim::make_replay_generator(kLog, {.loop = false}));
  rv::test::ReceivedLines received;
  transport::SerialLineSource source(io, rv::test::serial_options((dir / "gnss.tty").string()),
                                     received.on_line(), received.on_status());
  source.start();
  stream.start();
  const auto expected = log_sentences(kLog);
  REQUIRE(rv::test::run_until(io, [&] { return received.lines.size() >= expected.size(); }));
  CHECK(received.lines == expected);
  CHECK(stream.stats().lines_dropped == 0);
  source.stop();
}

TEST_CASE("a file without NMEA times replays a line per tick, bad files are clear errors") {
  rv::test::TempDir dir("sensor-sim-replay-plain");
  std::ofstream(dir / "wxt.log") << "# a WXT capture\n0R0,Ta=20.1C\r\n\n0R0,Ta=20.2C\n";
  sim::ReplayFile plain(dir / "wxt.log");
  REQUIRE(plain.groups().size() == 2);
  CHECK(plain.next() == std::vector<std::string>{"0R0,Ta=20.1C"});
  sim::ReplayFile pairs(dir / "wxt.log", {.lines_per_tick = 2});
  CHECK(pairs.groups().size() == 1);

  CHECK_THROWS_WITH_AS(sim::ReplayFile(dir / "missing.log"),
                       doctest::Contains((dir / "missing.log").string().c_str()), rv::Error);
  std::ofstream(dir / "empty.log") << "# only a header\n";
  CHECK_THROWS_WITH_AS(sim::ReplayFile(dir / "empty.log"), doctest::Contains("no lines"),
                       rv::Error);
}
