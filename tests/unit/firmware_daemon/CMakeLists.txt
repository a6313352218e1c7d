# rigd's core: the control protocol (table-driven: malformed JSON, unknown commands, wrong
# types, huge lines) and the daemon in-process over a real UNIX socket with the sim drivers
# (status, fire -> a durable capture, captures, cameras, 20 clients at once, shutdown).
rv_add_test_suite(rv_test_rigd
  SOURCES control_protocol_test.cpp capture_coordinator_test.cpp rig_worker_test.cpp
          rig_daemon_test.cpp rig_daemon_faults_test.cpp rig_indicators_test.cpp
          session_startup_test.cpp service_notifier_test.cpp sensor_hub_test.cpp
          capture_clock_test.cpp sensor_history_writer_test.cpp rig_daemon_shutdown_test.cpp
  LIBS rv_rigd util)
target_include_directories(rv_test_rigd PRIVATE ${PROJECT_SOURCE_DIR}/tests/support
                                                ${PROJECT_SOURCE_DIR}/tests/unit/firmware_transport)
target_compile_definitions(rv_test_rigd PRIVATE RV_RIGS_DIR="${PROJECT_SOURCE_DIR}/rigs"
                           RV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

# The real rigd binary, killed with SIGKILL 200 times (4 seeded cases of 50).
rv_add_test_suite(rv_test_rigd_kill SOURCES rigd_kill_test.cpp LIBS rv_session_store)
target_include_directories(rv_test_rigd_kill PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(rv_test_rigd_kill PRIVATE RV_RIGS_DIR="${PROJECT_SOURCE_DIR}/rigs"
                                                     RV_RIGD_PATH="$<TARGET_FILE:rigd>")
add_dependencies(rv_test_rigd_kill rigd)

# rigctl's command line: no daemon is one clear sentence (exit 1), a bad command is usage (2).
add_test(NAME rigctl.not_running COMMAND rigctl --socket ${CMAKE_CURRENT_BINARY_DIR}/no-rigd.sock status)
set_tests_properties(rigctl.not_running PROPERTIES
                     PASS_REGULAR_EXPRESSION "cannot connect to rigd's control socket .*is rigd running")
add_test(NAME rigctl.not_running_fails COMMAND rigctl --socket ${CMAKE_CURRENT_BINARY_DIR}/no-rigd.sock status)
set_tests_properties(rigctl.not_running_fails PROPERTIES WILL_FAIL TRUE)
add_test(NAME rigctl.unknown_command COMMAND rigctl --socket ${CMAKE_CURRENT_BINARY_DIR}/x.sock launch)
set_tests_properties(rigctl.unknown_command PROPERTIES PASS_REGULAR_EXPRESSION "unknown command 'launch'")

# rigctl against a running rigd --sim: status exits 3 until ready, captures --limit (issue 22).
add_test(NAME rigctl.exit_codes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rigctl_exit_codes.sh $<TARGET_FILE:rigd> $<TARGET_FILE:rigctl>
                 ${PROJECT_SOURCE_DIR}/rigs/sim.toml ${CMAKE_CURRENT_BINARY_DIR}/rigctl-exit-codes)
set_tests_properties(rigctl.exit_codes PROPERTIES PASS_REGULAR_EXPRESSION "rigctl exit codes: ok" TIMEOUT 120)

# The systemd unit verifies (systemd-analyze) with the built rigd in it.
add_test(NAME rigd.systemd_unit_verifies
         COMMAND ${CMAKE_COMMAND} -DUNIT=${PROJECT_BINARY_DIR}/firmware/systemd/rigd.service
                 -DRIGD=$<TARGET_FILE:rigd> -DOUT=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/verify_systemd_unit.cmake)
add_test(NAME rigd.install_layout
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
                 -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/verify_install.cmake)
