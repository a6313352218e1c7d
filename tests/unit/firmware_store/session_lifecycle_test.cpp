#include <doctest/doctest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "db_check.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/fault_injecting_file_system.hpp"
#include "rv/firmware/session.hpp"
#include "rv/firmware/sha256.hpp"
#include "scratch_dir.hpp"
#include "store_test_support.hpp"

namespace fw = rv::firmware;
namespace st = rv::test::store;

namespace {

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::filesystem::path write_rig(const rv::test::TempDir& dir) {
  const auto path = dir / "my-rig.toml";
  std::ofstream(path) << "format_version = 1\nid = \"t\"\nname = \"Test\"\n";
  return path;
}

fw::SessionOptions options_with(st::StepClock& clock, fw::FileSystem* fs = nullptr) {
  return {
      .file_system = fs, .clock = [&clock] { return clock(); }, .free_space_margin_bytes = 1000};
}

}  // namespace

TEST_CASE("session: create lays out the directory and refuses bad names and duplicates") {
  rv::test::TempDir dir("store-create");
  const auto rig = write_rig(dir);
  {
    auto session = fw::Session::create(dir, rig, "field-1_2024-05-01T1015Z");
    CHECK(session.name() == "field-1_2024-05-01T1015Z");
    CHECK(session.directory() == dir / "field-1_2024-05-01T1015Z");
  }
  const auto s = dir / "field-1_2024-05-01T1015Z";
  CHECK(rv::test::entries(dir) ==
        std::vector<std::string>{"field-1_2024-05-01T1015Z", "my-rig.toml"});
  CHECK(std::filesystem::is_directory(s / "captures"));
  CHECK(std::filesystem::is_regular_file(s / "session.sqlite"));
  CHECK(slurp(s / "rig.toml") == slurp(rig));

  CHECK_THROWS_WITH_AS(fw::Session::create(dir, rig, "field-1_2024-05-01T1015Z"),
                       doctest::Contains("exists already"), rv::Error);
  for (const char* bad : {"", ".hidden", "-x", "a/b", "a b", "x:y"}) {
    CAPTURE(bad);
    CHECK_THROWS_WITH_AS(fw::Session::create(dir, rig, bad),
                         doctest::Contains("invalid session name"), rv::Error);
  }
  CHECK_THROWS_WITH_AS(fw::Session::create(dir, dir / "no-rig.toml", "s2"),
                       doctest::Contains("cannot open rig file"), rv::Error);
  CHECK_THROWS_WITH_AS(fw::Session::create(dir / "no-root", rig, "s2"),
                       doctest::Contains("session store directory does not exist"), rv::Error);
}

