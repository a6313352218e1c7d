// Crash safety of the daemon itself: the real rigd binary (--sim) is started, fired at over
// its control socket, and killed with SIGKILL at a seeded random moment — during startup,
// during a capture, between captures — then started again, 50 times per case (4 cases: 200
// kills). At the end a clean rigd runs recovery once more and stops, and the store is
// checked: every capture rigd acknowledged as complete is complete (files present, hashes
// match, rows consistent); every other capture is complete or marked incomplete; none is
// left pending; the kills never split the run into several sessions.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/firmware/session.hpp"
#include "scratch_dir.hpp"

extern char** environ;

namespace fw = rv::firmware;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

class RigdProcess {
 public:
  RigdProcess(const std::filesystem::path& root, const std::filesystem::path& socket,
              const std::filesystem::path& log) {
    std::vector<std::string> args = {
        RV_RIGD_PATH,  "--config", RV_RIGS_DIR "/sim.toml", "--sim",       "--session-root",
        root.string(), "--socket", socket.string(),         "--log-level", "warn"};
    std::vector<char*> argv;
    for (auto& arg : args)
      argv.push_back(arg.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    const int error = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    REQUIRE_MESSAGE(error == 0, "cannot start " << RV_RIGD_PATH << ": " << std::strerror(error));
  }
  ~RigdProcess() {
    if (pid_ > 0)
      kill_now();
  }
  RigdProcess(const RigdProcess&) = delete;
  RigdProcess& operator=(const RigdProcess&) = delete;

  void kill_now() {
    ::kill(pid_, SIGKILL);
    wait();
  }
  int wait() {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return status;
  }
  // The pid once it has exited (status filled in), 0 while it runs.
  pid_t try_wait(int& status) {
    const pid_t done = ::waitpid(pid_, &status, WNOHANG);
    if (done > 0)
      pid_ = -1;
    return done;
  }

 private:
  pid_t pid_ = -1;
};

// One connection speaking JSON lines, with deadlines; any failure means "no reply".
class Connection {
 public:
  static std::optional<Connection> open(const std::filesystem::path& path) {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::strncpy(address.sun_path, path.c_str(), sizeof address.sun_path - 1);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
      ::close(fd);
      return std::nullopt;
    }
    return Connection(fd);
  }
  Connection(Connection&& other) noexcept : fd_(other.fd_), buffer_(std::move(other.buffer_)) {
    other.fd_ = -1;
  }
  Connection& operator=(Connection&&) = delete;
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;
  ~Connection() {
    if (fd_ >= 0)
      ::close(fd_);
  }

