#pragma once
// A thin RAII wrapper over SQLite's C API for the session store (private to the library):
// a connection, prepared statements and a transaction guard. Every failure becomes one
// rv::Error naming the database file and SQLite's message.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace rv::firmware::detail {

class Statement;

class Database {
 public:
  // Opens `path` read-write; `create` allows creating it. `read_only`: for readers such as
  // the export, which never write to a session (and run no recovery).
  // `vfs`: the SQLite VFS to open with (null: the default; FileSystem::database_vfs).
  Database(const std::filesystem::path& path, bool create, bool read_only = false,
           const char* vfs = nullptr);
  // Opens `path` read-only as an SQLite URI with `uri_query` ("immutable=1", "mode=ro"): for
  // SessionReader, which must leave a card's session directory as it found it.
  Database(const std::filesystem::path& path, std::string_view uri_query);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void exec(std::string_view sql);  // one or more statements without results
  Statement prepare(std::string_view sql);
  std::int64_t last_insert_rowid() const noexcept;
  int changes() const noexcept;
  // The value of a pragma that returns one row and column, as text.
  std::string pragma_text(std::string_view name);
  std::int64_t pragma_integer(std::string_view name);

  [[noreturn]] void fail(int rc, std::string_view what) const;
  const std::filesystem::path& path() const noexcept { return path_; }
  sqlite3* handle() const noexcept { return db_; }

 private:
  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
};

class Statement {
 public:
  Statement(Database& db, sqlite3_stmt* statement) noexcept : db_(&db), stmt_(statement) {}
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& operator=(Statement&&) = delete;

  // Parameters are 1-based, as in SQL "?1".
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view value);
  Statement& bind_null(int index);
  template <typename T>
  Statement& bind(int index, const std::optional<T>& value) {
    return value ? bind(index, *value) : bind_null(index);
  }

  // Steps once: true if a row is available.
  bool step();
  // Runs a statement that returns no rows.
  void run() {
    while (step()) {
    }
  }
  // Makes the statement ready to run again with new parameters (all set to null).
  void reset() noexcept;

  bool is_null(int column) const noexcept;
  std::int64_t integer(int column) const noexcept;
  double real(int column) const noexcept;
  std::string text(int column) const;
  std::optional<std::int64_t> optional_integer(int column) const noexcept;
  std::optional<double> optional_real(int column) const noexcept;
  std::optional<std::string> optional_text(int column) const;

 private:
  Database* db_;
  sqlite3_stmt* stmt_;
};

// BEGIN IMMEDIATE on construction; ROLLBACK on destruction unless commit() succeeded.
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Database& db_;
  bool done_ = false;
};

}  // namespace rv::firmware::detail
