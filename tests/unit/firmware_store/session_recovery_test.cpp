// Recovery on open, from the states a crash can leave (made here by hand, deterministically;
// session_crash_test.cpp makes them with kill -9).
#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <string>

#include "db_check.hpp"
#include "rv/firmware/session.hpp"
#include "rv/firmware/sha256.hpp"
#include "scratch_dir.hpp"
#include "store_test_support.hpp"

namespace fw = rv::firmware;
namespace st = rv::test::store;

namespace {

struct Fixture {
  rv::test::TempDir dir{"store-recovery"};
  std::filesystem::path session_dir = dir / "s";
  Fixture() {
    std::ofstream(dir / "rig.toml") << "id = \"t\"\n";
    fw::Session::create(dir, dir / "rig.toml", "s");
  }
  void set_pending(fw::CaptureId id) {
    st::RawDatabase db(session_dir / "session.sqlite");
    db.exec("UPDATE captures SET state = 'pending', verdict = NULL WHERE id = " +
            std::to_string(id));
  }
  std::string reason(fw::Session& s, fw::CaptureId id) {
    return s.capture(id).incomplete_reason.value_or("(none)");
  }
};

}  // namespace

TEST_CASE_FIXTURE(Fixture, "recovery: capture.json durable but the row not marked -> complete") {
  fw::CaptureId id = 0;
  {
    auto s = fw::Session::open(session_dir);
    id = st::run_capture(s, 100).first;
  }
  set_pending(id);  // the crash came between capture.json and the commit
  auto s = fw::Session::open(session_dir);
  CHECK(s.recovery().completed == std::vector<fw::CaptureId>{id});
  const auto record = s.capture(id);
  CHECK(record.state == fw::CaptureState::complete);
  CHECK(record.verdict == fw::StoredSkewVerdict::in_window);  // taken from capture.json
  CHECK(record.skew_ms == 2.0);
  CHECK(st::database_problems(s.database_path()).empty());
}

TEST_CASE_FIXTURE(Fixture,
                  "recovery: files kept but no capture.json -> incomplete, reason logged") {
  fw::CaptureId id = 0;
  {
    auto s = fw::Session::open(session_dir);
    id = s.begin_capture(st::request_at(1));
    s.add_file(id, "up", "a.NEF", "aaa");
  }
  auto s = fw::Session::open(session_dir);
  CHECK(s.recovery().incomplete == std::vector<fw::CaptureId>{id});
  CHECK(reason(s, id).find("capture.json is missing") != std::string::npos);
  // The stored image is not dropped: it stays, recorded, with its hash.
  CHECK(s.capture(id).cameras.at(0).download_state == fw::DownloadState::stored);
  CHECK(std::filesystem::exists(s.capture_directory(id) / "up-a.NEF"));
  st::RawDatabase db(s.database_path());
  CHECK(db.value("SELECT count(*) FROM events WHERE kind = 'capture_incomplete' AND "
                 "capture_id = " +
                 std::to_string(id)) == "1");
  CHECK(db.value("SELECT count(*) FROM events WHERE kind = 'recovery'") == "1");
}

TEST_CASE_FIXTURE(Fixture, "recovery: a changed image fails its hash -> incomplete") {
  fw::CaptureId id = 0;
  {
    auto s = fw::Session::open(session_dir);
    id = st::run_capture(s, 100).first;
    std::ofstream(s.capture_directory(id) / "up-DSC_0001.NEF", std::ios::binary | std::ios::app)
        << "x";
  }
  set_pending(id);
  auto s = fw::Session::open(session_dir);
  CHECK(s.recovery().incomplete == std::vector<fw::CaptureId>{id});
  CHECK(reason(s, id).find("up-DSC_0001.NEF' has 101 bytes, recorded 100") != std::string::npos);
}

TEST_CASE_FIXTURE(Fixture, "recovery: temporaries go, a renamed but unrecorded file is kept") {
  fw::CaptureId id = 0;
  {
    auto s = fw::Session::open(session_dir);
    id = s.begin_capture(st::request_at(1));
    s.add_file(id, "up", "a.NEF", "aaa");
  }
  const auto capture_dir = session_dir / "captures" / std::to_string(id);
  // A crash mid-write of down's file, and one after range's rename but before its row said so.
  std::ofstream(capture_dir / ".tmp-1-0-down-b.NEF") << "half";
  std::ofstream(session_dir / "captures" / ".tmp-1-1-x") << "?";
  {
    st::RawDatabase db(session_dir / "session.sqlite");
    db.exec("INSERT INTO capture_cameras (capture_id, camera_id, file_name) VALUES (" +
            std::to_string(id) + ", 'range', 'range-c.NEF'), (" + std::to_string(id) +
            ", 'down', 'down-b.NEF')");
  }
  std::ofstream(capture_dir / "range-c.NEF") << "ccc";
  std::filesystem::create_directory(session_dir / "captures" / "999");

  auto s = fw::Session::open(session_dir);
  CHECK(s.recovery().removed_temporary_files.size() == 2);
  CHECK_FALSE(std::filesystem::exists(capture_dir / ".tmp-1-0-down-b.NEF"));
  CHECK(s.recovery().incomplete == std::vector<fw::CaptureId>{id});
  REQUIRE(s.recovery().notes.size() == 1);
  CHECK(s.recovery().notes[0].find("captures/999 belongs to no capture") != std::string::npos);
  const auto record = s.capture(id);
  REQUIRE(record.cameras.size() == 3);
  CHECK(record.cameras[0].download_state == fw::DownloadState::failed);  // down
  CHECK(record.cameras[1].download_state == fw::DownloadState::stored);  // range, recovered
  CHECK(record.cameras[1].sha256 == fw::sha256_hex("ccc"));
  st::RawDatabase db(s.database_path());
  CHECK(db.value("SELECT count(*) FROM events WHERE kind = 'temporary_file_removed'") == "2");
  CHECK(db.value("SELECT count(*) FROM events WHERE kind = 'file_recovered'") == "1");
  CHECK(st::database_problems(s.database_path()).empty());
}

TEST_CASE_FIXTURE(Fixture, "recovery: a pending capture without its directory -> incomplete") {
  fw::CaptureId id = 0;
  {
    auto s = fw::Session::open(session_dir);
    id = s.begin_capture(st::request_at(1));
  }
  std::filesystem::remove_all(session_dir / "captures" / std::to_string(id));
  auto s = fw::Session::open(session_dir);
  CHECK(reason(s, id).find("is missing") != std::string::npos);
  // Recovery twice changes nothing more.
  auto again = fw::Session::open(session_dir);
  CHECK(again.recovery().incomplete.empty());
  CHECK(again.recovery().completed.empty());
}
