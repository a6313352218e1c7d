// Crash safety: a helper process runs bursts of captures and is killed with SIGKILL at seeded
// random points; after each kill the session is reopened (recovery) and checked: every
// acknowledged capture is complete with its files present and hashes matching (checked
// against bytes derived from the id, not only against the database), every other is complete
// or incomplete, never pending, and the database is consistent.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "db_check.hpp"
#include "rv/firmware/session.hpp"
#include "rv/firmware/sha256.hpp"
#include "scratch_dir.hpp"
#include "store_test_support.hpp"

extern char** environ;

namespace fw = rv::firmware;
namespace st = rv::test::store;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::size_t kFileBytes = 2000;

// One run of the helper, with its stdout on a pipe.
class Helper {
 public:
  Helper(const std::filesystem::path& session_dir, long captures) {
    int fds[2];
    REQUIRE(::pipe2(fds, O_CLOEXEC) == 0);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    const std::string helper = RV_STORE_CRASH_HELPER;
    const std::string dir = session_dir.string();
    const std::string bytes = std::to_string(kFileBytes);
    const std::string count = std::to_string(captures);
    char* argv[] = {const_cast<char*>(helper.c_str()), const_cast<char*>(dir.c_str()),
                    const_cast<char*>(bytes.c_str()), const_cast<char*>(count.c_str()), nullptr};
    const int rc = ::posix_spawn(&pid_, helper.c_str(), &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    read_fd_ = fds[0];
    REQUIRE_MESSAGE(rc == 0, "cannot start " << helper);
  }
  ~Helper() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (read_fd_ >= 0)
      ::close(read_fd_);
  }
  Helper(const Helper&) = delete;
  Helper& operator=(const Helper&) = delete;

