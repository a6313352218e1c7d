rv_add_test_suite(rv_test_lwir
  SOURCES panorama_test.cpp frame_list_test.cpp
  LIBS rv_lwir rv_sphere rv_image)
