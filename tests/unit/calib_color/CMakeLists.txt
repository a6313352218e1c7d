# The ColorChecker calibration is checked against the virtual rig's sensor (rv_sim_chart): the
# simulator photographs the chart in photons through its own QE and noise; the fits never see
# that code.
rv_add_test_suite(rv_test_calib_color
  SOURCES chart_fixture.cpp colour_fit_test.cpp checker_detection_test.cpp checker_extreme_test.cpp
          checker_degeneracy_test.cpp
  LIBS rv_calib_color rv_sim_chart rv_spectral rv_color)
