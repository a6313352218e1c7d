// The store's one read-only reader (issue 23): what rview ingest and rview bundle read from a
// session, while rigd still has it open and after it closed, without changing the directory.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "db_check.hpp"
#include "rv/core/error.hpp"
#include "rv/core/sha256.hpp"
#include "rv/firmware/session.hpp"
#include "rv/firmware/session_reader.hpp"
#include "scratch_dir.hpp"
#include "sensor_test_support.hpp"
#include "store_test_support.hpp"

namespace fs = std::filesystem;
namespace fw = rv::firmware;
namespace st = rv::test::store;

namespace {

constexpr std::int64_t kS = 1'000'000'000;

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.insert(entry.path().filename().string());
  return names;
}

// A session with one complete capture whose sensors (a fix at 4 s, met) were recorded.
fw::Session make_session(const fs::path& root) {
  fs::create_directories(root);
  std::ofstream(root / "rig.toml") << "id = \"t\"\n";
  auto session = fw::Session::create(root, root / "rig.toml", "s");
  session.record_gnss({st::full_fix(4 * kS, 1)});
  const auto [id, state] = st::run_capture(session, 64, 5 * kS);
  REQUIRE(state == fw::CaptureState::complete);
  session.record_capture_sensors(id, session.sensors_at(5 * kS), st::request_at(5 * kS).requested);
  return session;
}

void check_reads_back(const fw::SessionReader& reader) {
  CHECK(reader.schema_version() == 2);
  CHECK(reader.info("name") == std::optional<std::string>("s"));
  CHECK_FALSE(reader.info("no such key").has_value());
  const auto captures = reader.captures();
  REQUIRE(captures.size() == 1);
  CHECK(captures[0].id == 1);
  CHECK(captures[0].state == "complete");
  CHECK(captures[0].utc_source == "gnss_pps");
  CHECK(captures[0].utc_uncertainty_ns == 500);
  CHECK(reader.capture(1).has_value());
  CHECK_FALSE(reader.capture(2).has_value());
  const auto cameras = reader.cameras(1);
  REQUIRE(cameras.size() == 3);
  CHECK(cameras[0].camera_id == "down");  // by camera id
  CHECK(cameras[0].download_state == "stored");
  CHECK(cameras[0].sha256 == rv::sha256_hex(st::image_bytes(1, "down", 64)));
  CHECK(cameras[0].size_bytes == 64);
  CHECK(reader.cameras().size() == 3);
  const auto sensors = reader.capture_sensors(1);
  REQUIRE(sensors.has_value());
  CHECK(sensors->utc_source == "gnss_pps");
  CHECK(sensors->gnss_age_ns == kS);
  REQUIRE(sensors->gnss_sample_id.has_value());
  const auto fix = reader.gnss_position(*sensors->gnss_sample_id);
  REQUIRE(fix.has_value());
  CHECK(fix->latitude_deg.has_value());
  CHECK_FALSE(reader.capture_sensors(2).has_value());
  CHECK_FALSE(reader.gnss_position(99).has_value());
}

}  // namespace

TEST_CASE("session reader: while rigd has the session open it sees the newest rows (mode=ro)") {
  rv::test::TempDir dir("reader-open");
  auto session = make_session(dir.path());
  REQUIRE(fs::exists(dir.path() / "s" / "session.sqlite-wal"));  // the writer is still open
  check_reads_back(fw::SessionReader::open(dir.path() / "s"));
}

TEST_CASE("session reader: a closed session is read as immutable, nothing created beside it") {
  rv::test::TempDir dir("reader-closed");
  { auto session = make_session(dir.path()); }
  const auto before = listing(dir.path() / "s");
  REQUIRE_FALSE(before.contains("session.sqlite-wal"));
  {
    const auto reader = fw::SessionReader::open(dir.path() / "s");
    check_reads_back(reader);
    CHECK(listing(dir.path() / "s") == before);  // no -shm, no -wal while reading
  }
  CHECK(listing(dir.path() / "s") == before);
}

TEST_CASE("session reader: a folder name with URI characters (?, #, %) is read, not misparsed") {
  rv::test::TempDir dir("reader-uri");
  const fs::path root = dir.path() / "field day #2 ?50% sun";
  { auto session = make_session(root); }
  check_reads_back(fw::SessionReader::open(root / "s"));
}

TEST_CASE(
    "session reader: not a session, another SQLite file, a newer schema, a schema-1 session") {
  rv::test::TempDir dir("reader-refusals");
  CHECK_THROWS_WITH_AS(fw::SessionReader::open(dir.path()),
                       doctest::Contains("session.sqlite: not a session"), rv::Error);
  { auto session = make_session(dir.path()); }
  const fs::path db = dir.path() / "s" / "session.sqlite";
  {
    st::RawDatabase raw(db);
    raw.exec("PRAGMA user_version = 3");
  }
  CHECK_THROWS_WITH_AS(
      fw::SessionReader::open(dir.path() / "s"),
      doctest::Contains("field 'PRAGMA user_version': unsupported session schema version"),
      rv::Error);
  {
    st::RawDatabase raw(db);
    raw.exec("PRAGMA user_version = 1");
  }
  const auto old = fw::SessionReader::open(dir.path() / "s");
  CHECK(old.captures().size() == 1);
  CHECK_THROWS_WITH_AS(old.capture_sensors(1),
                       doctest::Contains("the session has no sensor history"), rv::Error);
  {
    st::RawDatabase raw(db);
    raw.exec("PRAGMA application_id = 7");
  }
  CHECK_THROWS_WITH_AS(fw::SessionReader::open(dir.path() / "s"),
                       doctest::Contains("not a RenderView session database"), rv::Error);
  std::ofstream(db, std::ios::trunc) << "not a database at all";
  CHECK_THROWS_WITH_AS(fw::SessionReader::open(dir.path() / "s"),
                       doctest::Contains("session.sqlite"), rv::Error);
}
