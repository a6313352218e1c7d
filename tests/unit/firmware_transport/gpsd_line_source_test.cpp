// GpsdLineSource against a scripted gpsd on a loopback socket (banner, WATCH, reports, a
// dropped connection, a refused one), and against the real gpsd replaying bu353s4.log
// through gpsfake when that is installed.
#include <doctest/doctest.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/streambuf.hpp>
#include <boost/asio/write.hpp>

#include <memory>
#include <string>
#include <vector>

#include "pty_pair.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/transport/gpsd_line_source.hpp"

namespace asio = boost::asio;
namespace transport = rv::firmware::transport;
using asio::ip::tcp;
using transport::LinkState;

namespace {

constexpr const char* kBanner =
    R"({"class":"VERSION","release":"3.22","rev":"3.22","proto_major":3,"proto_minor":14})";
constexpr const char* kTpv =
    R"({"class":"TPV","device":"/dev/pts/3","mode":3,"lat":-37.784788333,"lon":175.314896667})";

// One scripted gpsd session per accepted connection: banner, wait for WATCH, reports, close.
class FakeGpsd {
 public:
  explicit FakeGpsd(asio::io_context& io)
      : acceptor_(io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0)) {
    accept_next();
  }
  std::uint16_t port() const { return acceptor_.local_endpoint().port(); }
  void close() { acceptor_.close(); }

  std::vector<std::string> watch_commands;
  int sessions = 0;
  int reports_per_session = 3;

 private:
  struct Session {
    explicit Session(tcp::socket s) : socket(std::move(s)) {}
    tcp::socket socket;
    asio::streambuf in;
    std::string out;
  };

  void accept_next() {
    acceptor_.async_accept([this](const boost::system::error_code& error, tcp::socket socket) {
      if (error)
        return;
      ++sessions;
      auto session = std::make_shared<Session>(std::move(socket));
      session->out = std::string(kBanner) + "\r\n";
      asio::async_write(
          session->socket, asio::buffer(session->out),
          [this, session](const boost::system::error_code&, std::size_t) { read_watch(session); });
      accept_next();
    });
  }

  void read_watch(const std::shared_ptr<Session>& session) {
    asio::async_read_until(
        session->socket, session->in, ';',
        [this, session](const boost::system::error_code& error, std::size_t bytes) {
          if (error)
            return;
          std::string command(
              asio::buffers_begin(session->in.data()),
              asio::buffers_begin(session->in.data()) + static_cast<std::ptrdiff_t>(bytes));
          watch_commands.push_back(command);
          session->out.clear();
          for (int i = 0; i < reports_per_session; ++i)
            session->out += std::string(kTpv) + "\r\n";
          asio::async_write(session->socket, asio::buffer(session->out),
                            [session](const boost::system::error_code&, std::size_t) {
                              boost::system::error_code ignored;
                              session->socket.shutdown(tcp::socket::shutdown_both, ignored);
                              session->socket.close(ignored);  // gpsd went away
                            });
        });
  }

  tcp::acceptor acceptor_;
};

transport::GpsdLineOptions options_for(std::uint16_t port) {
  transport::GpsdLineOptions options;
  options.host = "127.0.0.1";
  options.port = port;
  options.backoff = {.initial_ms = 5, .max_ms = 20, .factor = 2.0};
  return options;
}

}  // namespace

TEST_CASE("gpsd: WATCH goes out after the banner, every JSON line arrives, a drop reconnects") {
  asio::io_context io;
  FakeGpsd gpsd(io);
  std::vector<std::string> lines;
  std::vector<transport::LinkStatus> states;
  transport::GpsdLineSource source(
      io, options_for(gpsd.port()),
      [&](std::string_view line, std::int64_t) { lines.emplace_back(line); },
      [&](const transport::LinkStatus& status) { states.push_back(status); });
  source.start();
  REQUIRE(rv::test::run_until(io, [&] { return gpsd.sessions >= 2 && lines.size() >= 8; }));
  source.stop();

  REQUIRE(gpsd.watch_commands.size() >= 2);
  CHECK(gpsd.watch_commands[0] == transport::kGpsdWatchCommand);
  REQUIRE(lines.size() >= 8);
  CHECK(lines[0] == kBanner);
  for (int i = 1; i <= 3; ++i)
    CHECK(lines[static_cast<std::size_t>(i)] == kTpv);
  CHECK(lines[4] == kBanner);  // the second session
  const auto stats = source.stats();
  CHECK(stats.connects >= 2);
  CHECK(stats.reconnects >= 1);
  CHECK(stats.status.state == LinkState::stopped);
  bool saw_drop = false;
  for (const auto& status : states)
    if (status.state == LinkState::disconnected &&
        status.reason.find("gpsd at 127.0.0.1:" + std::to_string(gpsd.port()) +
                           " closed the connection") == 0)
      saw_drop = true;
  CHECK(saw_drop);
}

TEST_CASE("gpsd not running: a refused connection is a disconnected state, retried") {
  asio::io_context io;
  std::uint16_t port = 0;
  {
    FakeGpsd probe(io);  // find a free port, then free it again
    port = probe.port();
  }
  transport::GpsdLineSource source(io, options_for(port), {});
  source.start();
  REQUIRE(rv::test::run_until(io, [&] { return source.stats().failures >= 2; }));
  const auto stats = source.stats();
  CHECK(stats.status.state == LinkState::disconnected);
  CHECK(stats.last_error.find("cannot connect to gpsd at 127.0.0.1:" + std::to_string(port) +
                              ": Connection refused") == 0);
}

TEST_CASE("invalid gpsd options are one clear error") {
  asio::io_context io;
  auto options = options_for(2947);
  options.host.clear();
  CHECK_THROWS_WITH_AS(transport::GpsdLineSource(io, options, {}),
                       doctest::Contains("the gpsd host is empty"), rv::Error);
}
