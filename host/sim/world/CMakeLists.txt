# rv_sim_world: the virtual rig's ground-truth world — sun (ASTM G173 extraterrestrial
# spectrum, simple transmittance, Neckel limb darkening), CIE general sky with aureole,
# textured Lambertian ground — as a sum of spectral components with per-ray weights.
# It shares no model with the pipeline's sun fill (DESIGN.md, "Honest validation").
add_library(rv_sim_world
  src/astm_g173.cpp
  src/atmosphere.cpp
  src/gauss_legendre.cpp
  src/limb_darkening.cpp
  src/cie_sky.cpp
  src/hemisphere_quadrature.cpp
  src/ground_materials.cpp
  src/ground_texture.cpp
  src/two_stream.cpp
  src/world_config.cpp
  src/world.cpp
  src/world_query.cpp
  src/world_truth.cpp
  src/at_range_scene.cpp)
target_include_directories(rv_sim_world PUBLIC include)
target_link_libraries(rv_sim_world PUBLIC rv_core rv_spectral nlohmann_json::nlohmann_json)
rv_set_warnings(rv_sim_world)
