# The compositor's suites (issue 11).
#   rv_test_composite_atmosphere  the aerial-perspective fit: York's line on known truth,
#                                 the path model, ill-conditioned and bad input, and the
#                                 virtual rig's at-range boards seen through its atmosphere
rv_add_test_suite(rv_test_composite_atmosphere
  SOURCES atmosphere_fit_test.cpp at_range_fit_test.cpp
  LIBS rv_composite_atmosphere rv_sim_world rv_sim_optics rv_spectral rv_image)
#   rv_test_composite              placement, projected size, terrain shadow, atmosphere on the
#                                  vehicle, vegetation mask, eye sampling and noise, end to end
#                                  on a synthetic bundle with an at-range frame; the error
#                                  budget against finite differences, drawn pixels and seeds
rv_add_test_suite(rv_test_composite
  SOURCES composite_test.cpp error_budget_test.cpp ../render/test_bundle.cpp
  LIBS rv_composite rv_render rv_render_scene rv_geometry rv_image rv_sphere)
target_include_directories(rv_test_composite PRIVATE ${PROJECT_SOURCE_DIR}/host/composite/src)
