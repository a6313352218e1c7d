// Session: the capture life cycle (begin, cameras, files, finish, incomplete).
#include <cerrno>
#include <fstream>
#include <system_error>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/firmware/durable_file.hpp"
#include "rv/firmware/session.hpp"
#include "sqlite_database.hpp"

namespace rv::firmware {
namespace {

void check_camera_id(std::string_view camera_id) {
  bool ok = !camera_id.empty() && camera_id.size() <= 64 && camera_id.front() != '-';
  for (const char c : camera_id) {
    ok = ok && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-');
  }
  if (!ok) {
    throw Error({.field = "camera",
                 .expected = "a rig camera name (a-z 0-9 _ -)",
                 .got = "'" + std::string(camera_id) + "'"},
                "invalid camera name for the session store");
  }
}

void check_file_name(std::string_view name) {
  bool ok = !name.empty() && name.size() <= 128 && name.front() != '.';
  for (const char c : name)
    ok = ok && c != '/' && c != '\0';
  if (!ok) {
    throw Error({.field = "file name",
                 .expected = "1 to 128 characters without '/', not starting with '.'",
                 .got = "'" + std::string(name) + "'"},
                "invalid image file name for the session store");
  }
}

}  // namespace

void Session::require_pending(CaptureId id, std::string_view action) const {
  auto statement = db_->prepare("SELECT state FROM captures WHERE id = ?1");
  statement.bind(1, id);
  if (!statement.step()) {
    throw Error({.file = database_path().string()},
                "cannot " + std::string(action) + ": no capture " + std::to_string(id));
  }
  const std::string state = statement.text(0);
  if (state != "pending") {
    throw Error({.file = database_path().string()}, "cannot " + std::string(action) + ": capture " +
                                                        std::to_string(id) + " is " + state +
                                                        ", not pending");
  }
}

void Session::require_not_stored(CaptureId id, std::string_view camera_id) const {
  auto existing = db_->prepare(
      "SELECT download_state FROM capture_cameras WHERE capture_id = ?1 AND camera_id = ?2");
  existing.bind(1, id).bind(2, camera_id);
  if (existing.step() && existing.text(0) == "stored") {
    throw Error("camera '" + std::string(camera_id) + "' of capture " + std::to_string(id) +
                " already has a stored file");
  }
}

CaptureId Session::begin_capture(const CaptureRequest& request) {
  const StoreTime& t = request.requested;
  db_->prepare(
         "INSERT INTO captures (requested_monotonic_ns, requested_utc_ns, utc_source, "
         "utc_uncertainty_ns) VALUES (?1, ?2, ?3, ?4)")
      .bind(1, t.monotonic_ns)
      .bind(2, t.utc_ns)
      .bind(3, to_string(t.utc_source))
      .bind(4, t.utc_uncertainty_ns)
      .run();
  const CaptureId id = db_->last_insert_rowid();
  // The row is committed before the directory exists: a crash in between leaves a pending
  // capture without a directory, which recovery marks incomplete.
  const auto dir = capture_directory(id);
  int rc = fs_->make_directory(dir);
  if (rc == 0)
    rc = fs_->fsync_directory(dir.parent_path());
  if (rc != 0) {
    const std::string reason = "cannot create capture directory '" + dir.string() +
                               "': " + std::error_code(-rc, std::generic_category()).message();
    try {
      set_incomplete(id, reason, nlohmann::json::object());
    } catch (const std::exception& refused) {
      throw CaptureBeginFailure(id, true,
                                reason + "; marking it incomplete failed too: " + refused.what());
    }
    throw CaptureBeginFailure(id, false, reason);
  }
  return id;
}

void Session::record_camera(CaptureId id, const CameraFire& fire) {
  check_camera_id(fire.camera_id);
  require_pending(id, "record camera '" + fire.camera_id + "'");
  db_->prepare(
         "INSERT INTO capture_cameras (capture_id, camera_id, release_ns, sync_ns) "
         "VALUES (?1, ?2, ?3, ?4) ON CONFLICT (capture_id, camera_id) DO UPDATE SET "
         "release_ns = coalesce(excluded.release_ns, release_ns), "
         "sync_ns = coalesce(excluded.sync_ns, sync_ns)")
      .bind(1, id)
      .bind(2, fire.camera_id)
      .bind(3, fire.release_ns)
      .bind(4, fire.sync_ns)
      .run();
}

void Session::set_download_state(CaptureId id, std::string_view camera_id, DownloadState state) {
  check_camera_id(camera_id);
  if (state != DownloadState::on_card && state != DownloadState::absent &&
      state != DownloadState::failed) {
    throw Error({.field = "download state",
                 .expected = "on_card, absent or failed",
                 .got = std::string(to_string(state))},
                "set_download_state cannot set this state");
  }
  require_pending(id, "set the download state of camera '" + std::string(camera_id) + "'");
  require_not_stored(id, camera_id);
  db_->prepare(
         "INSERT INTO capture_cameras (capture_id, camera_id, download_state) "
         "VALUES (?1, ?2, ?3) ON CONFLICT (capture_id, camera_id) DO UPDATE SET "
         "download_state = excluded.download_state, file_name = NULL")
      .bind(1, id)
      .bind(2, camera_id)
      .bind(3, to_string(state))
      .run();
}

StoredFile Session::store_file(CaptureId id, std::string_view camera_id, std::string_view file_name,
                               const std::function<void(DurableFile&)>& write_contents) {
  check_camera_id(camera_id);
  check_file_name(file_name);
  require_pending(id, "add a file for camera '" + std::string(camera_id) + "'");
  require_not_stored(id, camera_id);
  const std::string stored_name = std::string(camera_id) + "-" + std::string(file_name);
  // The row names the file before it exists, so that recovery can find a file that a crash
  // left renamed but not yet recorded.
  db_->prepare(
         "INSERT INTO capture_cameras (capture_id, camera_id, download_state, file_name) "
         "VALUES (?1, ?2, 'pending', ?3) ON CONFLICT (capture_id, camera_id) DO UPDATE SET "
         "download_state = 'pending', file_name = excluded.file_name, sha256 = NULL, "
         "size_bytes = NULL")
      .bind(1, id)
      .bind(2, camera_id)
      .bind(3, stored_name)
      .run();

  const auto destination = capture_directory(id) / stored_name;
  bool renamed = false;
  try {
    DurableFile file(*fs_, destination);
    write_contents(file);
    try {
      file.commit();
    } catch (...) {
      renamed = file.renamed();
      throw;
    }
    renamed = true;
    StoredFile stored{
        .file_name = stored_name, .sha256 = to_hex(file.digest()), .size_bytes = file.size_bytes()};
    db_->prepare(
           "UPDATE capture_cameras SET download_state = 'stored', sha256 = ?3, size_bytes = ?4 "
           "WHERE capture_id = ?1 AND camera_id = ?2")
        .bind(1, id)
        .bind(2, camera_id)
        .bind(3, stored.sha256)
        .bind(4, static_cast<std::int64_t>(stored.size_bytes))
        .run();
    return stored;
  } catch (const std::exception& error) {
    if (renamed) {  // never leave an unrecorded file under its final name
      std::error_code ignored;
      std::filesystem::remove(destination, ignored);
    }
    try {
      mark_camera_failed(id, camera_id, error.what());
    } catch (const std::exception&) {
      // The database failed too: the row stays pending and recovery marks it.
    }
    throw;
  }
}

StoredFile Session::add_file(CaptureId id, std::string_view camera_id, std::string_view file_name,
                             std::string_view bytes) {
  return store_file(id, camera_id, file_name, [&](DurableFile& file) { file.write(bytes); });
}

StoredFile Session::add_file_from(CaptureId id, std::string_view camera_id,
                                  const std::filesystem::path& source) {
  std::ifstream in(source, std::ios::binary);
  if (!in)
    rv::throw_system_error(errno, "cannot open image '" + source.string() + "'");
  return store_file(id, camera_id, source.filename().string(), [&](DurableFile& file) {
    std::vector<char> chunk(1 << 20);
    while (in) {
      in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
      const auto n = static_cast<std::size_t>(in.gcount());
      if (n > 0)
        file.write(std::string_view(chunk.data(), n));
    }
    if (in.bad())
      rv::throw_system_error(errno, "cannot read image '" + source.string() + "'");
  });
}

void Session::mark_camera_failed(CaptureId id, std::string_view camera_id,
                                 const std::string& error) {
  detail::Transaction transaction(*db_);
  db_->prepare(
         "UPDATE capture_cameras SET download_state = 'failed', sha256 = NULL, "
         "size_bytes = NULL WHERE capture_id = ?1 AND camera_id = ?2")
      .bind(1, id)
      .bind(2, camera_id)
      .run();
  log_event("file_failed", {{"camera", camera_id}, {"error", error}}, id);
  transaction.commit();
}

void Session::set_incomplete(CaptureId id, const std::string& reason, nlohmann::json details) {
  detail::Transaction transaction(*db_);
  db_->prepare(
         "UPDATE captures SET state = 'incomplete', incomplete_reason = ?2 "
         "WHERE id = ?1 AND state = 'pending'")
      .bind(1, id)
      .bind(2, reason)
      .run();
  // Nothing of an incomplete capture stays pending.
  db_->prepare(
         "UPDATE capture_cameras SET download_state = 'failed' "
         "WHERE capture_id = ?1 AND download_state = 'pending'")
      .bind(1, id)
      .run();
  details["reason"] = reason;
  log_event("capture_incomplete", details, id);
  transaction.commit();
}

void Session::mark_incomplete(CaptureId id, std::string_view reason) {
  require_pending(id, "mark capture incomplete");
  set_incomplete(id, std::string(reason), nlohmann::json::object());
}

CaptureState Session::finish_capture(CaptureId id, const CaptureOutcome& outcome) {
  require_pending(id, "finish capture");
  CaptureRecord record = capture(id);
  std::string unfinished, absent;
  for (const auto& camera : record.cameras) {
    if (camera.download_state == DownloadState::pending ||
        camera.download_state == DownloadState::failed) {
      unfinished += (unfinished.empty() ? "" : ", ") + camera.camera_id + " (" +
                    std::string(to_string(camera.download_state)) + ")";
    } else if (camera.download_state == DownloadState::absent) {
      absent += (absent.empty() ? "" : ", ") + camera.camera_id;
    }
  }
  // The outcome's skew, verdict and flags stay with the capture whether it completes or not:
  // for an incomplete one they say what went wrong.
  db_->prepare(
         "UPDATE captures SET skew_ms = ?2, verdict = ?3, flags = ?4 "
         "WHERE id = ?1 AND state = 'pending'")
      .bind(1, id)
      .bind(2, outcome.skew_ms)
      .bind(3, to_string(outcome.verdict))
      .bind(4, nlohmann::json(outcome.flags).dump())
      .run();
  if (!unfinished.empty()) {
    // Every camera without an image is named: an absent one too (issue 22: with one camera
    // failed and another that never fired, only the failed one was).
    set_incomplete(
        id,
        "image not stored for camera " + unfinished +
            (absent.empty() ? ""
                            : "; no image from camera " + absent + " (absent: it did not fire)"),
        nlohmann::json::object());
    return CaptureState::incomplete;
  }
  record.skew_ms = outcome.skew_ms;
  record.verdict = outcome.verdict;
  record.flags = outcome.flags;
  const auto json_path = capture_directory(id) / "capture.json";
  try {
    write_file_durably(*fs_, json_path, capture_json(record).dump(2) + "\n");
  } catch (const std::exception& error) {
    // If only the directory fsync failed, capture.json has its name already: an incomplete
    // capture must not carry one.
    std::error_code ignored;
    std::filesystem::remove(json_path, ignored);
    try {
      set_incomplete(id, std::string("cannot write capture.json: ") + error.what(),
                     nlohmann::json::object());
    } catch (const std::exception&) {
      // The database failed too: the capture stays pending and recovery decides.
    }
    throw;
  }
  detail::Transaction transaction(*db_);
  db_->prepare("UPDATE captures SET state = 'complete' WHERE id = ?1 AND state = 'pending'")
      .bind(1, id)
      .run();
  log_event("capture_complete", nlohmann::json::object(), id);
  transaction.commit();
  return CaptureState::complete;
}

}  // namespace rv::firmware
