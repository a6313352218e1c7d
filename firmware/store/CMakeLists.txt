# rv_session_store: the crash-safe session store of rigd (SQLite in WAL mode with
# synchronous=FULL, per-capture directories written through a durable-file writer on an I/O
# seam, recovery on open, SHA-256 of every image). Depends only on rv_core and SQLite.
add_library(rv_session_store
  src/file_hash.cpp
  src/file_system.cpp
  src/fault_injecting_file_system.cpp
  src/durable_file.cpp
  src/capture_record.cpp
  src/sqlite_database.cpp
  src/sqlite_fault_vfs.cpp
  src/session_schema.cpp
  src/session.cpp
  src/session_capture.cpp
  src/session_read.cpp
  src/session_reader.cpp
  src/session_recovery.cpp
  src/sensor_history.cpp
  src/sensor_tables.cpp
  src/session_sensors.cpp
  src/sensor_export.cpp)
target_include_directories(rv_session_store PUBLIC include)
target_link_libraries(rv_session_store PUBLIC rv_core rv_sensors PRIVATE rv_geodesy PkgConfig::SQLITE3)
rv_set_warnings(rv_session_store)
