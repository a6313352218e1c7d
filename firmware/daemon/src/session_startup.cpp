#include "rv/firmware/session_startup.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <system_error>
#include <utility>

#include "rv/core/error.hpp"

namespace rv::firmware {

namespace {

std::string errno_text(int error) {
  return std::error_code(error, std::generic_category()).message();
}

// When the session last changed on disk: its database or, in WAL mode, the WAL beside it.
std::filesystem::file_time_type last_write(const std::filesystem::path& dir) {
  std::error_code ignored;
  auto newest = std::filesystem::last_write_time(dir / "session.sqlite", ignored);
  const auto wal = std::filesystem::last_write_time(dir / "session.sqlite-wal", ignored);
  if (!ignored && wal > newest)
    newest = wal;
  return newest;
}

nlohmann::json ids_json(const std::vector<CaptureId>& ids) {
  return nlohmann::json(ids);
}

}  // namespace

SessionRootLock::SessionRootLock(const std::filesystem::path& root) : path_(root / ".rigd.lock") {
  std::error_code error;
  std::filesystem::create_directories(root, error);
  if (error)
    throw Error({.file = root.string()}, "cannot create the session store: " + error.message());
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0640);
  if (fd_ < 0)
    throw Error({.file = path_.string()}, "cannot open the lock file: " + errno_text(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int flock_error = errno;
    ::close(fd_);
    fd_ = -1;
    if (flock_error == EWOULDBLOCK)
      throw Error({.file = path_.string()},
                  "another rigd is using this session store (its lock is held); stop it first");
    throw Error({.file = path_.string()},
                "cannot lock the session store: " + errno_text(flock_error));
  }
}

SessionRootLock::~SessionRootLock() {
  if (fd_ >= 0)
    ::close(fd_);  // closing the descriptor releases the flock
}

std::string current_boot_id() {
  std::ifstream in("/proc/sys/kernel/random/boot_id");
  std::string id;
  std::getline(in, id);
  return id;
}

bool is_clean_close(const std::string& event_kind) noexcept {
  return event_kind == "daemon_stopped" || event_kind == "session_closed";
}

SessionStartup start_session(const std::filesystem::path& root,
                             const std::filesystem::path& rig_config_path,
                             const std::string& default_name, const SessionChoice& choice,
                             const SessionOptions& options) {
  SessionStartup startup;
  std::filesystem::create_directories(root);

  // The requested session, if it exists, is opened (recovery runs) and resumed as it is.
  if (!choice.requested_name.empty() && std::filesystem::exists(root / choice.requested_name)) {
    auto session = std::make_unique<Session>(Session::open(root / choice.requested_name, options));
    const auto kind = session->last_event_kind();
    if (!kind || !is_clean_close(*kind))
      startup.interrupted.push_back({session->name(), session->recovery(), true});
    startup.session = std::move(session);
    startup.resumed = true;
    return startup;
  }

  // Every interrupted session under the root, newest first.
  struct Found {
    std::filesystem::path dir;
    std::filesystem::file_time_type written;
  };
  std::vector<Found> candidates;
  for (const auto& entry : std::filesystem::directory_iterator(root)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && name.starts_with(".tmp-")) {
      // A session that a crash stopped while Session::create built it: it was never renamed
      // into place, so nothing in it was ever acknowledged. Removed, and reported.
      std::error_code error;
      std::filesystem::remove_all(entry.path(), error);
      startup.removed_temporaries.push_back(
          entry.path().string() + (error ? " (cannot remove: " + error.message() + ")" : ""));
      continue;
    }
    if (name.empty() || name.front() == '.' || !entry.is_directory())
      continue;
    if (!std::filesystem::is_regular_file(entry.path() / "session.sqlite"))
      continue;
    candidates.push_back({entry.path(), last_write(entry.path())});
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Found& a, const Found& b) { return a.written > b.written; });

  for (const auto& candidate : candidates) {
    std::optional<Session> session;
    try {
      session.emplace(Session::open(candidate.dir, options));
    } catch (const std::exception& error) {
      startup.unreadable.push_back(candidate.dir.string() + ": " + error.what());
      continue;
    }
    const auto kind = session->last_event_kind();
    if (kind && is_clean_close(*kind))
      continue;
    const RecoveryReport& report = session->recovery();
    const auto started = session->latest_event_details("daemon_started");
    // No daemon_started at all: the rigd that created it died before recording anything, so
    // the session holds no time stamps and can be resumed whatever the boot.
    const bool same_boot = !started || (!choice.boot_id.empty() && started->is_object() &&
                                        started->value("boot_id", std::string()) == choice.boot_id);
    if (choice.resume_interrupted && same_boot && !startup.session) {
      startup.interrupted.push_back({session->name(), report, true});
      startup.session = std::make_unique<Session>(std::move(*session));
      startup.resumed = true;
      continue;
    }
    session->log_event("session_closed",
                       {{"reason", same_boot ? "interrupted run, recovered by a later rigd"
                                             : "interrupted run in an earlier boot (power cut?), "
                                               "recovered by a later rigd"},
                        {"completed", ids_json(report.completed)},
                        {"incomplete", ids_json(report.incomplete)}});
    startup.interrupted.push_back({session->name(), report, false});
  }
  if (startup.session)
    return startup;

  const std::string base = choice.requested_name.empty() ? default_name : choice.requested_name;
  std::string name = base;
  for (int n = 2; std::filesystem::exists(root / name); ++n)
    name = base + "-" + std::to_string(n);
  startup.session =
      std::make_unique<Session>(Session::create(root, rig_config_path, name, options));
  return startup;
}

}  // namespace rv::firmware
