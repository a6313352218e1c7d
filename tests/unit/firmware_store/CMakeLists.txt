# The session store: the durable writer on the I/O seam, schema and pragmas,
# the capture life cycle, recovery, injected ENOSPC/EIO/short writes, and kill -9 crash safety
# (a helper process killed with SIGKILL at seeded random points), and the read-only
# SessionReader the host tools use.
find_package(SQLite3 REQUIRED)

add_executable(rv_session_store_crash_helper crash_helper.cpp)
target_link_libraries(rv_session_store_crash_helper PRIVATE rv_session_store)
rv_set_warnings(rv_session_store_crash_helper)

rv_add_test_suite(rv_test_session_store
  SOURCES durable_file_test.cpp session_schema_test.cpp
          session_lifecycle_test.cpp session_recovery_test.cpp session_faults_test.cpp
          session_crash_test.cpp session_sensors_test.cpp sensor_export_test.cpp
          session_reader_test.cpp
  LIBS rv_session_store rv_geodesy SQLite::SQLite3)
add_dependencies(rv_test_session_store rv_session_store_crash_helper)
target_compile_definitions(rv_test_session_store PRIVATE
  RV_STORE_CRASH_HELPER="$<TARGET_FILE:rv_session_store_crash_helper>")

# rigctl export, offline on a session directory: a session the helper makes (a fixture), its
# files and summary; a missing session is one clear sentence and exit 1.
set(RV_EXPORT_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/rigctl-export)
add_test(NAME rigctl.export.make_session
         COMMAND rv_session_store_crash_helper --make-sensor-session ${RV_EXPORT_TEST_DIR})
set_tests_properties(rigctl.export.make_session PROPERTIES FIXTURES_SETUP rigctl_export_session)
add_test(NAME rigctl.export
         COMMAND sh -c [=[
           "$0" export "$1/s" --out "$1/out" --json | grep -q '"gnss_rows": 3' &&
           head -n 1 "$1/out/met.csv" | grep -q ',air_temperature_c,air_temperature_k,' &&
           test "$(wc -l < "$1/out/gnss.csv")" -eq 4 && test -s "$1/out/sensors.json" &&
           grep -q '^met,4000000000,,' "$1/out/gaps.csv"
         ]=] $<TARGET_FILE:rigctl> ${RV_EXPORT_TEST_DIR})
set_tests_properties(rigctl.export PROPERTIES FIXTURES_REQUIRED rigctl_export_session)
add_test(NAME rigctl.export.missing_session
         COMMAND sh -c [=[
           message=$("$0" export "$1/no-such-session" --out "$1/out" 2>&1); status=$?
           echo "$message"; test "$status" -eq 1 &&
           echo "$message" | grep -q "no-such-session: not a session directory"
         ]=] $<TARGET_FILE:rigctl> ${CMAKE_CURRENT_BINARY_DIR})
