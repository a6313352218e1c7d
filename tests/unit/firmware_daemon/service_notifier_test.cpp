// rigd under systemd (Type=notify, WatchdogSec=): READY=1 once it can fire, WATCHDOG=1 at
// half the interval while the rig thread answers, STOPPING=1 at shutdown. The test plays
// systemd: a datagram socket named by NOTIFY_SOCKET, WATCHDOG_USEC and WATCHDOG_PID set.
#include <doctest/doctest.h>

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "daemon_test_support.hpp"
#include "rv/firmware/control_client.hpp"
#include "rv/firmware/service_notifier.hpp"

namespace fw = rv::firmware;

namespace {

// The receiving end of the notification socket, and the environment pointing at it.
class FakeSystemd {
 public:
  explicit FakeSystemd(const std::filesystem::path& path) : path_(path) {
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    REQUIRE(fd_ >= 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    REQUIRE(path.string().size() < sizeof address.sun_path);
    std::strncpy(address.sun_path, path.c_str(), sizeof address.sun_path - 1);
    REQUIRE(::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0);
    ::setenv("NOTIFY_SOCKET", path.c_str(), 1);
    ::setenv("WATCHDOG_USEC", "100000", 1);  // 100 ms: pings every 50 ms
    ::setenv("WATCHDOG_PID", std::to_string(::getpid()).c_str(), 1);
  }
  ~FakeSystemd() {
    ::unsetenv("NOTIFY_SOCKET");
    ::unsetenv("WATCHDOG_USEC");
    ::unsetenv("WATCHDOG_PID");
    ::close(fd_);
  }
  FakeSystemd(const FakeSystemd&) = delete;
  FakeSystemd& operator=(const FakeSystemd&) = delete;

  // Messages received until one contains `wanted` or `timeout` passes.
  bool wait_for(const std::string& wanted, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      pollfd poll_fd{fd_, POLLIN, 0};
      if (::poll(&poll_fd, 1, 20) <= 0)
        continue;
      char buffer[4096];
      const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
      if (n <= 0)
        continue;
      messages.emplace_back(buffer, static_cast<std::size_t>(n));
      if (messages.back().find(wanted) != std::string::npos)
        return true;
    }
    return false;
  }
  std::vector<std::string> messages;

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace

TEST_CASE("systemd: without NOTIFY_SOCKET the notifier does nothing") {
  ::unsetenv("NOTIFY_SOCKET");
  const fw::ServiceNotifier notifier;
  CHECK_FALSE(notifier.enabled());
  notifier.ready("x");  // no socket, no effect, no error
}

TEST_CASE("systemd: READY=1, watchdog pings while the rig thread answers, STOPPING=1") {
  rv::test::TempDir dir("rigd-notify");
  FakeSystemd systemd(dir / "notify.sock");
  rv::test::RunningDaemon daemon(dir);
  REQUIRE(systemd.wait_for("READY=1", std::chrono::seconds(5)));
  // Sent only once the socket listens: a client can be answered right away.
  const auto status = fw::send_control_request(daemon.socket(), {{"id", 1}, {"cmd", "status"}});
  CHECK(status["ok"] == true);
  int pings = 0;
  for (int i = 0; i < 3; ++i)
    pings += systemd.wait_for("WATCHDOG=1", std::chrono::seconds(2)) ? 1 : 0;
  CHECK(pings == 3);
  daemon.stop();
  CHECK(systemd.wait_for("STOPPING=1", std::chrono::seconds(2)));
  bool saw_status = false;
  for (const auto& message : systemd.messages)
    saw_status |= message.find("STATUS=") != std::string::npos;
  CHECK(saw_status);
}
