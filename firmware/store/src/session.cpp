// Session: creating and opening a session directory, events, the clock and free space.
// The capture life cycle is in session_capture.cpp, reading back in session_read.cpp and
// recovery in session_recovery.cpp.
#include "rv/firmware/session.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>
#include <fstream>
#include <sstream>
#include <system_error>

#include "rv/core/error.hpp"
#include "rv/firmware/durable_file.hpp"
#include "rv/firmware/session_schema.hpp"
#include "rv/firmware/sha256.hpp"
#include "session_schema.hpp"
#include "sqlite_database.hpp"

namespace rv::firmware {
namespace {

void check_session_name(std::string_view name) {
  const auto allowed = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  };
  bool ok = !name.empty() && name.size() <= 100 && name.front() != '.' && name.front() != '-';
  for (const char c : name)
    ok = ok && allowed(c);
  if (!ok) {
    throw Error({.field = "session name",
                 .expected = "1 to 100 characters of A-Z a-z 0-9 . _ -, not starting with . or -",
                 .got = "'" + std::string(name) + "'"},
                "invalid session name");
  }
}

std::string read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    rv::throw_system_error(errno, "cannot open rig file '" + path.string() + "'");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad())
    rv::throw_system_error(errno, "cannot read rig file '" + path.string() + "'");
  return std::move(bytes).str();
}

void check_fs(int rc, const std::string& what) {
  if (rc < 0)
    rv::throw_system_error(-rc, what);
}

std::int64_t clock_ns(clockid_t clock) noexcept {
  timespec ts{};
  ::clock_gettime(clock, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// In MiB, as the guides and `df -h` count (issue 22: the messages said MB of 10^6 bytes).
std::string megabytes(std::uint64_t bytes) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(1);
  out << static_cast<double>(bytes) / double(1u << 20) << " MiB";
  return out.str();
}

void insert_info(detail::Database& db, std::string_view key, std::string_view value) {
  db.prepare("INSERT INTO session_info (key, value) VALUES (?1, ?2)")
      .bind(1, key)
      .bind(2, value)
      .run();
}

}  // namespace

Session::Session(std::filesystem::path dir, SessionOptions options)
    : dir_(std::move(dir)),
      name_(dir_.filename().string()),
      fs_(options.file_system != nullptr ? options.file_system : &real_file_system()),
      clock_(std::move(options.clock)),
      margin_bytes_(options.free_space_margin_bytes) {}

Session::~Session() = default;
Session::Session(Session&&) noexcept = default;

Session Session::create(const std::filesystem::path& root_dir,
                        const std::filesystem::path& rig_config_path, std::string_view session_name,
                        SessionOptions options) {
  check_session_name(session_name);
  if (!std::filesystem::is_directory(root_dir)) {
    throw Error({.file = root_dir.string()}, "session store directory does not exist");
  }
  const auto final_dir = root_dir / std::string(session_name);
  if (std::filesystem::exists(final_dir)) {
    throw Error({.file = final_dir.string()}, "a session of that name exists already");
  }
  const std::string rig_bytes = read_whole_file(rig_config_path);

  FileSystem& fs = options.file_system != nullptr ? *options.file_system : real_file_system();
  // Everything is built under a temporary name, so ROOT/NAME is either absent or whole.
  const auto build_dir =
      root_dir / (".tmp-" + std::to_string(::getpid()) + "-" + std::string(session_name));
  try {
    check_fs(fs.make_directory(build_dir),
             "cannot create session directory '" + build_dir.string() + "'");
    check_fs(fs.make_directory(build_dir / "captures"),
             "cannot create '" + (build_dir / "captures").string() + "'");
    write_file_durably(fs, build_dir / "rig.toml", rig_bytes);
    {
      detail::Database db(build_dir / "session.sqlite", /*create=*/true);
      detail::configure_connection(db);
      detail::create_schema(db);
      detail::Transaction transaction(db);
      insert_info(db, "name", session_name);
      insert_info(db, "created_utc_ns", std::to_string(clock_ns(CLOCK_REALTIME)));
      insert_info(db, "rig_source", std::filesystem::absolute(rig_config_path).string());
      insert_info(db, "rig_sha256", sha256_hex(rig_bytes));
      transaction.commit();
    }  // closing the last connection checkpoints the WAL into session.sqlite
    check_fs(fs.fsync_directory(build_dir), "cannot flush '" + build_dir.string() + "'");
    check_fs(fs.rename(build_dir, final_dir),
             "cannot move the new session into place at '" + final_dir.string() + "'");
    check_fs(fs.fsync_directory(root_dir), "cannot flush '" + root_dir.string() + "'");
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove_all(build_dir, ignored);
    throw;
  }
  return open(final_dir, std::move(options));
}

