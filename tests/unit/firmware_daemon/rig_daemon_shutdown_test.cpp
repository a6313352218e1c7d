// Signals at each step of a stop (issue 22's fault campaign). A stop has nine steps
// (rv::firmware::kShutdownSteps: from the request through the rig thread, the socket, the
// sensors and their last samples, the settling of captures, the indicators, to the recorded
// stop); at each one the test delivers
//   - SIGTERM and SIGINT again (an impatient operator, systemd's repeated stop): absorbed —
//     the stop runs to its end, recorded as clean, the capture fired before it complete;
//   - SIGKILL (systemd's final kill, a power cut): the acknowledged capture survives whole,
//     nothing is left pending after recovery, and the session is called interrupted exactly
//     when the stop was not yet recorded (a kill after the last step leaves a clean stop).
// The kill runs in a forked child so that the test itself survives it.
#include <doctest/doctest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "daemon_test_support.hpp"
#include "rv/firmware/control_client.hpp"
#include "rv/firmware/rig_daemon.hpp"
#include "rv/firmware/session.hpp"
#include "scratch_dir.hpp"

namespace fw = rv::firmware;
using nlohmann::json;
using rv::test::RunningDaemon;

namespace {

std::int64_t fire(const RunningDaemon& daemon) {
  const json fired = fw::send_control_request(daemon.socket(), {{"id", 1}, {"cmd", "fire"}});
  REQUIRE(fired.value("ok", false));
  return fired["capture"].get<std::int64_t>();
}

// The acknowledged capture is whole and no capture is left pending (after recovery).
void check_store(const std::filesystem::path& session_dir, std::int64_t acknowledged) {
  const fw::Session session = fw::Session::open(session_dir);
  const fw::CaptureRecord record = session.capture(acknowledged);
  CHECK(record.state == fw::CaptureState::complete);
  CHECK(session.check_capture(acknowledged).empty());
  for (const fw::CaptureRecord& r : session.captures())
    CHECK(r.state != fw::CaptureState::pending);
}

}  // namespace

TEST_CASE("rigd faults: SIGTERM and SIGINT again at each step of a stop are absorbed") {
  int rounds = 0;
  for (const std::string_view target : fw::kShutdownSteps) {
    CAPTURE(std::string(target));
    rv::test::TempDir dir("rigd-stop-signal-" + std::to_string(rounds));
    std::vector<std::string> seen;
    std::int64_t acknowledged = 0;
    std::filesystem::path session_dir;
    {
      RunningDaemon daemon(dir, [&seen, target](fw::DaemonOptions& o) {
        o.handle_signals = true;  // the process's SIGTERM and SIGINT go to this daemon
        o.shutdown_step_hook = [&seen, target](std::string_view step) {
          seen.emplace_back(step);
          if (step == target) {
            ::raise(SIGTERM);
            ::raise(SIGINT);
          }
        };
      });
      session_dir = daemon.session_dir();
      acknowledged = fire(daemon);
      daemon.stop();
    }
    // Every step ran, once, in order: the second signals neither cut nor repeated the stop.
    CHECK(seen == std::vector<std::string>(fw::kShutdownSteps.begin(), fw::kShutdownSteps.end()));
    check_store(session_dir, acknowledged);
    CHECK(fw::Session::open(session_dir).last_event_kind() == "daemon_stopped");
    ++rounds;
  }
  MESSAGE("fault figures: SIGTERM + SIGINT at each of "
          << rounds
          << " stop steps: every stop completed and recorded "
             "clean, 0 acknowledged captures lost");
}

TEST_CASE("rigd faults: SIGKILL at each step of a stop loses nothing acknowledged") {
  int kills = 0, interrupted = 0;
  for (std::size_t k = 0; k < fw::kShutdownSteps.size(); ++k) {
    const std::string_view target = fw::kShutdownSteps[k];
    CAPTURE(std::string(target));
    rv::test::TempDir dir("rigd-stop-kill-" + std::to_string(k));
    int channel[2];
    REQUIRE(::pipe(channel) == 0);
    std::fflush(nullptr);  // the child must not write this process's buffered output again
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      // The child: no test assertions (they belong to the parent); its exit says what failed.
      ::close(channel[0]);
      try {
        RunningDaemon daemon(dir, [target](fw::DaemonOptions& o) {
          o.shutdown_step_hook = [target](std::string_view step) {
            if (step == target)
              ::raise(SIGKILL);
          };
        });
        const json fired = fw::send_control_request(daemon.socket(), {{"id", 1}, {"cmd", "fire"}});
        if (!fired.value("ok", false))
          ::_exit(3);
        const std::int64_t id = fired["capture"].get<std::int64_t>();
        const std::string where = daemon.session_dir().string();
        if (::write(channel[1], &id, sizeof id) != sizeof id)
          ::_exit(4);
        if (::write(channel[1], where.data(), where.size()) != static_cast<ssize_t>(where.size()))
          ::_exit(4);
        ::close(channel[1]);
        daemon.stop();
      } catch (...) {
        ::_exit(5);
      }
      ::_exit(6);  // the stop ended without reaching the step
    }
    ::close(channel[1]);
    std::int64_t acknowledged = -1;
    std::string where;
    REQUIRE(::read(channel[0], &acknowledged, sizeof acknowledged) == sizeof acknowledged);
    char buffer[4096];
    for (ssize_t n; (n = ::read(channel[0], buffer, sizeof buffer)) > 0;)
      where.append(buffer, static_cast<std::size_t>(n));
    ::close(channel[0]);
    int status = 0;
    REQUIRE(::waitpid(pid, &status, 0) == pid);
    REQUIRE_MESSAGE(WIFSIGNALED(status), "the child exited with " << WEXITSTATUS(status));
    CHECK(WTERMSIG(status) == SIGKILL);
    ++kills;
    // The stop was recorded only at the last step: before it, the next start must call the
    // session interrupted; after it, clean.
    const bool recorded = k + 1 == fw::kShutdownSteps.size();
    {
      const fw::Session session = fw::Session::open(where);
      CHECK((session.last_event_kind() == "daemon_stopped") == recorded);
      if (!recorded)
        ++interrupted;
    }
    check_store(where, acknowledged);
    // And rigd starts again on that store and stops cleanly.
    {
      RunningDaemon again(dir);
      again.stop();
    }
  }
  MESSAGE("fault figures: SIGKILL at each of "
          << kills << " stop steps: " << interrupted
          << " stops left unrecorded and found interrupted, 1 recorded "
             "clean; 0 acknowledged captures lost, 0 pending");
}
