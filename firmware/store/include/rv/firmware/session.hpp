#pragma once
// A session of the rig on disk: ROOT/NAME/ holds session.sqlite (SQLite, WAL,
// synchronous=FULL), captures/<id>/ with each capture's images and capture.json, and
// rig.toml, a copy of the rig file it ran with. docs/formats/session-store.md is the format.
//
// The capture life cycle, and what the daemon may tell the technician when:
//   id = begin_capture(request)        a pending row, committed
//   record_camera(id, fire)            per camera: release and sync stamps
//   add_file(id, camera, name, bytes)  the image, durable under captures/<id>/, with SHA-256
//   finish_capture(id, outcome)        capture.json durable, then the row complete in one
//                                      transaction; only now may the capture be acknowledged
// Opening a session runs recovery (see recovery()): a pending capture whose files and
// capture.json are all present with matching hashes becomes complete, any other becomes
// incomplete with the reason in events, and temporary files left by a crash are removed and
// logged. Nothing is dropped silently.
//
// A Session is used from one thread (the daemon's event loop).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/firmware/capture_record.hpp"
#include "rv/firmware/file_system.hpp"
#include "rv/firmware/sensor_history.hpp"

namespace rv::firmware {

namespace detail {
class Database;
}
class DurableFile;

// begin_capture's failure after its row was committed: the capture exists.
class CaptureBeginFailure : public rv::Error {
 public:
  CaptureBeginFailure(CaptureId id, bool left_pending, const std::string& message)
      : rv::Error(message), id_(id), left_pending_(left_pending) {}
  CaptureId id() const noexcept { return id_; }
  bool left_pending() const noexcept { return left_pending_; }

 private:
  CaptureId id_;
  bool left_pending_;
};

struct SessionOptions {
  FileSystem* file_system = nullptr;   // null: real_file_system()
  std::function<StoreTime()> clock{};  // stamps events; null: system clocks, free-running UTC
  // can_store() keeps this much free beyond the capture, for SQLite's WAL and the logs.
  std::uint64_t free_space_margin_bytes = 64ULL << 20;
};

// What recovery found when the session was opened.
struct RecoveryReport {
  std::vector<CaptureId> completed{};   // pending captures found durable: now complete
  std::vector<CaptureId> incomplete{};  // pending captures that were not: now incomplete
  std::vector<std::filesystem::path> removed_temporary_files{};
  std::vector<std::string> notes{};  // anything else logged (unexpected files, ...)
};

// The outcome of a free-space check.
struct SpaceCheck {
  bool fits = false;
  std::uint64_t available_bytes = 0;
  std::uint64_t needed_bytes = 0;  // the capture plus the margin
  std::string message{};           // one sentence, e.g. for rigctl status
};

// The store connection's settings as SQLite reports them (for rigctl status and tests).
struct DatabaseSettings {
  std::string journal_mode{};    // "wal"
  std::int64_t synchronous = 0;  // 2 = FULL
  bool foreign_keys = false;
  std::int64_t schema_version = 0;  // PRAGMA user_version
  std::int64_t application_id = 0;
};

class Session {
 public:
  // Makes ROOT/NAME/ (it must not exist) with the database, captures/ and rig.toml (a copy
  // of `rig_config_path`), built under a temporary name and renamed into place, then opens
  // it. NAME: 1 to 100 characters of A-Z a-z 0-9 . _ -, not starting with '.' or '-'.
  static Session create(const std::filesystem::path& root_dir,
                        const std::filesystem::path& rig_config_path, std::string_view session_name,
                        SessionOptions options = {});
  // Opens an existing session directory and runs recovery.
  static Session open(const std::filesystem::path& session_dir, SessionOptions options = {});

  ~Session();
  Session(Session&&) noexcept;
  Session& operator=(Session&&) = delete;
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  const std::filesystem::path& directory() const noexcept { return dir_; }
  std::filesystem::path database_path() const { return dir_ / "session.sqlite"; }
  std::filesystem::path capture_directory(CaptureId id) const;
  const std::string& name() const noexcept { return name_; }
  const RecoveryReport& recovery() const noexcept { return recovery_; }

  // --- the capture life cycle ---------------------------------------------------------
  // Commits a pending capture row, then makes its directory. If that fails the capture is
  // marked incomplete and CaptureBeginFailure thrown, naming it (left_pending() when the
  // store refused that mark too: a full disk; settle_pending_capture settles it later).
  CaptureId begin_capture(const CaptureRequest& request);
  // Inserts or updates the camera's row (release and sync stamps; absent values kept).
  void record_camera(CaptureId id, const CameraFire& fire);
  // Keeps `bytes` as captures/<id>/<camera>-<file_name> durably and records hash and size.
  // On failure the camera's row is marked failed, the error logged in events, no file is
  // left under the final name, and rv::Error is thrown; the capture stays pending (finish
  // it or mark it incomplete). A camera has at most one stored file per capture.
  StoredFile add_file(CaptureId id, std::string_view camera_id, std::string_view file_name,
                      std::string_view bytes);
  // The same, copying from `source` (e.g. a download) under its own file name.
  StoredFile add_file_from(CaptureId id, std::string_view camera_id,
                           const std::filesystem::path& source);
  // A camera whose image is left on its card (on_card), that did not fire (absent), or whose
  // download failed before any file was written (failed: it vanished mid-capture).
  void set_download_state(CaptureId id, std::string_view camera_id, DownloadState state);
  // Writes captures/<id>/capture.json durably, then marks the capture complete in one
  // transaction and returns complete. If a camera's file failed or is still pending, the
  // capture is marked incomplete instead (and that is returned), keeping the outcome's skew,
  // verdict and flags. Throws rv::Error if a step
  // fails; the capture is then left pending or incomplete, never complete.
  CaptureState finish_capture(CaptureId id, const CaptureOutcome& outcome);
  // Gives up on a pending capture, recording why (in the row and in events).
  void mark_incomplete(CaptureId id, std::string_view reason);
  // Settles a capture still pending as recovery does (a file renamed into place is kept, a
  // camera without one has failed; complete when check_capture finds nothing wrong, else
  // incomplete with `why` and the problems): for a capture whose record the store refused to
  // finish at the time (a full disk), once it takes writes again. Returns the state it has
  // now; a capture not pending is left as it is. Throws what the store throws.
  CaptureState settle_pending_capture(CaptureId id, std::string_view why);
  // Appends an event; `details` must be a JSON object.
  void log_event(std::string_view kind, const nlohmann::json& details,
                 std::optional<CaptureId> capture = std::nullopt);