  // Reads what is available within `timeout_ms`; false on end of file.
  bool read_some(int timeout_ms) {
    pollfd p{.fd = read_fd_, .events = POLLIN, .revents = 0};
    if (::poll(&p, 1, timeout_ms) <= 0)
      return true;
    char buffer[4096];
    const ssize_t n = ::read(read_fd_, buffer, sizeof buffer);
    if (n <= 0)
      return false;
    output_.append(buffer, static_cast<std::size_t>(n));
    return true;
  }
  // Waits for "READY"; a hang fails the test instead of blocking it.
  bool wait_ready(std::chrono::milliseconds limit) {
    const auto deadline = Clock::now() + limit;
    while (output_.find("READY\n") == std::string::npos) {
      if (Clock::now() > deadline || !read_some(50))
        return false;
    }
    return true;
  }
  // SIGKILL, reap, and read everything it wrote. Returns true if it was still running (a
  // real kill), false if it had exited by itself.
  bool kill_and_reap(int& status) {
    ::kill(pid_, SIGKILL);
    const auto deadline = Clock::now() + std::chrono::seconds(10);
    pid_t reaped = 0;
    while ((reaped = ::waitpid(pid_, &status, WNOHANG)) == 0 && Clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    REQUIRE_MESSAGE(reaped == pid_, "the crash helper did not die after SIGKILL");
    pid_ = -1;
    while (read_some(1000)) {
    }
    return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  }
  // The ids of complete "ACK <id>\n" lines.
  std::vector<fw::CaptureId> acks() const {
    std::vector<fw::CaptureId> ids;
    std::size_t pos = 0;
    while ((pos = output_.find("ACK ", pos)) != std::string::npos) {
      const auto end = output_.find('\n', pos);
      if (end == std::string::npos)
        break;
      ids.push_back(std::stoll(output_.substr(pos + 4, end - pos - 4)));
      pos = end;
    }
    return ids;
  }

 private:
  pid_t pid_ = -1;
  int read_fd_ = -1;
  std::string output_;
};

// Every capture with id in [first, ...) is finished (complete or incomplete); acknowledged
// ones are complete and hold exactly the bytes the helper wrote.
void check_session(const std::filesystem::path& session_dir, fw::CaptureId first,
                   const std::set<fw::CaptureId>& acked, std::size_t& checked) {
  auto session = fw::Session::open(session_dir);
  for (const auto& record : session.captures()) {
    if (record.id < first)
      continue;
    CAPTURE(record.id);
    REQUIRE(record.state != fw::CaptureState::pending);
    if (record.state == fw::CaptureState::incomplete) {
      CHECK(record.incomplete_reason.has_value());
      CHECK(acked.count(record.id) == 0);
      continue;
    }
    REQUIRE(session.check_capture(record.id).empty());
    REQUIRE(record.cameras.size() == 3);
    for (const auto& camera : record.cameras) {
      REQUIRE(camera.download_state == fw::DownloadState::stored);
      CHECK(*camera.sha256 ==
            fw::sha256_hex(st::image_bytes(record.id, camera.camera_id, kFileBytes)));
    }
    ++checked;
  }
  for (const auto id : acked) {
    if (id >= first)
      REQUIRE(session.capture(id).state == fw::CaptureState::complete);
  }
  REQUIRE(st::database_problems(session.database_path()).empty());
}

void run_kills(std::uint64_t seed, int kills_wanted) {
  st::FastTempDir dir("store-crash-" + std::to_string(seed));
  std::ofstream(dir / "rig.toml") << "id = \"t\"\n";
  fw::Session::create(dir.path(), dir / "rig.toml", "s");
  const auto session_dir = dir / "s";

  // Calibration: how long a capture takes here (Debug, sanitizers, a slow disk), so that the
  // seeded kill points spread over a few captures wherever the suite runs.
  double capture_us = 0;
  {
    Helper helper(session_dir, 4);
    REQUIRE(helper.wait_ready(std::chrono::seconds(10)));
    const auto start = Clock::now();
    while (helper.read_some(100) && helper.acks().size() < 4 &&
           Clock::now() - start < std::chrono::seconds(10)) {
    }
    REQUIRE(helper.acks().size() == 4);
    capture_us = std::chrono::duration<double, std::micro>(Clock::now() - start).count() / 4.0;
    // At a few microseconds a capture is faster than the scheduler's jitter on a loaded
    // machine: with kill points that short, a whole seed's kills could land before the first
    // acknowledgement. 50 µs keeps them within some tens of captures.
    capture_us = std::max(capture_us, 50.0);
    int status = 0;
    helper.kill_and_reap(status);
  }

  // Each reopen logs its recovery at warning level: keep the test's output readable.
  const auto saved_level = spdlog::get_level();
  spdlog::set_level(spdlog::level::err);
  struct RestoreLevel {
    spdlog::level::level_enum level;
    ~RestoreLevel() { spdlog::set_level(level); }
  } restore{saved_level};

  std::mt19937_64 rng(seed);
  std::set<fw::CaptureId> acked;
  std::size_t checked = 0;
  int kills = 0, early_kills = 0;
  fw::CaptureId next_first = 1;
  while (kills < kills_wanted) {
    Helper helper(session_dir, 1000);
    // One kill in eight comes before READY: during start-up and recovery itself.
    const bool early = rng() % 8 == 0;
    if (early) {
      std::this_thread::sleep_for(std::chrono::microseconds(rng() % 3000));
    } else {
      REQUIRE_MESSAGE(helper.wait_ready(std::chrono::seconds(10)),
                      "the crash helper hung or died before READY");
      const auto delay =
          static_cast<std::int64_t>(capture_us * 3.0 * static_cast<double>(rng() % 1000) / 1000.0);
      std::this_thread::sleep_for(std::chrono::microseconds(delay));
    }
    int status = 0;
    const bool killed = helper.kill_and_reap(status);
    REQUIRE_MESSAGE(killed, "the crash helper exited by itself, status " << status);
    ++kills;
    early_kills += early ? 1 : 0;
    for (const auto id : helper.acks())
      acked.insert(id);
    fw::CaptureId last = next_first;
    {
      st::RawDatabase db(session_dir / "session.sqlite");
      last = std::stoll(db.value("SELECT coalesce(max(id), 0) FROM captures")) + 1;
    }
    check_session(session_dir, next_first, acked, checked);
    next_first = last;
  }
  // The final, full check of every capture.
  std::size_t all_checked = 0;
  check_session(session_dir, 1, acked, all_checked);
  MESSAGE("seed " << seed << ": " << kills << " kills (" << early_kills << " before READY), "
                  << acked.size() << " acknowledged, " << all_checked
                  << " complete captures checked, ~" << static_cast<int>(capture_us)
                  << " us per capture");
  CHECK(kills >= kills_wanted);
  // The kills did not all land before the first capture. (At least one, not more: the kill
  // points are calibrated on the first captures, and on a loaded machine later captures can
  // take several times longer, so fewer of them are acknowledged before their kill.)
  CHECK(acked.size() >= 1);
}

}  // namespace

// 8 × 28 = 224 kills in the suite, split so that each case stays short under sanitizers.
TEST_CASE("crash safety: kill -9 at seeded random points (seed 1, 28 kills)") {
  run_kills(1, 28);
}
TEST_CASE("crash safety: kill -9 at seeded random points (seed 2, 28 kills)") {
  run_kills(2, 28);
}
TEST_CASE("crash safety: kill -9 at seeded random points (seed 3, 28 kills)") {
  run_kills(3, 28);
}
TEST_CASE("crash safety: kill -9 at seeded random points (seed 4, 28 kills)") {
  run_kills(4, 28);
}
TEST_CASE("crash safety: kill -9 at seeded random points (seed 5, 28 kills)") {
  run_kills(5, 28);
}
TEST_CASE("crash safety: kill -9 at seeded random points (seed 6, 28 kills)") {
  run_kills(6, 28);
}
TEST_CASE("crash safety: kill -9 at seeded random points (seed 7, 28 kills)") {
  run_kills(7, 28);
}
TEST_CASE("crash safety: kill -9 at seeded random points (seed 8, 28 kills)") {
  run_kills(8, 28);
}