  bool send(const json& request) {
    const std::string line = request.dump() + "\n";
    return ::send(fd_, line.data(), line.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(line.size());
  }
  // The next reply line, waiting until `deadline`; nullopt on timeout, EOF or error.
  std::optional<json> reply_before(Clock::time_point deadline) {
    while (true) {
      const auto newline = buffer_.find('\n');
      if (newline != std::string::npos) {
        json reply = json::parse(buffer_.substr(0, newline));
        buffer_.erase(0, newline + 1);
        return reply;
      }
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      if (left.count() <= 0)
        return std::nullopt;
      pollfd poll_fd{fd_, POLLIN, 0};
      if (::poll(&poll_fd, 1, static_cast<int>(left.count())) <= 0)
        return std::nullopt;
      char chunk[4096];
      const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
      if (n <= 0)
        return std::nullopt;
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

 private:
  explicit Connection(int fd) : fd_(fd) {}
  int fd_;
  std::string buffer_;
};

std::optional<Connection> connect_before(const std::filesystem::path& socket,
                                         Clock::time_point deadline) {
  while (Clock::now() < deadline) {
    if (auto connection = Connection::open(socket))
      return connection;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return std::nullopt;
}

struct Acknowledged {
  std::string state;  // as rigd replied: "complete" or "incomplete"
};

// Fires at rigd until `kill_at`, recording every acknowledged capture.
void fire_until(const std::filesystem::path& socket, Clock::time_point kill_at,
                std::map<std::int64_t, Acknowledged>& acknowledged) {
  auto connection = connect_before(socket, kill_at);
  if (!connection)
    return;
  int id = 0;
  while (Clock::now() < kill_at) {
    if (!connection->send({{"id", ++id}, {"cmd", "fire"}}))
      return;
    const auto reply = connection->reply_before(kill_at);
    if (!reply)
      return;
    if ((*reply)["ok"] == true)
      acknowledged[(*reply)["capture"].get<std::int64_t>()] = {
          (*reply)["state"].get<std::string>()};
  }
}

void run_kills(std::uint32_t seed, int kills) {
  rv::test::TempDir dir("rigd-kill-" + std::to_string(seed));
  const auto root = dir / "sessions";
  const auto socket = dir / "rigd.sock";
  const auto log = dir / "rigd.log";
  std::map<std::int64_t, Acknowledged> acknowledged;
  // Calibration: how long rigd takes to start and to make a capture here (a release or an
  // ASan build, a fast or a slow disk), so that the seeded kill moments spread over
  // startup and the first few captures wherever the suite runs.
  double startup_ms = 0;
  double capture_ms = 0;
  {
    const auto t0 = Clock::now();
    RigdProcess rigd(root, socket, log);
    auto connection = connect_before(socket, t0 + std::chrono::seconds(30));
    REQUIRE(connection);
    const auto t1 = Clock::now();
    for (int i = 0; i < 3; ++i) {
      REQUIRE(connection->send({{"id", i}, {"cmd", "fire"}}));
      const auto reply = connection->reply_before(Clock::now() + std::chrono::seconds(30));
      REQUIRE(reply);
      acknowledged[(*reply)["capture"].get<std::int64_t>()] = {
          (*reply)["state"].get<std::string>()};
    }
    const auto t2 = Clock::now();
    startup_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    capture_ms = std::chrono::duration<double, std::milli>(t2 - t1).count() / 3.0;
    rigd.kill_now();
  }
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> kill_after_ms(
      0, static_cast<int>(std::ceil(startup_ms + 6.0 * capture_ms)));

  for (int k = 0; k < kills; ++k) {
    RigdProcess rigd(root, socket, log);
    const auto kill_at = Clock::now() + std::chrono::milliseconds(kill_after_ms(random));
    fire_until(socket, kill_at, acknowledged);
    std::this_thread::sleep_until(kill_at);
    rigd.kill_now();
  }

  // A clean run: recovery on startup, then a clean stop.
  {
    RigdProcess rigd(root, socket, log);
    auto connection = connect_before(socket, Clock::now() + std::chrono::seconds(20));
    REQUIRE(connection);
    REQUIRE(connection->send({{"id", "bye"}, {"cmd", "shutdown"}}));
    REQUIRE(connection->reply_before(Clock::now() + std::chrono::seconds(20)));
    const int status = rigd.wait();
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
  }

  std::vector<std::filesystem::path> sessions;
  for (const auto& entry : std::filesystem::directory_iterator(root))
    if (entry.is_directory())
      sessions.push_back(entry.path());
  REQUIRE_MESSAGE(sessions.size() == 1,
                  "the kills split the run into " << sessions.size() << " sessions");

  fw::Session session = fw::Session::open(sessions.front());
  CHECK(session.recovery().completed.empty());  // the clean run left nothing to recover
  CHECK(session.recovery().incomplete.empty());
  CHECK(session.last_event_kind() == "daemon_stopped");
  const auto records = session.captures();
  std::map<std::int64_t, const fw::CaptureRecord*> by_id;
  int complete = 0;
  for (const auto& record : records) {
    by_id[record.id] = &record;
    CHECK(record.state != fw::CaptureState::pending);
    if (record.state == fw::CaptureState::complete) {
      ++complete;
      std::string problems;
      for (const auto& problem : session.check_capture(record.id))
        problems += problem + "; ";
      CHECK_MESSAGE(problems.empty(), "capture " << record.id << ": " << problems);
    } else {
      CHECK(record.incomplete_reason.has_value());
    }
  }
  for (const auto& [id, ack] : acknowledged) {
    REQUIRE_MESSAGE(by_id.count(id) == 1, "acknowledged capture " << id << " is not in the store");
    CHECK(std::string(fw::to_string(by_id[id]->state)) == ack.state);
  }
  MESSAGE("seed " << seed << ": " << kills << " kills (rigd starts in ~"
                  << static_cast<int>(startup_ms) << " ms, a capture takes ~"
                  << static_cast<int>(capture_ms) << " ms), " << records.size() << " captures ("
                  << complete << " complete), " << acknowledged.size() << " acknowledged");
  CHECK(acknowledged.size() > 3);  // more than the calibration's: kills landed after captures
}

}  // namespace

TEST_CASE("rigd kill -9: seed 1, 50 kills") {
  run_kills(1, 50);
}
TEST_CASE("rigd kill -9: seed 2, 50 kills") {
  run_kills(2, 50);
}
TEST_CASE("rigd kill -9: seed 3, 50 kills") {
  run_kills(3, 50);
}
TEST_CASE("rigd kill -9: seed 4, 50 kills") {
  run_kills(4, 50);
}

TEST_CASE("rigd --sim: the simulated receiver and station reach the store, and shutdown is clean") {
  rv::test::TempDir dir("rigd-sim-sensors");
  const auto root = dir / "sessions";
  const auto socket = dir / "rigd.sock";
  RigdProcess rigd(root, socket, dir / "rigd.log");
  auto connection = connect_before(socket, Clock::now() + std::chrono::seconds(20));
  REQUIRE(connection);
  // The generated NMEA comes once a second, the WXT message every 5 s.
  json sensors;
  const auto deadline = Clock::now() + std::chrono::seconds(15);
  int id = 0;
  while (Clock::now() < deadline) {
    REQUIRE(connection->send({{"id", ++id}, {"cmd", "sensors"}}));
    const auto reply = connection->reply_before(deadline);
    REQUIRE(reply);
    sensors = *reply;
    if (sensors["gnss"]["state"] == "ok" && sensors["met"]["state"] == "ok")
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  REQUIRE(sensors["gnss"]["state"] == "ok");
  REQUIRE(sensors["met"]["state"] == "ok");
  // rigs/sim.toml puts the simulated receiver at 42.5128 N, 83.0353 W.
  CHECK(sensors["gnss"]["latest"]["latitude_deg"].get<double>() ==
        doctest::Approx(42.5128).epsilon(1e-5));
  REQUIRE(connection->send({{"id", "f"}, {"cmd", "fire"}}));
  const auto fire = connection->reply_before(Clock::now() + std::chrono::seconds(20));
  REQUIRE(fire);
  CHECK((*fire)["state"] == "complete");
  CHECK((*fire)["flags"].empty());  // a current fix and met sample: nothing to flag
  REQUIRE(connection->send({{"id", "bye"}, {"cmd", "shutdown"}}));
  REQUIRE(connection->reply_before(Clock::now() + std::chrono::seconds(5)));
  const auto stop_deadline = Clock::now() + std::chrono::seconds(10);
  int status = 0;
  pid_t done = 0;
  while (Clock::now() < stop_deadline && (done = rigd.try_wait(status)) == 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  REQUIRE_MESSAGE(done > 0, "rigd did not exit within 10 s of the shutdown command");
  CHECK(WIFEXITED(status));

  std::vector<std::filesystem::path> sessions;
  for (const auto& entry : std::filesystem::directory_iterator(root))
    if (entry.is_directory())
      sessions.push_back(entry.path());
  REQUIRE(sessions.size() == 1);
  fw::Session session = fw::Session::open(sessions.front());
  CHECK_FALSE(session.gnss_history().empty());
  CHECK_FALSE(session.met_history().empty());
  const auto record = session.capture_sensors(1);
  REQUIRE(record.has_value());
  CHECK(record->gnss_sample_id.has_value());
  CHECK_FALSE(record->gnss_stale);
  CHECK(record->met_sample_id.has_value());
  CHECK(record->time.utc_ns > 1'700'000'000'000'000'000);  // a real UTC stamp (after 2023)
}
