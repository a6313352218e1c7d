// rview ingest end to end on a real session store: tethered images verified against their
// recorded SHA-256, the untethered camera's images found on a card, nothing altered.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <unistd.h>

#include "rv/core/error.hpp"
#include "rv/firmware/session.hpp"
#include "rv/firmware/sha256.hpp"
#include "rv/ingest/ingest.hpp"
#include "rv/raw/dng_writer.hpp"

namespace rv::ingest {
namespace {

namespace fs = std::filesystem;
namespace fw = rv::firmware;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

constexpr std::int64_t kT0Ns = 1781000000LL * 1000000000LL;
constexpr double kRangeClockOffsetS = -4 * 3600.0 + 31.0;  // camera set to local time, 31 s fast

// "YYYY:MM:DD HH:MM:SS" of t (s since 1970, read as the camera's clock).
std::string exif_time(double t) {
  const auto secs = static_cast<std::time_t>(std::llround(t));
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y:%m:%d %H:%M:%S", &tm);
  return text;
}

void write_card_dng(const fs::path& path, const std::string& serial, double camera_clock_s,
                    std::uint32_t counter) {
  raw::RawMosaic mosaic{.width = 24,
                        .height = 24,
                        .cfa = raw::CfaPattern::rggb,
                        .dn = std::vector<std::uint16_t>(24 * 24, 300),
                        .black_level_dn = 128,
                        .white_level_dn = 4095,
                        .bits_per_sample = 12};
  raw::DngMetadata m;
  m.make = "NIKON CORPORATION";
  m.model = "NIKON D1X";
  m.serial = serial;
  m.datetime_original = exif_time(camera_clock_s);
  m.image_number = counter;
  raw::write_dng(path, mosaic, m);
}

TEST_CASE(
    "ingest: stored images verified, card images matched, missing and strays reported, nothing "
    "altered") {
  const TempDir tmp("rv-ingest");
  const fs::path root = tmp.path / "sessions", card = tmp.path / "card" / "DCIM" / "100NCD1X";
  fs::create_directories(root);
  fs::create_directories(card);
  const std::vector<double> offsets_s = {0, 60, 120, 121, 300};
  fs::path session_dir;
  {
    fw::Session session = fw::Session::create(root, RV_TEST_RIG, "field-day");
    session_dir = session.directory();
    for (std::size_t k = 0; k < offsets_s.size(); ++k) {
      const std::int64_t utc = kT0Ns + static_cast<std::int64_t>(offsets_s[k] * 1e9);
      const auto id = session.begin_capture(
          {.requested = {
               .monotonic_ns = utc, .utc_ns = utc, .utc_source = fw::UtcSource::gnss_pps}});
      for (const char* cam : {"sky", "ground", "range"})
        session.record_camera(id, {.camera_id = cam});
      session.add_file(id, "sky", "DSC_" + std::to_string(k) + ".NEF",
                       "sky image " + std::to_string(k));
      session.add_file(id, "ground", "DSC_" + std::to_string(k) + ".NEF",
                       "ground image " + std::to_string(k));
      // Capture 5's range image never came (absent): looked for on the card all the same.
      session.set_download_state(id, "range",
                                 k == 4 ? fw::DownloadState::absent : fw::DownloadState::on_card);
      (void)session.finish_capture(id, {});
    }
  }
  // The range camera's card: captures 1–4 (capture 5's image is missing), a test shot, a
  // file of another body, a text file, a damaged "raw".
  std::uint32_t counter = 4100;
  for (std::size_t k = 0; k < 4; ++k) {
    const double t = 1781000000.0 + offsets_s[k] + kRangeClockOffsetS;
    write_card_dng(card / ("DSC_" + std::to_string(counter) + ".NEF"), "SIM-D1X-RANGE", t, counter);
    ++counter;
    if (k == 1) {
      write_card_dng(card / ("DSC_" + std::to_string(counter) + ".NEF"), "SIM-D1X-RANGE", t + 25,
                     counter);
      ++counter;
    }
  }
  write_card_dng(card / "DSC_9000.NEF", "SOMEONE-ELSE", 1781000000.0 + 60 + kRangeClockOffsetS,
                 9000);
  std::ofstream(card / "notes.txt") << "lens cap on at 14:02";
  std::ofstream(card / "DSC_9999.NEF") << "cut short";
  // One tethered image damaged after the session (same size, other bytes).
  const fs::path damaged = session_dir / "captures" / "3" / "sky-DSC_2.NEF";
  REQUIRE(fs::exists(damaged));
  std::string bytes = read_all(damaged);
  bytes[0] = bytes[0] == 'X' ? 'Y' : 'X';
  std::ofstream(damaged, std::ios::binary | std::ios::trunc) << bytes;

  const std::string db_before = fw::sha256_hex(read_all(session_dir / "session.sqlite"));
  std::vector<std::pair<fs::path, fs::file_time_type>> card_times;
  for (const auto& e : fs::recursive_directory_iterator(tmp.path / "card"))
    if (e.is_regular_file())
      card_times.emplace_back(e.path(), fs::last_write_time(e.path()));

  const IngestReport r = ingest_session(session_dir, {.card_dirs = {tmp.path / "card"}});
  const auto& s = r.summary;
  CHECK(s.stored_ok == 9);
  CHECK(s.stored_bad == 1);
  CHECK(s.on_card_matched == 4);
  CHECK(s.on_card_missing == 1);
  CHECK(s.card_files_unmatched == 2);  // the test shot and the other body
  CHECK(s.card_files_unreadable == 1);
  CHECK_FALSE(s.clean());
  CHECK(r.json["skipped_non_raw_files"] == 1);
  bool named_damaged = false;
  for (const auto& j : r.json["stored"])
    if (j["status"] == "bad")
      named_damaged = j["file"].get<std::string>().find("sky-DSC_2.NEF") != std::string::npos &&
                      j["problem"].get<std::string>().find("SHA-256") != std::string::npos;
  CHECK(named_damaged);
  // Captures 1–4 ↔ DSC_4100, 4101, 4103, 4104 (4102 is the test shot).
  const std::vector<std::string> expected = {"DSC_4100.NEF", "DSC_4101.NEF", "DSC_4103.NEF",
                                             "DSC_4104.NEF"};
  REQUIRE(r.json["on_card"].size() == 4);
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& j = r.json["on_card"][k];
    CHECK(j["capture_id"] == static_cast<int>(k) + 1);
    CHECK(fs::path(j["file"].get<std::string>()).filename() == expected[k]);
  }
  REQUIRE(r.json["missing"].size() == 1);
  CHECK(r.json["missing"][0]["capture_id"] == 5);
  CHECK(r.json["missing"][0]["download_state"] == "absent");
  CHECK(r.json["on_card"][0]["download_state"] == "on_card");
  const auto& range = r.json["cameras"][0];
  CHECK(range["camera"] == "range");
  CHECK(std::abs(range["clock_offset_s"].get<double>() - kRangeClockOffsetS) < 1.0);

