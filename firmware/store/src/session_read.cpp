// Session: reading captures back, capture.json, and checking a capture's files.
#include <cerrno>
#include <fstream>
#include <set>
#include <system_error>
#include <vector>

#include "file_hash.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/durable_file.hpp"
#include "rv/firmware/session.hpp"
#include "rv/firmware/sha256.hpp"
#include "sqlite_database.hpp"

namespace rv::firmware {
namespace {

constexpr int kCaptureJsonVersion = 1;

std::vector<CameraRecord> read_cameras(detail::Database& db, CaptureId id) {
  auto statement = db.prepare(
      "SELECT camera_id, release_ns, sync_ns, download_state, file_name, sha256, size_bytes "
      "FROM capture_cameras WHERE capture_id = ?1 ORDER BY camera_id");
  statement.bind(1, id);
  std::vector<CameraRecord> cameras;
  while (statement.step()) {
    CameraRecord camera;
    camera.camera_id = statement.text(0);
    camera.release_ns = statement.optional_integer(1);
    camera.sync_ns = statement.optional_integer(2);
    camera.download_state = parse_download_state(statement.text(3), "download_state");
    camera.file_name = statement.optional_text(4);
    camera.sha256 = statement.optional_text(5);
    if (const auto size = statement.optional_integer(6)) {
      camera.size_bytes = static_cast<std::uint64_t>(*size);
    }
    cameras.push_back(std::move(camera));
  }
  return cameras;
}

constexpr const char* kCaptureColumns =
    "SELECT id, state, requested_monotonic_ns, requested_utc_ns, utc_source, "
    "utc_uncertainty_ns, skew_ms, verdict, flags, incomplete_reason FROM captures ";

CaptureRecord read_capture_row(const detail::Statement& row) {
  CaptureRecord record;
  record.id = row.integer(0);
  record.state = parse_capture_state(row.text(1), "state");
  record.requested.monotonic_ns = row.integer(2);
  record.requested.utc_ns = row.integer(3);
  record.requested.utc_source = parse_utc_source(row.text(4), "utc_source");
  record.requested.utc_uncertainty_ns = row.optional_integer(5);
  record.skew_ms = row.optional_real(6);
  if (const auto verdict = row.optional_text(7)) {
    record.verdict = parse_skew_verdict(*verdict, "verdict");
  }
  record.flags = nlohmann::json::parse(row.text(8)).get<std::vector<std::string>>();
  record.incomplete_reason = row.optional_text(9);
  return record;
}

nlohmann::json optional_json(const auto& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

}  // namespace

CaptureRecord Session::capture(CaptureId id) const {
  auto statement = db_->prepare(std::string(kCaptureColumns) + "WHERE id = ?1");
  statement.bind(1, id);
  if (!statement.step()) {
    throw Error({.file = database_path().string()}, "no capture " + std::to_string(id));
  }
  CaptureRecord record = read_capture_row(statement);
  record.cameras = read_cameras(*db_, id);
  return record;
}

std::vector<CaptureRecord> Session::captures() const {
  auto statement = db_->prepare(std::string(kCaptureColumns) + "ORDER BY id");
  std::vector<CaptureRecord> records;
  while (statement.step())
    records.push_back(read_capture_row(statement));
  for (auto& record : records)
    record.cameras = read_cameras(*db_, record.id);
  return records;
}

nlohmann::json Session::capture_json(const CaptureRecord& record) const {
  nlohmann::json cameras = nlohmann::json::array();
  for (const auto& camera : record.cameras) {
    cameras.push_back({{"camera", camera.camera_id},
                       {"release_ns", optional_json(camera.release_ns)},
                       {"sync_ns", optional_json(camera.sync_ns)},
                       {"download_state", to_string(camera.download_state)},
                       {"file", optional_json(camera.file_name)},
                       {"sha256", optional_json(camera.sha256)},
                       {"size_bytes", optional_json(camera.size_bytes)}});
  }
  return {{"format", "rv-capture"},
          {"format_version", kCaptureJsonVersion},
          {"session", name_},
          {"capture_id", record.id},
          {"requested",
           {{"monotonic_ns", record.requested.monotonic_ns},
            {"utc_ns", record.requested.utc_ns},
            {"utc_source", to_string(record.requested.utc_source)},
            {"utc_uncertainty_ns", optional_json(record.requested.utc_uncertainty_ns)}}},
          {"skew_ms", optional_json(record.skew_ms)},
          {"verdict",
           record.verdict ? nlohmann::json(to_string(*record.verdict)) : nlohmann::json(nullptr)},
          {"flags", record.flags},
          {"cameras", cameras}};
}

DatabaseSettings Session::database_settings() const {
  return DatabaseSettings{.journal_mode = db_->pragma_text("journal_mode"),
                          .synchronous = db_->pragma_integer("synchronous"),
                          .foreign_keys = db_->pragma_integer("foreign_keys") != 0,
                          .schema_version = db_->pragma_integer("user_version"),
                          .application_id = db_->pragma_integer("application_id")};
}

std::optional<std::string> Session::last_event_kind() const {
  auto statement = db_->prepare("SELECT kind FROM events ORDER BY id DESC LIMIT 1");
  if (!statement.step())
    return std::nullopt;
  return statement.text(0);
}

std::optional<nlohmann::json> Session::latest_event_details(std::string_view kind) const {
  auto statement =
      db_->prepare("SELECT details FROM events WHERE kind = ?1 ORDER BY id DESC LIMIT 1");
  statement.bind(1, kind);
  if (!statement.step())
    return std::nullopt;
  return nlohmann::json::parse(statement.text(0), nullptr, /*allow_exceptions=*/false);
}

std::vector<std::string> Session::check_capture(CaptureId id) const {
  const CaptureRecord record = capture(id);
  const auto dir = capture_directory(id);
  std::vector<std::string> problems;
  if (!std::filesystem::is_directory(dir)) {
    problems.push_back("capture directory '" + dir.string() + "' is missing");
    return problems;
  }
  std::set<std::string> expected_files = {"capture.json"};
  for (const auto& camera : record.cameras) {
    const std::string who = "camera '" + camera.camera_id + "'";
    if (camera.download_state == DownloadState::pending ||
        camera.download_state == DownloadState::failed) {
      problems.push_back(who + ": image not stored (" +
                         std::string(to_string(camera.download_state)) + ")");
      continue;
    }
    if (camera.download_state != DownloadState::stored)
      continue;
    expected_files.insert(*camera.file_name);
    const auto found = detail::hash_file(dir / *camera.file_name);
    if (!found) {
      problems.push_back(who + ": file '" + *camera.file_name + "' is missing or unreadable");
    } else if (found->size_bytes != camera.size_bytes) {
      problems.push_back(who + ": file '" + *camera.file_name + "' has " +
                         std::to_string(found->size_bytes) + " bytes, recorded " +
                         std::to_string(*camera.size_bytes));
    } else if (found->sha256 != camera.sha256) {
      problems.push_back(who + ": file '" + *camera.file_name + "' has SHA-256 " + found->sha256 +
                         ", recorded " + *camera.sha256);
    }
  }
  // capture.json must describe the same files (it was written after all of them).
  std::ifstream in(dir / "capture.json");
  if (!in) {
    problems.push_back("capture.json is missing");
  } else {
    const auto json = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (json.is_discarded() || !json.is_object()) {
      problems.push_back("capture.json is not valid JSON");
    } else if (json.value("capture_id", CaptureId{-1}) != id) {
      problems.push_back("capture.json names another capture");
    } else if (json.value("cameras", nlohmann::json()) != capture_json(record)["cameras"]) {
      problems.push_back("capture.json lists other cameras or files than the database");
    }
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (expected_files.count(name) == 0)
      problems.push_back("unexpected file '" + name + "'");
  }
  return problems;
}

}  // namespace rv::firmware
