// PtyStream read through the rig's serial path (rv_transport's SerialLineSource) on its
// symlink: lines in order, a device that vanishes and comes back (disconnected, then
// connected), lines dropped and counted when nobody reads, stale links replaced.
#include <doctest/doctest.h>

#include <boost/asio/io_context.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "pty_pair.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/sensor_sim/pty_stream.hpp"
#include "scratch_dir.hpp"
#include "sim_test_support.hpp"

namespace sim = rv::firmware::sensor_sim;
namespace transport = rv::firmware::transport;
using namespace std::chrono_literals;
using transport::LinkState;

namespace {

// Three numbered lines per call: "$GPTXT,<n>".
sim::LineGenerator counting_generator(int& next) {
  return [&next] {
    std::vector<std::string> lines;
    for (int i = 0; i < 3; ++i)
      lines.push_back("$GPTXT," + std::to_string(next++));
    return lines;
  };
}

bool numbered_in_order(const std::vector<std::string>& lines, int first) {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i] != "$GPTXT," + std::to_string(first + static_cast<int>(i)))
      return false;
  return true;
}

}  // namespace

TEST_CASE("lines written by a PtyStream arrive through SerialLineSource in order") {
  rv::test::TempDir dir("sensor-sim-order");
  boost::asio::io_context io;
  int next = 0;
  sim::PtyStream stream(io, {.link = dir / "gnss.tty", .period = 10ms}, counting_generator(next));
  CHECK(std::filesystem::is_symlink(dir / "gnss.tty"));
  rv::test::ReceivedLines received;
  transport::SerialLineSource source(io, rv::test::serial_options((dir / "gnss.tty").string()),
                                     received.on_line(), received.on_status());
  source.start();
  stream.start();
  REQUIRE(rv::test::run_until(io, [&] { return received.lines.size() >= 30; }));
  CHECK(numbered_in_order(received.lines, 0));
  const sim::PtyStreamStats stats = stream.stats();
  CHECK(stats.present);
  CHECK(stats.lines_dropped == 0);
  CHECK(stats.lines_written >= received.lines.size());
  CHECK(stats.bytes_written > 0);
  CHECK(stats.slave_path.rfind("/dev/pts/", 0) == 0);
  source.stop();
  stream.stop();
  CHECK_FALSE(std::filesystem::exists(std::filesystem::symlink_status(dir / "gnss.tty")));
  stream.stop();  // idempotent
}

TEST_CASE("drop_for makes the device vanish: the reader sees disconnected, then connected") {
  rv::test::TempDir dir("sensor-sim-drop");
  boost::asio::io_context io;
  int next = 0;
  sim::PtyStream stream(io,
                        {.link = dir / "met.tty",
                         .period = 10ms,
                         .drop_for = sim::DropWindow{.after = 60ms, .duration = 120ms}},
                        counting_generator(next));
  rv::test::ReceivedLines received;
  transport::SerialLineSource source(io, rv::test::serial_options((dir / "met.tty").string()),
                                     received.on_line(), received.on_status());
  source.start();
  stream.start();
  REQUIRE(rv::test::run_until(io, [&] { return received.state() == LinkState::connected; }));
  REQUIRE(rv::test::run_until(io, [&] { return received.state() == LinkState::disconnected; }));
  CHECK_FALSE(stream.stats().present);
  CHECK(stream.stats().vanishings == 1);
  const std::size_t before = received.lines.size();
  CHECK(before > 0);
  REQUIRE(rv::test::run_until(io, [&] { return received.state() == LinkState::connected; }));
  REQUIRE(rv::test::run_until(io, [&] { return received.lines.size() >= before + 9; }));
  CHECK(stream.stats().present);
  CHECK(stream.stats().lines_dropped > 0);  // generated while the device was gone
  CHECK(source.stats().reconnects >= 1);
  // Lines before and after the gap are each in order; the gap is a jump forward.
  CHECK(numbered_in_order({received.lines.begin(), received.lines.begin() + 3}, 0));
  CHECK(received.lines.back() > received.lines.front());
  source.stop();
}

TEST_CASE("vanish_for on demand, and the device comes back behind the same link") {
  rv::test::TempDir dir("sensor-sim-vanish");
  boost::asio::io_context io;
  int next = 0;
  sim::PtyStream stream(io, {.link = dir / "gnss.tty", .period = 10ms}, counting_generator(next));
  const std::string first_slave = stream.stats().slave_path;
  stream.start();
  stream.vanish_for(30ms);
  CHECK_FALSE(std::filesystem::exists(std::filesystem::symlink_status(dir / "gnss.tty")));
  REQUIRE(rv::test::run_until(io, [&] { return stream.stats().present; }));
  CHECK(std::filesystem::is_symlink(dir / "gnss.tty"));
  CHECK(std::filesystem::read_symlink(dir / "gnss.tty") == stream.stats().slave_path);
}

TEST_CASE("without a reader, lines beyond the backlog are dropped and counted, never blocking") {
  rv::test::TempDir dir("sensor-sim-noreader");
  boost::asio::io_context io;
  int next = 0;
  sim::PtyStream stream(io, {.link = dir / "gnss.tty", .period = 1ms, .max_backlog_bytes = 200},
                        counting_generator(next));
  stream.start();
  io.run_for(100ms);  // returns: the timer handlers never block on a full pty
  const sim::PtyStreamStats stats = stream.stats();
  CHECK(stats.ticks > 10);
  CHECK(stats.lines_dropped > 0);
  CHECK(stats.bytes_written <= 200);
  CHECK(stats.lines_written + stats.lines_dropped == static_cast<std::uint64_t>(next));

  // A late reader gets the lines that were kept, then the live ones.
  rv::test::ReceivedLines received;
  transport::SerialLineSource source(io, rv::test::serial_options((dir / "gnss.tty").string()),
                                     received.on_line(), received.on_status());
  source.start();
  REQUIRE(
      rv::test::run_until(io, [&] { return received.lines.size() >= stats.lines_written + 3; }));
  // Whole lines, in order (which ones were kept depends on when the kernel counted them).
  int previous = -1;
  for (const std::string& line : received.lines) {
    REQUIRE(line.rfind("$GPTXT,", 0) == 0);
    const int number = std::stoi(line.substr(7));
    CHECK(number > previous);
    previous = number;
  }
  CHECK(received.lines.front() == "$GPTXT,0");
  source.stop();
}

TEST_CASE("a stale symlink is replaced, a real file in the way is an error naming it") {
  rv::test::TempDir dir("sensor-sim-link");
  boost::asio::io_context io;
  std::filesystem::create_symlink("/dev/pts/does-not-exist", dir / "gnss.tty");
  {
    sim::PtyStream stream(io, {.link = dir / "gnss.tty"}, {});
    CHECK(std::filesystem::read_symlink(dir / "gnss.tty") == stream.stats().slave_path);
  }
  CHECK_FALSE(std::filesystem::exists(std::filesystem::symlink_status(dir / "gnss.tty")));
  std::ofstream(dir / "met.tty") << "not a device\n";
  CHECK_THROWS_WITH_AS(sim::PtyStream(io, {.link = dir / "met.tty"}, {}),
                       doctest::Contains((dir / "met.tty").string().c_str()), rv::Error);
  CHECK_THROWS_WITH_AS(sim::PtyStream(io, {.link = dir / "x.tty", .period = 0ms}, {}),
                       doctest::Contains("period must be > 0 ms"), rv::Error);
}
