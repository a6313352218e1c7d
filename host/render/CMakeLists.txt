# rv_render: the renderer (issue 10) — equation (1) of the seed integrated over the measured
# field on Embree: environment and sun lights, MIS integrator, deterministic reference
# quadrature, thermal emission, scene files and their plan, outputs.
add_library(rv_render STATIC
  src/sampling.cpp
  src/environment_light.cpp
  src/pinhole_camera.cpp
  src/shading_point.cpp
  src/projected_solid_angle.cpp
  src/exact_irradiance.cpp
  src/lambertian_control_variate.cpp
  src/direct_lighting.cpp
  src/reference_quadrature.cpp
  src/integrator.cpp)
target_include_directories(rv_render PUBLIC include PRIVATE src)
target_link_libraries(rv_render PUBLIC rv_core rv_image rv_sphere rv_thermal rv_brdf rv_geometry Threads::Threads)
rv_set_warnings(rv_render)

# rv_render_scene: scene files, their plan and loading (bundle, mesh, coatings, fields) and
# what a render writes — the part of the renderer that knows files.
add_library(rv_render_scene STATIC
  src/scene_file.cpp
  src/scene_file_composite.cpp
  src/scene_loader.cpp
  src/render_outputs.cpp)
target_include_directories(rv_render_scene PUBLIC include)
target_link_libraries(rv_render_scene PUBLIC rv_render rv_calib_color_model nlohmann_json::nlohmann_json
                      PRIVATE rv_bundle_reader rv_color rv_report rv_image rv_sphere rv_thermal)
rv_set_warnings(rv_render_scene)

# rv_render_validation: `rview validate furnace|thermal` (seed §2.5 and Table 1) and
# `rview validate error-estimate` (the stated error against independent seeds, issue 21).
add_library(rv_render_validation STATIC
  src/validation_scenes.cpp
  src/furnace_validation.cpp
  src/thermal_validation.cpp
  src/error_calibration.cpp)
target_include_directories(rv_render_validation PUBLIC include PRIVATE src)
target_link_libraries(rv_render_validation PUBLIC rv_render nlohmann_json::nlohmann_json PRIVATE rv_brdf spdlog::spdlog)
rv_set_warnings(rv_render_validation)
