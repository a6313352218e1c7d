rv_add_test_suite(rv_test_lwir
  SOURCES panorama_test.cpp
  LIBS rv_lwir rv_sphere)
