#pragma once
// The session store's one read-only reader (issue 23): what the host tools (rview ingest,
// rview bundle) read from a session's database, without changing it and without running
// recovery (pending captures are reported as such). The store owns session.sqlite's schema;
// no other library writes SQL against it. Format: docs/formats/session-store.md.
//
// The database is opened read-only: as SQLite "immutable=1" when no -wal file is beside it
// (a session rigd closed: no locks are taken and no -shm or -wal is created, so a card's
// session directory is left exactly as it was), else "mode=ro", which sees the newest
// transactions of a session rigd still has open; each falls back to the other.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rv::firmware {

namespace detail {
class Database;
}

struct StoredCaptureRow {  // captures
  std::int64_t id = 0;
  std::string state{};  // pending, complete, incomplete
  std::int64_t requested_utc_ns = 0;
  std::string utc_source{};
  std::optional<std::int64_t> utc_uncertainty_ns{};
};

struct StoredCameraRow {  // capture_cameras
  std::int64_t capture_id = 0;
  std::string camera_id{};
  std::string download_state{};  // pending, stored, failed, on_card, absent
  std::optional<std::string> file_name{};
  std::optional<std::string> sha256{};
  std::optional<std::int64_t> size_bytes{};
};

struct CaptureSensorsRow {  // capture_sensors (schema 2)
  std::int64_t capture_utc_ns = 0;
  std::string utc_source{};
  std::optional<std::int64_t> utc_uncertainty_ns{};
  std::optional<std::int64_t> gnss_sample_id{};
  std::int64_t gnss_age_ns = 0;
  bool gnss_stale = false;
  std::optional<std::int64_t> met_age_ns{};
  bool met_stale = false;
  std::string met_values{};  // JSON text, empty when no met sample was used
};

struct GnssPositionRow {  // gnss_samples
  std::optional<double> latitude_deg{}, longitude_deg{};
  std::optional<double> ellipsoidal_height_m{}, altitude_msl_m{};
};

class SessionReader {
 public:
  // Opens DIR/session.sqlite read-only and checks it is a RenderView session of a schema this
  // build reads (PRAGMA application_id, user_version 1 to kSessionSchemaVersion); rv::Error
  // naming the file otherwise.
  static SessionReader open(const std::filesystem::path& session_dir);
  ~SessionReader();
  SessionReader(SessionReader&&) noexcept;
  SessionReader& operator=(SessionReader&&) noexcept;

  const std::filesystem::path& database_path() const noexcept { return path_; }
  std::int64_t schema_version() const noexcept { return schema_version_; }

  // session_info's value for `key`, or nullopt.
  std::optional<std::string> info(std::string_view key) const;
  // Every capture, by id; one capture, or nullopt.
  std::vector<StoredCaptureRow> captures() const;
  std::optional<StoredCaptureRow> capture(std::int64_t id) const;
  // Every camera row, by capture id then camera id; one capture's.
  std::vector<StoredCameraRow> cameras() const;
  std::vector<StoredCameraRow> cameras(std::int64_t capture_id) const;
  // The sensors chosen for a capture; nullopt when the row is missing. rv::Error for a
  // schema-1 session, which has no sensor history.
  std::optional<CaptureSensorsRow> capture_sensors(std::int64_t capture_id) const;
  std::optional<GnssPositionRow> gnss_position(std::int64_t sample_id) const;

 private:
  SessionReader(std::filesystem::path path, std::unique_ptr<detail::Database> db,
                std::int64_t version);

  std::filesystem::path path_;
  std::unique_ptr<detail::Database> db_;
  std::int64_t schema_version_ = 0;
};

}  // namespace rv::firmware
