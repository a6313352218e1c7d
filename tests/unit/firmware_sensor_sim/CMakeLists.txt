# rv_sensor_sim: the generated NMEA epochs and WXT composites parsed by the rig's own parsers
# (rv_sensors), the weather model's diurnal cycle, PtyStream read through SerialLineSource
# (rv_transport) on its symlink (order, a vanishing device, dropped lines without a reader),
# the replay of the real bu353s4.log and of the project's copy of bundg_zeus_9.log as a
# weather station, and the start_simulated_sensors facade. The replay tests
# read ../shared/data and skip with a message when it is absent.
rv_add_test_suite(rv_test_sensor_sim
  SOURCES nmea_receiver_sim_test.cpp wxt_station_sim_test.cpp pty_stream_test.cpp
          replay_file_test.cpp simulated_sensors_test.cpp
  LIBS rv_sensor_sim rv_sensors rv_transport)
target_include_directories(rv_test_sensor_sim PRIVATE ${PROJECT_SOURCE_DIR}/tests/support
                           ${PROJECT_SOURCE_DIR}/tests/unit/firmware_transport)
target_compile_definitions(rv_test_sensor_sim PRIVATE
                           RV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
                           RV_RIGS_DIR="${PROJECT_SOURCE_DIR}/rigs")
