# rv_sensors: NMEA framing and decoders, the GNSS epoch rule, NMEA weather, the WXT ASCII
# protocol, gpsd JSON, and replays of the real receiver logs in ../shared/data/gnss (skipped
# with a message when that folder is absent).
rv_add_test_suite(rv_test_sensors
  SOURCES nmea_sentence_test.cpp nmea_gnss_test.cpp nmea_weather_test.cpp wxt_parser_test.cpp
          gpsd_json_test.cpp receiver_logs_test.cpp bad_input_test.cpp
  LIBS rv_sensors rv_transport)
target_compile_definitions(rv_test_sensors PRIVATE
  RV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
