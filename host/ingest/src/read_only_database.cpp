#include "rv/ingest/read_only_database.hpp"

#include <array>
#include <string>
#include <system_error>

#include "rv/core/error.hpp"

namespace rv::ingest {

ReadOnlyDatabase open_session_read_only(const std::filesystem::path& file) {
  // A session rigd closed has no -wal file (SQLite checkpoints and removes it): read it as
  // immutable, which takes no locks and creates no -shm or -wal beside it, so the session
  // directory is left exactly as it was. While rigd still has it open (a -wal exists), read
  // it with mode=ro, which sees the log's latest transactions (immutable would miss them).
  std::error_code ec;
  const bool open_elsewhere = std::filesystem::exists(file.string() + "-wal", ec);
  const auto queries = open_elsewhere ? std::array<const char*, 2>{"?mode=ro", "?immutable=1"}
                                      : std::array<const char*, 2>{"?immutable=1", "?mode=ro"};
  for (const char* query : queries) {
    sqlite3* raw = nullptr;
    const std::string uri = "file:" + file.string() + query;
    const int rc = sqlite3_open_v2(uri.c_str(), &raw, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
    ReadOnlyDatabase db(raw);
    if (rc == SQLITE_OK && sqlite3_exec(db.get(), "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr) == SQLITE_OK)
      return db;
  }
  throw Error({.file = file.string(), .expected = "a readable SQLite session database"}, "cannot open the session");
}

}  // namespace rv::ingest
