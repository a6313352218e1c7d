// rigd when the world misbehaves: the card fills up in the middle of a capture (ENOSPC
// injected through the store's I/O seam), the card is nearly full before one, a camera
// vanishes mid-capture. The daemon stays up, says what happened, and the store agrees.
#include <doctest/doctest.h>

#include "daemon_test_support.hpp"
#include "rv/firmware/control_client.hpp"
#include "rv/firmware/fault_injecting_file_system.hpp"
#include "rv/firmware/session.hpp"

namespace fw = rv::firmware;
using nlohmann::json;

namespace {

json ask(const rv::test::RunningDaemon& daemon, const char* command) {
  static int id = 0;
  return fw::send_control_request(daemon.socket(), {{"id", ++id}, {"cmd", command}});
}

bool contains(const json& list, const std::string& value) {
  for (const auto& item : list)
    if (item.get<std::string>().find(value) != std::string::npos)
      return true;
  return false;
}

}  // namespace

TEST_CASE("rigd faults: the disk fills up mid-capture, nothing is acknowledged as complete") {
  rv::test::TempDir dir("rigd-enospc");
  fw::FaultInjectingFileSystem fs;
  std::filesystem::path session_dir;
  {
    rv::test::RunningDaemon daemon(dir,
                                   [&](fw::DaemonOptions& options) { options.file_system = &fs; });
    session_dir = daemon.session_dir();
    // A clean capture first, counting the store's calls it takes.
    const std::uint64_t before = fs.calls();
    REQUIRE(ask(daemon, "fire")["state"] == "complete");
    const std::uint64_t per_capture = fs.calls() - before;
    REQUIRE(per_capture > 6);

    // The disk is full from the middle of the next capture on (the first file's writes).
    fs.inject_from(fs.calls() + per_capture / 3, fw::Fault::no_space);
    const json full = ask(daemon, "fire");
    if (full["ok"] == true) {
      CHECK(full["state"] == "incomplete");
      CHECK_FALSE(full["flags"].empty());
    } else {
      CHECK(full["error"].get<std::string>().find("space") != std::string::npos);
    }
    // Still up and saying why it is not ready.
    const json status = ask(daemon, "status");
    CHECK(status["ok"] == true);
    CHECK(status["ready"] == false);
    CHECK_FALSE(status["not_ready_reasons"].empty());

    // Space comes back (files deleted): the next capture is complete again.
    fs.reset();
    const json again = ask(daemon, "fire");
    CHECK(again["state"] == "complete");
    CHECK(ask(daemon, "status")["ready"] == true);
  }
  fw::Session session = fw::Session::open(session_dir);
  CHECK(session.recovery().completed.empty());
  CHECK(session.recovery().incomplete.empty());  // the daemon finished it itself
  const auto records = session.captures();
  REQUIRE(records.size() == 3);
  CHECK(records[0].state == fw::CaptureState::complete);
  CHECK(records[1].state == fw::CaptureState::incomplete);
  CHECK(records[2].state == fw::CaptureState::complete);
  CHECK(session.check_capture(records[0].id).empty());
  CHECK(session.check_capture(records[2].id).empty());
  // No temporary file left behind by the failed writes.
  for (const auto& entry : std::filesystem::recursive_directory_iterator(session_dir))
    CHECK(entry.path().filename().string().find(".tmp") == std::string::npos);
}

TEST_CASE("rigd faults: a nearly full card refuses the capture and says how much is free") {
  rv::test::TempDir dir("rigd-card-full");
  fw::FaultInjectingFileSystem fs;
  rv::test::RunningDaemon daemon(dir,
                                 [&](fw::DaemonOptions& options) { options.file_system = &fs; });
  fs.set_available_bytes(10'000'000);
  const json status = ask(daemon, "status");
  CHECK(status["ready"] == false);
  CHECK(contains(status["not_ready_reasons"], "MiB free"));
  const json fire = ask(daemon, "fire");
  CHECK(fire["ok"] == false);
  CHECK(fire["error"].get<std::string>().find("capture refused") != std::string::npos);
  CHECK(ask(daemon, "captures")["captures"].empty());  // no capture begun
  fs.set_available_bytes(std::nullopt);
  CHECK(ask(daemon, "fire")["state"] == "complete");
}

TEST_CASE("rigd faults: a camera vanishing mid-capture flags it, the others are stored") {
  rv::test::TempDir dir("rigd-vanish");
  std::filesystem::path session_dir;
  {
    rv::test::RunningDaemon daemon(dir, [](fw::DaemonOptions& options) {
      options.sim_faults.emplace_back("sky", fw::SimCameraFault::vanishes_mid_capture);
    });
    session_dir = daemon.session_dir();
    const json fire = ask(daemon, "fire");
    REQUIRE(fire["ok"] == true);
    CHECK(fire["state"] == "incomplete");
    CHECK(contains(fire["flags"], "camera-failed:sky"));
    CHECK(fire["files"].size() == 2);
    const json status = ask(daemon, "status");
    CHECK(status["ready"] == false);
    CHECK(contains(status["not_ready_reasons"], "sky"));
    const json cameras = ask(daemon, "cameras");
    for (const auto& camera : cameras["cameras"])
      CHECK(camera["answered_last_capture"] == (camera["id"] != "sky"));
    // A second press still fires the other two.
    const json second = ask(daemon, "fire");
    CHECK(second["files"].size() == 2);
  }
  fw::Session session = fw::Session::open(session_dir);
  const auto records = session.captures();
  REQUIRE(records.size() == 2);
  for (const auto& record : records) {
    CHECK(record.state == fw::CaptureState::incomplete);
    int stored = 0;
    for (const auto& camera : record.cameras)
      stored += camera.download_state == fw::DownloadState::stored;
    CHECK(stored == 2);
  }
}

