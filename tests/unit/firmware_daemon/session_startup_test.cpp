// Which session rigd writes into after a clean stop, after a crash, with --new-session, and
// the lock that keeps a second rigd out of a running one's session store.
#include <doctest/doctest.h>

#include <fstream>
#include <string>

#include "rv/core/error.hpp"
#include "rv/firmware/session.hpp"
#include "rv/firmware/session_startup.hpp"
#include "scratch_dir.hpp"

namespace fw = rv::firmware;

namespace {

const std::filesystem::path kRig = RV_RIGS_DIR "/sim.toml";

fw::SessionChoice this_boot() {
  fw::SessionChoice choice;
  choice.boot_id = "boot-A";
  return choice;
}

// A session that a crash left with one pending capture (no daemon_stopped event).
void make_interrupted(const std::filesystem::path& root, const std::string& name) {
  fw::Session session = fw::Session::create(root, kRig, name);
  session.log_event("daemon_started", {{"boot_id", "boot-A"}});
  session.begin_capture(fw::CaptureRequest{});
}

void make_closed(const std::filesystem::path& root, const std::string& name) {
  fw::Session session = fw::Session::create(root, kRig, name);
  session.log_event("daemon_started", nlohmann::json::object());
  session.log_event("daemon_stopped", nlohmann::json::object());
}

}  // namespace

TEST_CASE("startup: an interrupted session is recovered and resumed") {
  rv::test::TempDir root("startup-resume");
  make_interrupted(root, "day1");
  const fw::SessionStartup startup = fw::start_session(root, kRig, "day2", this_boot());
  REQUIRE(startup.session);
  CHECK(startup.resumed);
  CHECK(startup.session->name() == "day1");
  REQUIRE(startup.interrupted.size() == 1);
  CHECK(startup.interrupted[0].resumed);
  REQUIRE(startup.interrupted[0].recovery.incomplete.size() == 1);  // the pending capture
  CHECK(startup.session->capture(1).state == fw::CaptureState::incomplete);
  CHECK_FALSE(std::filesystem::exists(root / "day2"));
}

TEST_CASE("startup: a session interrupted in an earlier boot is recovered, closed, not resumed") {
  // CLOCK_MONOTONIC restarts at boot: one session must not hold two time bases.
  rv::test::TempDir root("startup-reboot");
  make_interrupted(root, "day1");
  fw::SessionChoice next_boot;
  next_boot.boot_id = "boot-B";
  const fw::SessionStartup startup = fw::start_session(root, kRig, "day1-after", next_boot);
  CHECK_FALSE(startup.resumed);
  CHECK(startup.session->name() == "day1-after");
  REQUIRE(startup.interrupted.size() == 1);
  CHECK(startup.interrupted[0].recovery.incomplete.size() == 1);
  fw::Session day1 = fw::Session::open(root / "day1");
  CHECK(day1.last_event_kind() == "session_closed");
  CHECK(day1.latest_event_details("session_closed")
            ->at("reason")
            .get<std::string>()
            .find("earlier boot") != std::string::npos);
}

TEST_CASE("startup: after a clean stop a new session starts, with a free name") {
  rv::test::TempDir root("startup-clean");
  make_closed(root, "sim-day");
  const fw::SessionStartup startup = fw::start_session(root, kRig, "sim-day", {});
  CHECK_FALSE(startup.resumed);
  CHECK(startup.interrupted.empty());
  CHECK(startup.session->name() == "sim-day-2");
}

TEST_CASE("startup: --new-session recovers and closes the interrupted session") {
  rv::test::TempDir root("startup-new");
  make_interrupted(root, "day1");
  {
    fw::SessionChoice choice = this_boot();
    choice.resume_interrupted = false;
    const fw::SessionStartup startup = fw::start_session(root, kRig, "day2", choice);
    CHECK_FALSE(startup.resumed);
    CHECK(startup.session->name() == "day2");
    REQUIRE(startup.interrupted.size() == 1);
    CHECK_FALSE(startup.interrupted[0].resumed);
    CHECK(startup.interrupted[0].recovery.incomplete.size() == 1);
  }
  // day1 is closed now: the next start finds nothing interrupted but day2 (never stopped).
  fw::Session day1 = fw::Session::open(root / "day1");
  CHECK(day1.last_event_kind() == "session_closed");
  CHECK(day1.capture(1).state == fw::CaptureState::incomplete);
}

TEST_CASE("startup: of two interrupted sessions the newest is resumed, the other closed") {
  rv::test::TempDir root("startup-two");
  make_interrupted(root, "older");
  make_interrupted(root, "newer");
  // File times can tie on coarse clocks: make the order explicit.
  const auto now = std::filesystem::file_time_type::clock::now();
  for (const char* file : {"session.sqlite", "session.sqlite-wal"}) {
    std::error_code ignored;
    std::filesystem::last_write_time(root / "older" / file, now - std::chrono::hours(2), ignored);
    std::filesystem::last_write_time(root / "newer" / file, now, ignored);
  }
  const fw::SessionStartup startup = fw::start_session(root, kRig, "x", this_boot());
  CHECK(startup.session->name() == "newer");
  REQUIRE(startup.interrupted.size() == 2);
  CHECK(fw::Session::open(root / "older").last_event_kind() == "session_closed");
}

TEST_CASE("startup: a session that cannot be opened is reported, not skipped silently") {
  rv::test::TempDir root("startup-bad");
  std::filesystem::create_directories(root / "broken");
  std::ofstream(root / "broken" / "session.sqlite") << "not a database";
  const fw::SessionStartup startup = fw::start_session(root, kRig, "fresh", {});
  REQUIRE(startup.unreadable.size() == 1);
  CHECK(startup.unreadable[0].find("broken") != std::string::npos);
  CHECK(startup.session->name() == "fresh");
}

TEST_CASE("startup: the session store lock keeps a second rigd out") {
  rv::test::TempDir root("startup-lock");
  {
    fw::SessionRootLock first(root);
    CHECK_THROWS_WITH_AS(fw::SessionRootLock{root.path()},
                         doctest::Contains("another rigd is using this session store"), rv::Error);
  }
  CHECK_NOTHROW(fw::SessionRootLock{root.path()});  // released with its owner
}
