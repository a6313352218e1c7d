# rv_bundle: UTC conversion, the strict calibration set, the bundle reader, the sun fit
# profile; the capture context and the refusals on sessions written by the real store.
rv_add_test_suite(rv_test_bundle
  SOURCES bundle_test.cpp capture_context_test.cpp card_images_test.cpp
  LIBS rv_bundle rv_image rv_sphere rv_sun rv_session_store)
target_include_directories(rv_test_bundle PRIVATE ${PROJECT_SOURCE_DIR}/host/bundle/src)
target_compile_definitions(rv_test_bundle PRIVATE RV_TEST_RIG="${PROJECT_SOURCE_DIR}/rigs/sim.toml")
