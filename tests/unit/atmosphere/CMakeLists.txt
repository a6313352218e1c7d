# rv_atmosphere: SPECTRL2 against NREL's reference spectra (tests/data), its extreme ends,
# the air-mass, Earth–Sun distance and precipitable-water formulas.
rv_add_test_suite(rv_test_atmosphere
  SOURCES spectrl2_reference_test.cpp spectrl2_extremes_test.cpp
  LIBS rv_atmosphere)
