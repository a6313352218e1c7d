# rv_sensors: rigd's sensor parsers, pure functions of the lines a transport delivers (no I/O,
# no clock): NMEA 0183 framing and the GNSS epoch accumulator (GGA, RMC, GSA, GSV, ZDA, GST),
# NMEA weather sentences (MDA, MWV, MWD, MTW, XDR), the Vaisala WXT5x0 ASCII protocol and
# gpsd's JSON reports, into GnssFix / MetSample / PpsSample records with counted rejections.
# docs/reference/rigd-sensors.md documents it.
add_library(rv_sensors
  src/sensor_records.cpp
  src/parse_counters.cpp
  src/utc_time.cpp
  src/nmea_fields.cpp
  src/nmea_sentence.cpp
  src/nmea_gnss_sentences.cpp
  src/nmea_gnss.cpp
  src/nmea_weather.cpp
  src/nmea_reader.cpp
  src/wxt_parser.cpp
  src/gpsd_json.cpp)
target_include_directories(rv_sensors PUBLIC include)
target_link_libraries(rv_sensors PUBLIC rv_core PRIVATE nlohmann_json::nlohmann_json)
rv_set_warnings(rv_sensors)

rv_add_fuzzer(nmea_fuzz SOURCES fuzz/nmea_fuzz.cpp LIBS rv_sensors rv_transport)
rv_add_fuzzer(wxt_fuzz SOURCES fuzz/wxt_fuzz.cpp LIBS rv_sensors rv_transport)
rv_add_fuzzer(gpsd_json_fuzz SOURCES fuzz/gpsd_json_fuzz.cpp LIBS rv_sensors rv_transport)
