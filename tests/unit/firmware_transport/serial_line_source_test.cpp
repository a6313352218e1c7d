// SerialLineSource against pseudo-terminals: the real BU-353-S4 log line for line, CRLF and
// LF endings, a 10 kB line, garbage bytes, a device that disappears and comes back at the
// same (symlinked) path, a device that is missing.
#include <doctest/doctest.h>

#include <boost/asio/io_context.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pty_pair.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/transport/serial_line_source.hpp"
#include "scratch_dir.hpp"

namespace transport = rv::firmware::transport;
using transport::LinkState;
using transport::LinkStatus;

namespace {

const std::filesystem::path kLog = std::filesystem::path(RV_SHARED_DATA_DIR) / "gnss/bu353s4.log";

struct Received {
  std::vector<std::string> lines;
  std::vector<std::int64_t> times_ns;
  std::vector<LinkStatus> states;

  transport::LineHandler on_line() {
    return [this](std::string_view line, std::int64_t received_ns) {
      lines.emplace_back(line);
      times_ns.push_back(received_ns);
    };
  }
  transport::StatusHandler on_status() {
    return [this](const LinkStatus& status) { states.push_back(status); };
  }
  LinkState state() const { return states.empty() ? LinkState::stopped : states.back().state; }
};

transport::SerialLineOptions options_for(const std::string& device) {
  transport::SerialLineOptions options;
  options.device = device;
  options.baud = 4800;
  options.backoff = {.initial_ms = 5, .max_ms = 20, .factor = 2.0};
  return options;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (!line.empty())
      lines.push_back(line);
  }
  return lines;
}

}  // namespace

TEST_CASE("the real bu353s4.log arrives through a pty line for line, in order (LF and CRLF)") {
  if (!std::filesystem::exists(kLog)) {
    MESSAGE("skipped: " << kLog << " is absent (the shared GNSS logs are not checked out)");
    return;
  }
  const std::string log = read_file(kLog);
  const std::vector<std::string> expected = lines_of(log);
  REQUIRE(expected.size() > 80);
  for (const std::string ending : {"\n", "\r\n"}) {
    CAPTURE(ending.size());
    std::string stream;
    for (const std::string& line : expected)
      stream += line + ending;

    boost::asio::io_context io;
    rv::test::PtyPair pty;
    Received received;
    transport::SerialLineSource source(io, options_for(pty.slave_path()), received.on_line(),
                                       received.on_status());
    const std::int64_t before_ns = transport::monotonic_now_ns();
    source.start();
    REQUIRE(rv::test::run_until(io, [&] { return received.state() == LinkState::connected; }));
    REQUIRE(rv::test::write_all(io, pty, stream));
    REQUIRE(rv::test::run_until(io, [&] { return received.lines.size() >= expected.size(); }));
    const std::int64_t after_ns = transport::monotonic_now_ns();

    CHECK(received.lines == expected);
    const auto stats = source.stats();
    CHECK(stats.bytes == stream.size());
    CHECK(stats.lines == expected.size());
    CHECK(stats.overlong_lines == 0);
    CHECK(stats.connects == 1);
    REQUIRE(stats.last_line_ns.has_value());
    CHECK(*stats.last_line_ns == received.times_ns.back());
    CHECK(received.times_ns.front() >= before_ns);
    CHECK(received.times_ns.back() <= after_ns);
    for (std::size_t i = 1; i < received.times_ns.size(); ++i)
      CHECK(received.times_ns[i] >= received.times_ns[i - 1]);
    CHECK(stats.status.reason.find("at 4800 baud, 8N1") != std::string::npos);
  }
}