Session Session::open(const std::filesystem::path& session_dir, SessionOptions options) {
  if (!std::filesystem::is_regular_file(session_dir / "session.sqlite")) {
    throw Error({.file = session_dir.string()},
                "not a session directory (no session.sqlite in it)");
  }
  Session session(session_dir, std::move(options));
  session.db_ = std::make_unique<detail::Database>(
      session.database_path(), /*create=*/false, /*read_only=*/false, session.fs_->database_vfs());
  detail::configure_connection(*session.db_);
  detail::upgrade_schema(*session.db_);
  auto statement = session.db_->prepare("SELECT value FROM session_info WHERE key = 'name'");
  if (statement.step())
    session.name_ = statement.text(0);
  session.recover();
  return session;
}

std::filesystem::path Session::capture_directory(CaptureId id) const {
  return dir_ / "captures" / std::to_string(id);
}

StoreTime Session::now() const {
  if (clock_)
    return clock_();
  return StoreTime{.monotonic_ns = clock_ns(CLOCK_MONOTONIC),
                   .utc_ns = clock_ns(CLOCK_REALTIME),
                   .utc_source = UtcSource::free_running,
                   .utc_uncertainty_ns = std::nullopt};
}

void Session::log_event(std::string_view kind, const nlohmann::json& details,
                        std::optional<CaptureId> capture) {
  if (!details.is_object()) {
    throw Error({.field = "details", .expected = "a JSON object", .got = details.type_name()},
                "bad event '" + std::string(kind) + "'");
  }
  const StoreTime t = now();
  db_->prepare(
         "INSERT INTO events (monotonic_ns, utc_ns, utc_source, kind, capture_id, details) "
         "VALUES (?1, ?2, ?3, ?4, ?5, ?6)")
      .bind(1, t.monotonic_ns)
      .bind(2, t.utc_ns)
      .bind(3, to_string(t.utc_source))
      .bind(4, kind)
      .bind(5, capture)
      .bind(6, details.dump())
      .run();
}

SpaceCheck Session::check_space(std::uint64_t bytes_needed) {
  SpaceCheck check;
  check_fs(fs_->available_bytes(dir_, check.available_bytes),
           "cannot read the free space of '" + dir_.string() + "'");
  const std::uint64_t max = ~std::uint64_t{0};
  check.needed_bytes = bytes_needed > max - margin_bytes_ ? max : bytes_needed + margin_bytes_;
  check.fits = check.available_bytes >= check.needed_bytes;
  if (check.fits) {
    check.message = megabytes(check.available_bytes) + " free in '" + dir_.string() +
                    "', the next capture needs " + megabytes(check.needed_bytes) +
                    " with the margin";
  } else {
    check.message = "not enough free space in '" + dir_.string() +
                    "' for the next capture: " + megabytes(check.available_bytes) + " free, " +
                    megabytes(check.needed_bytes) + " needed (" + megabytes(margin_bytes_) +
                    " of it a margin for the database and logs); free space or change the card";
  }
  return check;
}

bool Session::can_store(std::uint64_t bytes_needed) {
  const SpaceCheck check = check_space(bytes_needed);
  if (!check.fits)
    spdlog::warn("{}", check.message);
  return check.fits;
}

}  // namespace rv::firmware
