# rv_thermal: Planck radiance — spectral, band-integrated by exact series (no quadrature,
# no overflow or underflow from 1 K to 1e6 K), response-weighted — and the brightness
# temperature of a band. Used by the LWIR path and `rview thermal`.
add_library(rv_thermal STATIC
  src/planck_integral.cpp
  src/planck.cpp)
target_include_directories(rv_thermal PUBLIC include)
target_link_libraries(rv_thermal PUBLIC rv_core rv_spectral)
rv_set_warnings(rv_thermal)
