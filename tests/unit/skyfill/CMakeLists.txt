rv_add_test_suite(rv_test_skyfill
  SOURCES sun_disk_test.cpp blind_spot_test.cpp sky_fill_test.cpp fill_stages_test.cpp truth_sphere.cpp
  LIBS rv_skyfill rv_sim_world rv_sphere rv_image rv_spectral rv_atmosphere)
target_include_directories(rv_test_skyfill PRIVATE ${PROJECT_SOURCE_DIR}/host/skyfill/src)
