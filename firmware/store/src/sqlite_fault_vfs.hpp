#pragma once
// A SQLite VFS shim through which FaultInjectingFileSystem's faults reach the session database
// (sqlite_fault_vfs.cpp). Internal to rv_session_store.
#include <functional>

namespace rv::firmware::detail {

inline constexpr const char* kSqliteFaultVfsName = "rv-faults";

// What decides whether a database write-like call (write, sync, truncate) fails: SQLITE_OK, or
// the SQLite error to return (SQLITE_FULL for a full disk, SQLITE_IOERR_WRITE for EIO).
using SqliteFaultHook = std::function<int(bool is_write)>;

// Registers the shim (once) and returns its name, for sqlite3_open_v2.
const char* sqlite_fault_vfs();
// The hook the shim asks (one at a time: the test's fault-injecting file system); empty: none.
void set_sqlite_fault_hook(SqliteFaultHook hook);

}  // namespace rv::firmware::detail