TEST_CASE("a 10 kB line is discarded and counted without losing the line after it") {
  boost::asio::io_context io;
  rv::test::PtyPair pty;
  Received received;
  transport::SerialLineSource source(io, options_for(pty.slave_path()), received.on_line(),
                                     received.on_status());
  source.start();
  REQUIRE(rv::test::run_until(io, [&] { return received.state() == LinkState::connected; }));
  const std::string stream =
      "$GPGGA,before\r\n" + std::string(10'000, 'x') + "\r\n$GPRMC,after*00\r\n";
  REQUIRE(rv::test::write_all(io, pty, stream));
  REQUIRE(rv::test::run_until(io, [&] { return received.lines.size() >= 2; }));
  io.restart();
  io.run_for(std::chrono::milliseconds(10));  // nothing else may arrive
  CHECK(received.lines == std::vector<std::string>{"$GPGGA,before", "$GPRMC,after*00"});
  CHECK(source.stats().overlong_lines == 1);
  CHECK(source.stats().bytes == stream.size());
}

TEST_CASE("garbage bytes (noise at a wrong baud rate) pass through, good lines still arrive") {
  boost::asio::io_context io;
  rv::test::PtyPair pty;
  Received received;
  transport::SerialLineSource source(io, options_for(pty.slave_path()), received.on_line(),
                                     received.on_status());
  source.start();
  REQUIRE(rv::test::run_until(io, [&] { return received.state() == LinkState::connected; }));
  std::string noise;  // every byte value except the line terminators, NUL included
  for (int i = 0; i < 600; ++i) {
    const char byte = static_cast<char>((i * 37 + 11) % 256);
    noise.push_back(byte == '\r' || byte == '\n' ? '\0' : byte);
  }
  const std::string good = "$GPZDA,030719.00,31,12,2014,00,00*00";
  const std::string stream = noise + "\r\n" + good + "\r\n";
  REQUIRE(rv::test::write_all(io, pty, stream));
  REQUIRE(rv::test::run_until(io, [&] { return received.lines.size() >= 2; }));
  CHECK(received.lines == std::vector<std::string>{noise, good});  // bytes intact, for the parser
  CHECK(received.lines.front().find('\0') != std::string::npos);
  CHECK(source.stats().bytes == stream.size());
}

TEST_CASE("a device that disappears is reported, and reopened when it comes back") {
  rv::test::TempDir dir("transport-replug");
  const std::filesystem::path link = dir / "gps0";
  boost::asio::io_context io;
  auto first = std::make_unique<rv::test::PtyPair>();
  rv::test::point_symlink(link, first->slave_path());
  Received received;
  transport::SerialLineSource source(io, options_for(link.string()), received.on_line(),
                                     received.on_status());
  source.start();
  REQUIRE(rv::test::run_until(io, [&] { return received.state() == LinkState::connected; }));
  REQUIRE(rv::test::write_all(io, *first, "$GPGGA,one\r\n$GPGGA,half-a-li"));
  REQUIRE(rv::test::run_until(io, [&] { return received.lines.size() == 1; }));
  io.restart();
  io.run_for(std::chrono::milliseconds(10));  // the half line is read too

  first.reset();  // unplugged: the master closes, reads of the slave fail
  REQUIRE(rv::test::run_until(io, [&] { return received.state() == LinkState::disconnected; }));
  const auto down = source.stats();
  CHECK(down.status.reason.find("'" + link.string() + "'") != std::string::npos);
  CHECK(down.last_error == down.status.reason);
  CHECK(down.partial_lines == 1);  // "$GPGGA,half-a-li" never completed
  CHECK(down.failures >= 1);
  MESSAGE("disconnected: " << down.status.reason);

  rv::test::PtyPair second;  // plugged in again: a new pty behind the same path
  rv::test::point_symlink(link, second.slave_path());
  REQUIRE(rv::test::run_until(io, [&] { return received.state() == LinkState::connected; }));
  REQUIRE(rv::test::write_all(io, second, "$GPGGA,two\r\n"));
  REQUIRE(rv::test::run_until(io, [&] { return received.lines.size() == 2; }));
  CHECK(received.lines == std::vector<std::string>{"$GPGGA,one", "$GPGGA,two"});
  const auto up = source.stats();
  CHECK(up.connects == 2);
  CHECK(up.reconnects == 1);
  CHECK(up.status.since_ns >= down.status.since_ns);
}

TEST_CASE("a missing device is a disconnected state naming the path and errno text, retried") {
  boost::asio::io_context io;
  Received received;
  transport::SerialLineSource source(io, options_for("/nonexistent/rv-gps0"), received.on_line(),
                                     received.on_status());
  CHECK(source.stats().status.state == LinkState::stopped);
  source.start();
  REQUIRE(rv::test::run_until(io, [&] { return source.stats().failures >= 3; }));
  const auto stats = source.stats();
  CHECK(stats.status.state == LinkState::disconnected);
  CHECK(stats.last_error.find("cannot open serial device '/nonexistent/rv-gps0': No such file "
                              "or directory") == 0);
  CHECK(stats.connects == 0);
  const auto json = transport::to_json(stats);
  CHECK(json["state"] == "disconnected");
  CHECK(json["last_line_ns"].is_null());
  CHECK(json["source"] == "serial device '/nonexistent/rv-gps0'");
}

TEST_CASE("a path that is not a tty fails to open, with a clear reason") {
  rv::test::TempDir dir("transport-not-tty");
  const std::filesystem::path file = dir / "plain-file";
  std::ofstream(file) << "not a serial port\n";
  boost::asio::io_context io;
  Received received;
  transport::SerialLineSource source(io, options_for(file.string()), received.on_line(),
                                     received.on_status());
  source.start();
  REQUIRE(rv::test::run_until(io, [&] { return received.state() == LinkState::disconnected; }));
  const std::string reason = source.stats().last_error;
  CHECK(reason.find("cannot open serial device '" + file.string() +
                    "': Inappropriate ioctl for device") == 0);  // Asio's open() does tcgetattr
  MESSAGE("not a tty: " << reason);
}

TEST_CASE("stop closes the device, cancels retries and calls no handler afterwards") {
  boost::asio::io_context io;
  Received received;
  transport::SerialLineSource source(io, options_for("/nonexistent/rv-gps1"), received.on_line(),
                                     received.on_status());
  source.start();
  REQUIRE(rv::test::run_until(io, [&] { return received.state() == LinkState::disconnected; }));
  source.stop();
  CHECK(received.state() == LinkState::stopped);
  const std::size_t reports = received.states.size();
  const auto failures = source.stats().failures;
  io.restart();
  io.run_for(std::chrono::milliseconds(50));
  CHECK(received.states.size() == reports);
  CHECK(source.stats().failures == failures);
  source.stop();  // idempotent
  CHECK(received.states.size() == reports);
}

TEST_CASE("invalid serial options are one clear error") {
  boost::asio::io_context io;
  CHECK_THROWS_WITH_AS(transport::SerialLineSource(io, transport::SerialLineOptions{}, {}),
                       doctest::Contains("the serial device path is empty"), rv::Error);
  auto options = options_for("/dev/ttyUSB9");
  options.baud = 0;
  CHECK_THROWS_WITH_AS(transport::SerialLineSource(io, options, {}),
                       doctest::Contains("baud rate of '/dev/ttyUSB9'"), rv::Error);
}
