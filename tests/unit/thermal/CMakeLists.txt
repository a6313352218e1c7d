# rv_thermal: band Planck radiance against long-double quadrature, Stefan–Boltzmann,
# 1 K / 6000 K / 3 µm ends, response weighting, brightness temperature round trips.
rv_add_test_suite(rv_test_thermal
  SOURCES band_radiance_test.cpp brightness_temperature_test.cpp
  LIBS rv_thermal)