TEST_CASE("session: a capture's life cycle, read back and reopened") {
  rv::test::TempDir dir("store-life");
  st::StepClock clock;
  auto session = fw::Session::create(dir, write_rig(dir), "s", options_with(clock));
  const auto id = session.begin_capture(st::request_at(7'000'000'000));
  CHECK(session.capture(id).state == fw::CaptureState::pending);
  session.record_camera(id, {.camera_id = "up", .release_ns = 7'000'001'000, .sync_ns = {}});
  session.record_camera(id, {.camera_id = "up", .release_ns = {}, .sync_ns = 7'080'000'000});
  session.record_camera(
      id, {.camera_id = "down", .release_ns = 7'000'001'000, .sync_ns = 7'090'000'000});
  session.record_camera(id, {.camera_id = "range", .release_ns = {}, .sync_ns = {}});
  const auto up = session.add_file(id, "up", "DSC_0001.NEF", "sky raw bytes");
  CHECK(up.file_name == "up-DSC_0001.NEF");
  CHECK(up.sha256 == fw::sha256_hex("sky raw bytes"));
  CHECK(up.size_bytes == 13);
  const auto source = dir / "DSC_0042.NEF";
  std::ofstream(source, std::ios::binary) << st::image_bytes(1, "down", 3'000'000);
  const auto down = session.add_file_from(id, "down", source);
  CHECK(down.file_name == "down-DSC_0042.NEF");
  CHECK(down.sha256 == fw::sha256_hex(st::image_bytes(1, "down", 3'000'000)));
  session.set_download_state(id, "range", fw::DownloadState::absent);
  CHECK_THROWS_WITH_AS(session.add_file(id, "up", "again.NEF", "x"),
                       doctest::Contains("already has a stored file"), rv::Error);

  CHECK(session.finish_capture(id, {.skew_ms = 10.0,
                                    .verdict = fw::StoredSkewVerdict::in_window,
                                    .flags = {"camera-missing:range"}}) ==
        fw::CaptureState::complete);
  CHECK_THROWS_WITH_AS(session.finish_capture(id, {}), doctest::Contains("is complete"), rv::Error);
  CHECK_THROWS_AS(session.add_file(id, "range", "late.NEF", "x"), rv::Error);

  const auto check = [&](const fw::Session& s) {
    const auto record = s.capture(id);
    CHECK(record.state == fw::CaptureState::complete);
    CHECK(record.requested.monotonic_ns == 7'000'000'000);
    CHECK(record.requested.utc_source == fw::UtcSource::gnss_pps);
    CHECK(record.requested.utc_uncertainty_ns == 500);
    CHECK(record.skew_ms == 10.0);
    CHECK(record.verdict == fw::StoredSkewVerdict::in_window);
    CHECK(record.flags == std::vector<std::string>{"camera-missing:range"});
    REQUIRE(record.cameras.size() == 3);
    CHECK(record.cameras[0].camera_id == "down");
    CHECK(record.cameras[1].camera_id == "range");
    CHECK(record.cameras[1].download_state == fw::DownloadState::absent);
    CHECK(record.cameras[2].camera_id == "up");
    CHECK(record.cameras[2].release_ns == 7'000'001'000);  // kept when the sync came later
    CHECK(record.cameras[2].sync_ns == 7'080'000'000);
    CHECK(record.cameras[2].sha256 == up.sha256);
    CHECK(s.check_capture(id).empty());
  };
  check(session);

  const auto json = nlohmann::json::parse(slurp(session.capture_directory(id) / "capture.json"));
  CHECK(json["format"] == "rv-capture");
  CHECK(json["capture_id"] == id);
  CHECK(json["session"] == "s");
  CHECK(json["verdict"] == "in_window");
  CHECK(json["cameras"][2]["file"] == "up-DSC_0001.NEF");
  CHECK(json["cameras"][2]["sha256"] == up.sha256);

  st::RawDatabase db(session.database_path());
  CHECK(db.value("SELECT count(*) FROM events WHERE kind = 'capture_complete'") == "1");
  CHECK(rv::test::store::database_problems(session.database_path()).empty());

  auto reopened = fw::Session::open(session.directory(), options_with(clock));
  CHECK(reopened.recovery().completed.empty());
  CHECK(reopened.recovery().incomplete.empty());
  CHECK(reopened.recovery().notes.empty());
  check(reopened);
  CHECK(reopened.captures().size() == 1);
}

TEST_CASE("session: a failed or unfinished camera makes the capture incomplete, not complete") {
  rv::test::TempDir dir("store-unfinished");
  st::StepClock clock;
  auto session = fw::Session::create(dir, write_rig(dir), "s", options_with(clock));
  const auto id = session.begin_capture(st::request_at(1));
  session.add_file(id, "up", "a.NEF", "a");
  session.record_camera(id, {.camera_id = "down", .release_ns = 2, .sync_ns = {}});
  CHECK(session.finish_capture(id, {}) == fw::CaptureState::incomplete);
  const auto record = session.capture(id);
  REQUIRE(record.incomplete_reason);
  CHECK(record.incomplete_reason->find("down (pending)") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(session.capture_directory(id) / "capture.json"));

  // A camera that never fired is named beside the failed one (issue 22).
  const auto both = session.begin_capture(st::request_at(3));
  session.record_camera(both, {.camera_id = "down", .release_ns = 4, .sync_ns = {}});
  session.set_download_state(both, "down", fw::DownloadState::failed);
  session.record_camera(both, {.camera_id = "range", .release_ns = 4, .sync_ns = {}});
  session.set_download_state(both, "range", fw::DownloadState::absent);
  CHECK(session.finish_capture(both, {}) == fw::CaptureState::incomplete);
  const auto named = session.capture(both).incomplete_reason.value_or("");
  CHECK(named.find("down (failed)") != std::string::npos);
  CHECK(named.find("no image from camera range (absent") != std::string::npos);

  const auto other = session.begin_capture(st::request_at(2));
  session.mark_incomplete(other, "camera 'range' vanished");
  CHECK(session.capture(other).incomplete_reason == "camera 'range' vanished");
  CHECK_THROWS_AS(session.mark_incomplete(other, "twice"), rv::Error);
  CHECK_THROWS_WITH_AS(session.add_file(id + 100, "up", "a.NEF", "a"),
                       doctest::Contains("no capture"), rv::Error);
  CHECK_THROWS_WITH_AS(session.add_file(other, "UP", "a.NEF", "a"),
                       doctest::Contains("invalid camera name"), rv::Error);
  CHECK_THROWS_WITH_AS(session.add_file(other, "up", "../x", "a"),
                       doctest::Contains("invalid image file name"), rv::Error);
  CHECK(rv::test::store::database_problems(session.database_path()).empty());
}

TEST_CASE("session: can_store checks free space through the seam, with the margin") {
  rv::test::TempDir dir("store-space");
  st::StepClock clock;
  fw::FaultInjectingFileSystem fs;
  auto session = fw::Session::create(dir, write_rig(dir), "s", options_with(clock, &fs));
  fs.set_available_bytes(26'000'000);
  CHECK(session.can_store(25'999'000));  // + 1000 margin fits exactly
  CHECK_FALSE(session.can_store(25'999'001));
  const auto check = session.check_space(40'000'000);
  CHECK_FALSE(check.fits);
  CHECK(check.available_bytes == 26'000'000);
  CHECK(check.needed_bytes == 40'001'000);
  CHECK(check.message.find("not enough free space") != std::string::npos);
  CHECK(check.message.find("24.8 MiB free") != std::string::npos);  // 26 000 000 bytes
  fs.set_available_bytes(std::nullopt);
  CHECK(session.can_store(1));  // the real disk has a byte to spare
  fs.inject(fs.calls() + 1, fw::Fault::io_error);
  CHECK_THROWS_WITH_AS(session.can_store(1), doctest::Contains("cannot read the free space"),
                       rv::Error);
}
