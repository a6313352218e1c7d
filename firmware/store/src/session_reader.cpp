#include "rv/firmware/session_reader.hpp"

#include <sqlite3.h>

#include <array>
#include <system_error>

#include "rv/core/error.hpp"
#include "rv/firmware/session_schema.hpp"
#include "sqlite_database.hpp"

namespace rv::firmware {
namespace {

namespace fs = std::filesystem;

StoredCaptureRow capture_row(const detail::Statement& s) {
  return {.id = s.integer(0),
          .state = s.text(1),
          .requested_utc_ns = s.integer(2),
          .utc_source = s.text(3),
          .utc_uncertainty_ns = s.optional_integer(4)};
}

StoredCameraRow camera_row(const detail::Statement& s) {
  return {.capture_id = s.integer(0),
          .camera_id = s.text(1),
          .download_state = s.text(2),
          .file_name = s.optional_text(3),
          .sha256 = s.optional_text(4),
          .size_bytes = s.optional_integer(5)};
}

// Every row of a statement, converted.
template <typename Row>
std::vector<Row> all_rows(detail::Statement& s, Row (*convert)(const detail::Statement&)) {
  std::vector<Row> out;
  while (s.step())
    out.push_back(convert(s));
  return out;
}

constexpr const char* kCaptureColumns =
    "SELECT id, state, requested_utc_ns, utc_source, utc_uncertainty_ns FROM captures ";
constexpr const char* kCameraColumns =
    "SELECT capture_id, camera_id, download_state, file_name, sha256, size_bytes FROM "
    "capture_cameras ";

}  // namespace

SessionReader::SessionReader(fs::path path, std::unique_ptr<detail::Database> db,
                             std::int64_t version)
    : path_(std::move(path)), db_(std::move(db)), schema_version_(version) {}
SessionReader::~SessionReader() = default;
SessionReader::SessionReader(SessionReader&&) noexcept = default;
SessionReader& SessionReader::operator=(SessionReader&&) noexcept = default;

SessionReader SessionReader::open(const fs::path& session_dir) {
  const fs::path file = session_dir / "session.sqlite";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw Error({.file = file.string(), .expected = "the session's database"},
                "not a session: no session.sqlite");
  const bool open_elsewhere = fs::exists(file.string() + "-wal", ec);
  const auto queries = open_elsewhere ? std::array<const char*, 2>{"mode=ro", "immutable=1"}
                                      : std::array<const char*, 2>{"immutable=1", "mode=ro"};
  std::unique_ptr<detail::Database> db;
  std::string last_error;
  for (const char* query : queries) {
    try {
      db = std::make_unique<detail::Database>(file, std::string_view(query));
      db->exec("SELECT count(*) FROM sqlite_master");
      break;
    } catch (const Error& e) {
      db.reset();
      last_error = e.description();
    }
  }
  if (!db)
    throw Error({.file = file.string(),
                 .expected = "a readable SQLite session database",
                 .got = last_error},
                "cannot open the session");
  const std::int64_t application_id = db->pragma_integer("application_id");
  if (application_id != kSessionApplicationId)
    throw Error({.file = file.string(),
                 .field = "PRAGMA application_id",
                 .expected = "0x52567373 (RenderView session)",
                 .got = std::to_string(application_id)},
                "not a RenderView session database");
  const std::int64_t version = db->pragma_integer("user_version");
  if (version < 1 || version > kSessionSchemaVersion)
    throw Error({.file = file.string(),
                 .field = "PRAGMA user_version",
                 .expected = "1 to " + std::to_string(kSessionSchemaVersion),
                 .got = std::to_string(version)},
                "unsupported session schema version");
  return SessionReader(file, std::move(db), version);
}

std::optional<std::string> SessionReader::info(std::string_view key) const {
  auto s = db_->prepare("SELECT value FROM session_info WHERE key = ?1");
  s.bind(1, key);
  if (!s.step())
    return std::nullopt;
  return s.text(0);
}

std::vector<StoredCaptureRow> SessionReader::captures() const {
  auto s = db_->prepare(std::string(kCaptureColumns) + "ORDER BY id");
  return all_rows(s, capture_row);
}

std::optional<StoredCaptureRow> SessionReader::capture(std::int64_t id) const {
  auto s = db_->prepare(std::string(kCaptureColumns) + "WHERE id = ?1");
  s.bind(1, id);
  if (!s.step())
    return std::nullopt;
  return capture_row(s);
}

std::vector<StoredCameraRow> SessionReader::cameras() const {
  auto s = db_->prepare(std::string(kCameraColumns) + "ORDER BY capture_id, camera_id");
  return all_rows(s, camera_row);
}

std::vector<StoredCameraRow> SessionReader::cameras(std::int64_t capture_id) const {
  auto s = db_->prepare(std::string(kCameraColumns) + "WHERE capture_id = ?1 ORDER BY camera_id");
  s.bind(1, capture_id);
  return all_rows(s, camera_row);
}

std::optional<CaptureSensorsRow> SessionReader::capture_sensors(std::int64_t capture_id) const {
  if (schema_version_ < 2)
    throw Error({.file = path_.string(),
                 .field = "capture_sensors",
                 .expected = "a session of schema 2 (with the sensor history)",
                 .got = "schema " + std::to_string(schema_version_)},
                "the session has no sensor history");
  auto s = db_->prepare(
      "SELECT capture_utc_ns, utc_source, utc_uncertainty_ns, gnss_sample_id, gnss_age_ns, "
      "gnss_stale, "
      "met_age_ns, met_stale, met_values FROM capture_sensors WHERE capture_id = ?1");
  s.bind(1, capture_id);
  if (!s.step())
    return std::nullopt;
  return CaptureSensorsRow{.capture_utc_ns = s.integer(0),
                           .utc_source = s.text(1),
                           .utc_uncertainty_ns = s.optional_integer(2),
                           .gnss_sample_id = s.optional_integer(3),
                           .gnss_age_ns = s.integer(4),
                           .gnss_stale = s.integer(5) != 0,
                           .met_age_ns = s.optional_integer(6),
                           .met_stale = s.integer(7) != 0,
                           .met_values = s.optional_text(8).value_or("")};
}

std::optional<GnssPositionRow> SessionReader::gnss_position(std::int64_t sample_id) const {
  auto s = db_->prepare(
      "SELECT latitude_deg, longitude_deg, ellipsoidal_height_m, altitude_msl_m FROM gnss_samples "
      "WHERE id = ?1");
  s.bind(1, sample_id);
  if (!s.step())
    return std::nullopt;
  return GnssPositionRow{.latitude_deg = s.optional_real(0),
                         .longitude_deg = s.optional_real(1),
                         .ellipsoidal_height_m = s.optional_real(2),
                         .altitude_msl_m = s.optional_real(3)};
}

}  // namespace rv::firmware