  // Nothing altered: the database byte for byte, nothing added beside it (no -shm or -wal
  // left by reading a closed session), every card file's time.
  CHECK(fw::sha256_hex(read_all(session_dir / "session.sqlite")) == db_before);
  CHECK_FALSE(fs::exists(session_dir / "session.sqlite-shm"));
  CHECK_FALSE(fs::exists(session_dir / "session.sqlite-wal"));
  for (const auto& [p, t] : card_times)
    CHECK(fs::last_write_time(p) == t);

  // Given relative paths, the report still names the session and the card files absolutely:
  // rview bundle --ingest reads them from wherever it runs.
  const fs::path cwd = fs::current_path();
  fs::current_path(tmp.path);
  const IngestReport relative =
      ingest_session(fs::relative(session_dir, tmp.path), {.card_dirs = {"card"}});
  fs::current_path(cwd);
  CHECK(fs::path(relative.json["session"].get<std::string>()).is_absolute());
  CHECK(fs::equivalent(relative.json["session"].get<std::string>(), session_dir));
  REQUIRE(relative.json["on_card"].size() == 4);
  for (const auto& j : relative.json["on_card"]) {
    const fs::path file = j["file"].get<std::string>();
    CHECK(file.is_absolute());
    CHECK(fs::exists(file));
  }
}

TEST_CASE("ingest refuses what is not a session, and a card directory that does not exist") {
  const TempDir tmp("rv-ingest-bad");
  CHECK_THROWS_WITH_AS((void)ingest_session(tmp.path / "nope", {}),
                       doctest::Contains("no such session"), Error);
  CHECK_THROWS_WITH_AS((void)ingest_session(tmp.path, {}), doctest::Contains("session.sqlite"),
                       Error);
  std::ofstream(tmp.path / "session.sqlite")
      << "not a database, just text long enough to be read as one";
  CHECK_THROWS_AS((void)ingest_session(tmp.path, {}), Error);
}

}  // namespace
}  // namespace rv::ingest
