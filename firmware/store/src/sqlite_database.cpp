#include "sqlite_database.hpp"

#include <sqlite3.h>

#include "rv/core/error.hpp"

namespace rv::firmware::detail {

namespace {

// RFC 3986 percent-encoding of the characters an SQLite URI path treats specially
// (https://www.sqlite.org/uri.html, "URI Format"): '%', '?' and '#'.
std::string uri_path(const std::string& path) {
  std::string out;
  for (const char c : path) {
    if (c == '%')
      out += "%25";
    else if (c == '?')
      out += "%3f";
    else if (c == '#')
      out += "%23";
    else
      out += c;
  }
  return out;
}

// sqlite3_open_v2, or rv::Error naming `path` with SQLite's message.
sqlite3* open_database(const std::filesystem::path& path, const std::string& name, int flags,
                       const char* vfs) {
  sqlite3* db = nullptr;
  const int rc =
      sqlite3_open_v2(name.c_str(), &db, flags | SQLITE_OPEN_NOMUTEX | SQLITE_OPEN_EXRESCODE, vfs);
  if (rc != SQLITE_OK) {
    const std::string message = db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close(db);
    throw Error({.file = path.string()}, "cannot open the session database: " + message);
  }
  // Another process (rigctl reading captures) may hold the lock for a moment.
  sqlite3_busy_timeout(db, 2000);
  return db;
}

}  // namespace

Database::Database(const std::filesystem::path& path, bool create, bool read_only, const char* vfs)
    : path_(path),
      db_(open_database(path, path.string(),
                        read_only ? SQLITE_OPEN_READONLY
                                  : SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0),
                        vfs)) {}

Database::Database(const std::filesystem::path& path, std::string_view uri_query)
    : path_(path),
      db_(open_database(path, "file:" + uri_path(path.string()) + "?" + std::string(uri_query),
                        SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr)) {}

Database::~Database() {
  sqlite3_close_v2(db_);
}

void Database::fail(int rc, std::string_view what) const {
  const std::string message =
      (db_ != nullptr && sqlite3_errcode(db_) == rc) ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
  throw Error({.file = path_.string()}, std::string(what) + ": " + message);
}

void Database::exec(std::string_view sql) {
  const std::string text(sql);
  char* message = nullptr;
  const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &message);
  if (rc != SQLITE_OK) {
    const std::string detail = message != nullptr ? message : sqlite3_errstr(rc);
    sqlite3_free(message);
    throw Error({.file = path_.string()}, "session database statement failed: " + detail);
  }
}

Statement Database::prepare(std::string_view sql) {
  sqlite3_stmt* statement = nullptr;
  const int rc =
      sqlite3_prepare_v2(db_, sql.data(), static_cast<int>(sql.size()), &statement, nullptr);
  if (rc != SQLITE_OK)
    fail(rc, "cannot prepare a session database statement");
  return Statement(*this, statement);
}

std::int64_t Database::last_insert_rowid() const noexcept {
  return sqlite3_last_insert_rowid(db_);
}
int Database::changes() const noexcept {
  return sqlite3_changes(db_);
}

std::string Database::pragma_text(std::string_view name) {
  auto statement = prepare("PRAGMA " + std::string(name));
  if (!statement.step()) {
    throw Error({.file = path_.string()}, "PRAGMA " + std::string(name) + " returned nothing");
  }
  return statement.text(0);
}

std::int64_t Database::pragma_integer(std::string_view name) {
  auto statement = prepare("PRAGMA " + std::string(name));
  if (!statement.step()) {
    throw Error({.file = path_.string()}, "PRAGMA " + std::string(name) + " returned nothing");
  }
  return statement.integer(0);
}

Statement::~Statement() {
  sqlite3_finalize(stmt_);
}

Statement::Statement(Statement&& other) noexcept : db_(other.db_), stmt_(other.stmt_) {
  other.stmt_ = nullptr;
}

Statement& Statement::bind(int index, std::int64_t value) {
  if (const int rc = sqlite3_bind_int64(stmt_, index, value); rc != SQLITE_OK) {
    db_->fail(rc, "cannot bind a value");
  }
  return *this;
}

Statement& Statement::bind(int index, double value) {
  if (const int rc = sqlite3_bind_double(stmt_, index, value); rc != SQLITE_OK) {
    db_->fail(rc, "cannot bind a value");
  }
  return *this;
}

Statement& Statement::bind(int index, std::string_view value) {
  const int rc =
      sqlite3_bind_text64(stmt_, index, value.data(), value.size(), SQLITE_TRANSIENT, SQLITE_UTF8);
  if (rc != SQLITE_OK)
    db_->fail(rc, "cannot bind a value");
  return *this;
}

Statement& Statement::bind_null(int index) {
  if (const int rc = sqlite3_bind_null(stmt_, index); rc != SQLITE_OK) {
    db_->fail(rc, "cannot bind a value");
  }
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW)
    return true;
  if (rc == SQLITE_DONE)
    return false;
  db_->fail(rc, "session database statement failed");
}

void Statement::reset() noexcept {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

bool Statement::is_null(int column) const noexcept {
  return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}
std::int64_t Statement::integer(int column) const noexcept {
  return sqlite3_column_int64(stmt_, column);
}
double Statement::real(int column) const noexcept {
  return sqlite3_column_double(stmt_, column);
}
std::string Statement::text(int column) const {
  const auto* bytes = sqlite3_column_text(stmt_, column);
  const int size = sqlite3_column_bytes(stmt_, column);
  if (bytes == nullptr)
    return {};
  return std::string(reinterpret_cast<const char*>(bytes), static_cast<std::size_t>(size));
}
std::optional<std::int64_t> Statement::optional_integer(int column) const noexcept {
  if (is_null(column))
    return std::nullopt;
  return integer(column);
}
std::optional<double> Statement::optional_real(int column) const noexcept {
  if (is_null(column))
    return std::nullopt;
  return real(column);
}
std::optional<std::string> Statement::optional_text(int column) const {
  if (is_null(column))
    return std::nullopt;
  return text(column);
}

Transaction::Transaction(Database& db) : db_(db) {
  db_.exec("BEGIN IMMEDIATE");
}

Transaction::~Transaction() {
  if (!done_) {
    // Nothing useful to do if the rollback itself fails: SQLite undoes an unfinished
    // transaction on the next open.
    sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
  }
}

void Transaction::commit() {
  db_.exec("COMMIT");
  done_ = true;
}

}  // namespace rv::firmware::detail
