# rv_skyfill: the sky fill of a bundle (issue 9) — the saturated sun disk (SPECTRL2 beam,
# Hestroffer & Magnan limb darkening), the circumsolar aureole (power law fitted to the
# unsaturated ring), the turbidity from the sky, blind spots (angular fit above the horizon,
# harmonic inpainting below), and closure against the model. Never links the virtual rig.
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(rv_skyfill
  src/sun_disk.cpp
  src/clear_sky.cpp
  src/aureole.cpp
  src/blind_spot.cpp
  src/sun_region.cpp
  src/sun_render.cpp
  src/closure.cpp
  src/fill_sky.cpp
  src/fill_sky_beam.cpp)
target_include_directories(rv_skyfill PUBLIC include PRIVATE src)
target_link_libraries(rv_skyfill PUBLIC rv_core rv_spectral rv_image rv_sphere rv_sun rv_atmosphere
                      PRIVATE Eigen3::Eigen)
rv_set_warnings(rv_skyfill)
