// Session: recovery after a crash, run by Session::open. See docs/formats/session-store.md,
// "Recovery". Every action is logged in events; nothing is dropped silently.
#include <spdlog/spdlog.h>

#include <fstream>
#include <system_error>

#include "file_hash.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/durable_file.hpp"
#include "rv/firmware/session.hpp"
#include "rv/firmware/sha256.hpp"
#include "sqlite_database.hpp"

namespace rv::firmware {
namespace {

bool is_capture_id(const std::string& name) {
  return !name.empty() && name.size() < 19 && name.front() != '0' &&
         name.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

void Session::recover() {
  RecoveryReport report;
  const auto captures_dir = dir_ / "captures";

  // 1. Temporary files a crash left behind: never part of a capture (DurableFile renames
  //    only complete, fsynced files), so they go.
  const auto remove_temporaries = [&](const std::filesystem::path& dir) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      const auto name = entry.path().filename().string();
      if (!DurableFile::is_temporary_name(name))
        continue;
      std::error_code removed;
      std::filesystem::remove_all(entry.path(), removed);
      log_event("temporary_file_removed",
                {{"path", std::filesystem::relative(entry.path(), dir_).string()},
                 {"removed", !removed}});
      report.removed_temporary_files.push_back(entry.path());
    }
  };
  remove_temporaries(dir_);
  if (!std::filesystem::is_directory(captures_dir)) {
    std::filesystem::create_directory(captures_dir);
    report.notes.push_back("captures/ was missing and has been created again");
    log_event("captures_directory_recreated", nlohmann::json::object());
  }
  remove_temporaries(captures_dir);
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(captures_dir, ec)) {
    const auto name = entry.path().filename().string();
    if (entry.is_directory() && is_capture_id(name)) {
      remove_temporaries(entry.path());
      auto row = db_->prepare("SELECT 1 FROM captures WHERE id = ?1");
      row.bind(1, static_cast<std::int64_t>(std::stoll(name)));
      if (row.step())
        continue;
    }
    if (DurableFile::is_temporary_name(name))
      continue;
    report.notes.push_back("captures/" + name + " belongs to no capture; kept");
    log_event("unexpected_entry", {{"path", "captures/" + name}});
  }
  if (!std::filesystem::is_regular_file(dir_ / "rig.toml")) {
    report.notes.push_back("rig.toml, the session's copy of the rig file, is missing");
    log_event("rig_copy_missing", nlohmann::json::object());
  }

  // 2. Pending captures: what a crash interrupted.
  std::vector<CaptureId> pending;
  {
    auto statement = db_->prepare("SELECT id FROM captures WHERE state = 'pending' ORDER BY id");
    while (statement.step())
      pending.push_back(statement.integer(0));
  }
  for (const CaptureId id : pending) {
    // The store cannot tell a crash from a run whose last writes it refused (a full disk):
    // the reason names both.
    const CaptureState state = settle_pending_capture(
        id,
        "left pending by an interrupted run (a crash, or a store that refused its last writes)");
    (state == CaptureState::complete ? report.completed : report.incomplete).push_back(id);
  }
  if (!report.completed.empty() || !report.incomplete.empty() ||
      !report.removed_temporary_files.empty() || !report.notes.empty()) {
    log_event("recovery", {{"completed", report.completed},
                           {"incomplete", report.incomplete},
                           {"temporary_files_removed", report.removed_temporary_files.size()},
                           {"notes", report.notes}});
    spdlog::warn(
        "session '{}': recovery completed {} and marked {} capture(s) incomplete, "
        "removed {} temporary file(s)",
        name_, report.completed.size(), report.incomplete.size(),
        report.removed_temporary_files.size());
  }
  recovery_ = std::move(report);
}

CaptureState Session::settle_pending_capture(CaptureId id, std::string_view why) {
  {
    auto row = db_->prepare("SELECT state FROM captures WHERE id = ?1");
    row.bind(1, id);
    if (!row.step())
      throw Error({.file = database_path().string(), .field = "capture", .got = std::to_string(id)},
                  "no such capture");
    if (row.text(0) != "pending")
      return parse_capture_state(row.text(0), "captures.state");
  }
  // A file renamed into place but not yet recorded is complete (it was fsynced before the
  // rename): keep it and record its hash. A camera still pending without it has failed.
  for (const auto& camera : read_pending_cameras(id)) {
    const auto path = capture_directory(id) / camera.second;
    const auto found = camera.second.empty() ? std::nullopt : detail::hash_file(path);
    detail::Transaction transaction(*db_);
    if (found) {
      db_->prepare(
             "UPDATE capture_cameras SET download_state = 'stored', sha256 = ?3, "
             "size_bytes = ?4 WHERE capture_id = ?1 AND camera_id = ?2")
          .bind(1, id)
          .bind(2, camera.first)
          .bind(3, found->sha256)
          .bind(4, static_cast<std::int64_t>(found->size_bytes))
          .run();
      log_event("file_recovered",
                {{"camera", camera.first},
                 {"file", camera.second},
                 {"sha256", found->sha256},
                 {"size_bytes", found->size_bytes}},
                id);
    } else {
      db_->prepare(
             "UPDATE capture_cameras SET download_state = 'failed', file_name = NULL "
             "WHERE capture_id = ?1 AND camera_id = ?2")
          .bind(1, id)
          .bind(2, camera.first)
          .run();
      log_event("file_failed",
                {{"camera", camera.first}, {"error", "interrupted before the file was kept"}}, id);
    }
    transaction.commit();
  }

  const auto problems = check_capture(id);
  if (problems.empty()) {
    // finish_capture wrote capture.json but the row was not marked (a crash, a refused write).
    std::ifstream in(capture_directory(id) / "capture.json");
    const auto json = nlohmann::json::parse(in);
    const auto& skew = json.at("skew_ms");
    detail::Transaction transaction(*db_);
    db_->prepare(
           "UPDATE captures SET state = 'complete', skew_ms = ?2, verdict = ?3, flags = ?4 "
           "WHERE id = ?1 AND state = 'pending'")
        .bind(1, id)
        .bind(2, skew.is_null() ? std::optional<double>() : skew.get<double>())
        .bind(3, to_string(parse_skew_verdict(json.at("verdict").get<std::string>(),
                                              "capture.json verdict")))
        .bind(4, json.at("flags").dump())
        .run();
    log_event("capture_recovered", {{"state", "complete"}, {"why", why}}, id);
    transaction.commit();
    return CaptureState::complete;
  }
  std::string reason = std::string(why) + ": ";
  for (std::size_t i = 0; i < problems.size(); ++i)
    reason += (i == 0 ? "" : "; ") + problems[i];
  set_incomplete(id, reason, {{"problems", problems}, {"by", "recovery"}});
  return CaptureState::incomplete;
}

std::vector<std::pair<std::string, std::string>> Session::read_pending_cameras(CaptureId id) const {
  auto statement = db_->prepare(
      "SELECT camera_id, coalesce(file_name, '') FROM capture_cameras "
      "WHERE capture_id = ?1 AND download_state = 'pending' ORDER BY camera_id");
  statement.bind(1, id);
  std::vector<std::pair<std::string, std::string>> cameras;
  while (statement.step())
    cameras.emplace_back(statement.text(0), statement.text(1));
  return cameras;
}

}  // namespace rv::firmware
