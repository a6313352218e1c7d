# rv_rigd: the core of the rig daemon. The control protocol (JSON lines, pure), the control
# socket (Boost.Asio, UNIX stream socket), the rig thread, the capture coordinator (GPIO ->
# cameras -> session store) and the daemon that wires them. docs/formats/control-protocol.md
# and docs/guides/field-technician.md document it.
find_package(Threads REQUIRED)
add_library(rv_rigd
  src/control_protocol.cpp
  src/control_server.cpp
  src/control_client.cpp
  src/rig_firing.cpp
  src/capture_coordinator.cpp
  src/rig_worker.cpp
  src/rig_indicators.cpp
  src/service_notifier.cpp
  src/session_startup.cpp
  src/capture_clock.cpp
  src/sensor_hub.cpp
  src/sensor_history_writer.cpp
  src/rig_daemon.cpp)
target_include_directories(rv_rigd PUBLIC include)
target_link_libraries(rv_rigd PUBLIC rv_gpio rv_camera rv_session_store rv_sensors rv_transport rv_geodesy
                                     rv_rig_config rv_core
                                     Boost::headers Threads::Threads PkgConfig::LIBSYSTEMD)
rv_set_warnings(rv_rigd)

rv_add_fuzzer(control_protocol_fuzz SOURCES fuzz/control_protocol_fuzz.cpp LIBS rv_rigd)