TEST_CASE("rigd faults: --sim-fault naming a camera the rig does not have is refused") {
  rv::test::TempDir dir("rigd-bad-fault");
  CHECK_THROWS_WITH(rv::test::RunningDaemon(dir,
                                            [](fw::DaemonOptions& options) {
                                              options.sim_faults.emplace_back(
                                                  "nope", fw::SimCameraFault::never_fires);
                                            }),
                    doctest::Contains("has no camera 'nope'"));
}

TEST_CASE(
    "rigd faults: the disk full from each write of a capture on, the database's writes included") {
  // Issue 22 item 2: a disk that filled during a capture (SQLite's writes failing too) left the
  // capture pending in the running daemon and after a clean stop, answered the fire with a
  // bare SQLite sentence, and the next start called the clean stop a crash. For every call of
  // one capture (file writes, fsyncs, renames and the database's writes, syncs): the disk is
  // full from that call on, the fire is answered naming its capture, space comes back, rigd
  // stops cleanly and starts again — and the store holds every capture complete or
  // incomplete (none pending), a fire answered "complete" is complete, and the restart finds
  // no interrupted session.
  std::uint64_t per_capture = 0;
  {
    rv::test::TempDir dir("rigd-full-count");
    fw::FaultInjectingFileSystem fs;
    fs.reach_database(true);
    rv::test::RunningDaemon daemon(dir,
                                   [&](fw::DaemonOptions& options) { options.file_system = &fs; });
    REQUIRE(ask(daemon, "fire")["state"] == "complete");
    const std::uint64_t before = fs.calls();
    REQUIRE(ask(daemon, "fire")["state"] == "complete");
    per_capture = fs.calls() - before;
  }
  REQUIRE(per_capture > 10);
  std::size_t refused = 0, answered_incomplete = 0, answered_complete = 0;
  for (std::uint64_t n = 1; n <= per_capture; ++n) {
    CAPTURE(n);
    rv::test::TempDir dir("rigd-full-" + std::to_string(n));
    fw::FaultInjectingFileSystem fs;
    fs.reach_database(true);
    std::filesystem::path session_dir;
    json fired;
    {
      rv::test::RunningDaemon daemon(dir, [&](fw::DaemonOptions& options) {
        options.file_system = &fs;
        options.session_name = "full";
      });
      session_dir = daemon.session_dir();
      REQUIRE(ask(daemon, "fire")["state"] == "complete");
      fs.inject_from(fs.calls() + n, fw::Fault::no_space);
      fired = ask(daemon, "fire");
      fs.reset();  // space is back
      if (fired["ok"] == true) {
        (fired["state"] == "complete" ? answered_complete : answered_incomplete)++;
      } else {
        ++refused;
        const std::string error = fired["error"].get<std::string>();
        INFO(error);
        // The capture by its id when one was begun, or refused before any.
        CHECK((error.find("capture 2") != std::string::npos ||
               error.find("capture refused") != std::string::npos));
        CHECK((error.find("database or disk is full") != std::string::npos ||
               error.find("No space left on device") != std::string::npos ||
               error.find("MiB free") != std::string::npos));
      }
      // The next capture after space came back is complete.
      CHECK(ask(daemon, "fire")["state"] == "complete");
    }
    fw::Session session = fw::Session::open(session_dir);
    INFO("fired: " << fired.dump());
    for (const auto& record : session.captures())
      INFO("capture " << record.id << ": " << fw::to_string(record.state) << " "
                      << record.incomplete_reason.value_or(""));
    CHECK(session.recovery().completed.empty());
    CHECK(session.recovery().incomplete.empty());  // nothing left pending by the running daemon
    for (const auto& record : session.captures())
      CHECK(record.state != fw::CaptureState::pending);
    if (fired["ok"] == true && fired["state"] == "complete") {
      const auto records = session.captures();
      REQUIRE(records.size() >= 2);
      CHECK(records[1].state == fw::CaptureState::complete);
      CHECK(session.check_capture(records[1].id).empty());
    }
  }
  MESSAGE("fault figures: disk full from each of "
          << per_capture << " calls of a capture (files and database): " << answered_complete
          << " answered complete, " << answered_incomplete << " incomplete, " << refused
          << " with an error naming the capture; 0 left pending, 0 lost");
}
