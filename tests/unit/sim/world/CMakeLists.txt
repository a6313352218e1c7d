rv_add_test_suite(rv_test_sim_world
  SOURCES astm_g173_test.cpp atmosphere_test.cpp limb_darkening_test.cpp cie_sky_test.cpp
          hemisphere_quadrature_test.cpp ground_texture_test.cpp world_energy_test.cpp
          world_sun_test.cpp world_weights_test.cpp world_config_test.cpp
          at_range_scene_test.cpp two_stream_test.cpp
  LIBS rv_sim_world)
