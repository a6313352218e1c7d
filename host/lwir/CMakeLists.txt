# rv_lwir: the LWIR panorama of issue 9 — tripod thermal-imager frames (band radiance,
# known azimuth/elevation/roll) stitched into a sphere map, the zenith the tripod cannot
# reach filled from a clear-sky angular model fitted to what was measured.
add_library(rv_lwir
  src/lwir_frame.cpp
  src/clear_sky_angular.cpp
  src/panorama.cpp
  src/frame_list.cpp)
target_include_directories(rv_lwir PUBLIC include)
target_link_libraries(rv_lwir PUBLIC rv_core rv_image rv_sphere)
rv_set_warnings(rv_lwir)
