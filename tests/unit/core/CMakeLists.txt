rv_add_test_suite(rv_test_core
  SOURCES error_test.cpp parse_test.cpp atomic_file_test.cpp toml_reader_test.cpp
          progress_test.cpp sha256_test.cpp json_reader_test.cpp civil_calendar_test.cpp
  LIBS rv_core)
