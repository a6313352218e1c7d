rv_add_test_suite(rv_test_render
  SOURCES control_variate_test.cpp precision_test.cpp projected_solid_angle_test.cpp environment_light_test.cpp integrator_test.cpp scene_test.cpp test_bundle.cpp
  LIBS rv_render rv_render_scene rv_render_validation rv_brdf rv_geometry rv_image rv_sphere)
target_include_directories(rv_test_render PRIVATE ${PROJECT_SOURCE_DIR}/host/render/src)
