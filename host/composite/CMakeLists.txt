# rv_composite: the rendered vehicle inserted into the at-range photograph (issue 11):
# placement on the at-range camera, terrain shadow, the atmosphere between observer and
# vehicle, vegetation occlusion, the eye's sampling and the at-range camera's noise.
#   rv_composite_atmosphere  the aerial-perspective fit L_range = τ·L_near + L_path and the
#                            Koschmieder form (no rendering dependencies)
#   rv_composite             placement, shadow, compositing, eye sampling, noise
add_library(rv_composite_atmosphere
  src/region_statistics.cpp
  src/york_line_fit.cpp
  src/path_model.cpp
  src/atmosphere_fit.cpp)
target_include_directories(rv_composite_atmosphere PUBLIC include)
target_link_libraries(rv_composite_atmosphere PUBLIC rv_core rv_image nlohmann_json::nlohmann_json)
rv_set_warnings(rv_composite_atmosphere)

add_library(rv_composite
  src/at_range_view.cpp
  src/placement.cpp
  src/eye_sampling.cpp
  src/terrain_shadow.cpp
  src/compositor.cpp
  src/sensor_noise.cpp
  src/composite_metrics.cpp
  src/error_budget.cpp
  src/composite_stages.cpp
  src/composite_job.cpp)
target_include_directories(rv_composite PUBLIC include)
target_link_libraries(rv_composite
  PUBLIC rv_composite_atmosphere rv_render rv_render_scene rv_image nlohmann_json::nlohmann_json
  PRIVATE rv_bundle_reader rv_geodesy rv_calib_color_model opencv_core opencv_imgproc opencv_imgcodecs Threads::Threads)
rv_set_warnings(rv_composite)
