rv_add_test_suite(rv_test_sphere
  SOURCES sphere_map_test.cpp
  LIBS rv_sphere rv_image)