  // --- reading back ---------------------------------------------------------------------
  CaptureRecord capture(CaptureId id) const;  // throws rv::Error if there is no such capture
  std::vector<CaptureRecord> captures() const;
  // Checks a capture's files against the database and its capture.json: each problem as a
  // sentence (empty: everything present and matching).
  std::vector<std::string> check_capture(CaptureId id) const;
  DatabaseSettings database_settings() const;
  // The kind of the newest event ("daemon_stopped", ...); nullopt when there is none. rigd
  // uses it to tell a session that was closed from one a crash interrupted.
  std::optional<std::string> last_event_kind() const;
  // The details of the newest event of `kind`; nullopt when there is none.
  std::optional<nlohmann::json> latest_event_details(std::string_view kind) const;

  // --- sensor history (schema version 2; session_sensors.cpp) ---------------------------
  // Each record_* call is one transaction: when it returns, the whole batch is durable; if it
  // throws rv::Error, none of it was stored. Samples are kept as given (absent stays absent).
  void record_gnss(const std::vector<sensors::GnssFix>& fixes);
  void record_met(const std::vector<sensors::MetSample>& samples);
  void record_time_offsets(const std::vector<sensors::PpsSample>& samples);
  // Opens a gap of `sensor` at start_ns and returns its id; if one is open already, that one
  // is kept and its id returned. close_gap ends the open gap at end_ns (false: none open).
  std::int64_t open_gap(HistorySensor sensor, std::int64_t start_ns, std::string_view reason);
  bool close_gap(HistorySensor sensor, std::int64_t end_ns);
  // A gap already over, [start_ns, end_ns] (history that was received but could not be kept:
  // issue 22's disk full), beside any open one. Returns its id.
  std::int64_t record_gap(HistorySensor sensor, std::int64_t start_ns, std::int64_t end_ns,
                          std::string_view reason);
  // The samples chosen for a capture at `capture_monotonic_ns` (see sensor_history.hpp).
  SensorAtCapture sensors_at(std::int64_t capture_monotonic_ns,
                             const SensorLimits& limits = {}) const;
  // Records (or replaces) what sensors_at chose for a capture and its UTC stamp, in one
  // transaction. Throws rv::Error if time.monotonic_ns is not at.capture_monotonic_ns.
  void record_capture_sensors(CaptureId id, const SensorAtCapture& at, const CaptureTime& time);
  std::optional<CaptureSensorsRecord> capture_sensors(CaptureId id) const;
  // The whole history, ordered by monotonic_ns (then by insertion).
  std::vector<sensors::GnssFix> gnss_history() const;
  std::vector<sensors::MetSample> met_history() const;
  std::vector<sensors::PpsSample> time_offset_history() const;
  std::vector<SensorGap> gaps() const;
  // --- end of sensor history -------------------------------------------------------------

  // --- free space -----------------------------------------------------------------------
  SpaceCheck check_space(std::uint64_t bytes_needed);
  // True if `bytes_needed` plus the margin fits; logs check_space's message when not.
  bool can_store(std::uint64_t bytes_needed);

 private:
  Session(std::filesystem::path dir, SessionOptions options);
  void recover();  // session_recovery.cpp
  // (camera, file name or "") of each camera row still pending.
  std::vector<std::pair<std::string, std::string>> read_pending_cameras(CaptureId id) const;
  StoreTime now() const;
  StoredFile store_file(CaptureId id, std::string_view camera_id, std::string_view file_name,
                        const std::function<void(DurableFile&)>& write_contents);
  void require_pending(CaptureId id, std::string_view action) const;
  // rv::Error when the camera already has a stored file in this capture (one per camera).
  void require_not_stored(CaptureId id, std::string_view camera_id) const;
  void mark_camera_failed(CaptureId id, std::string_view camera_id, const std::string& error);
  void set_incomplete(CaptureId id, const std::string& reason, nlohmann::json details);
  nlohmann::json capture_json(const CaptureRecord& record) const;

  std::filesystem::path dir_;
  std::string name_;
  FileSystem* fs_;
  std::function<StoreTime()> clock_;
  std::uint64_t margin_bytes_;
  std::unique_ptr<detail::Database> db_;
  RecoveryReport recovery_;
};

}  // namespace rv::firmware
