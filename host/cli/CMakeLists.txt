add_executable(rview
  main.cpp
  cli_support.cpp
  color_commands.cpp
  spectrum_commands.cpp
  spectral_convergence.cpp
  image_commands.cpp
  chart_commands.cpp
  sun_commands.cpp
  decode_commands.cpp
  simulate_commands.cpp
  calib_commands.cpp
  calib_sphere_command.cpp
  calib_mirror_command.cpp
  calib_orient_command.cpp
  apply_calib_command.cpp
  ingest_command.cpp
  lwir_commands.cpp
  calib_checker_command.cpp
  validate_commands.cpp
  clear_sky_commands.cpp
  thermal_commands.cpp
  sky_commands.cpp
  unwarp_commands.cpp
  bundle_command.cpp
  render_command.cpp
  render_validation_commands.cpp
  report_plot_command.cpp
  report_html_command.cpp
  batch_command.cpp
  demo_command.cpp)
target_link_libraries(rview PRIVATE rv_core rv_spectral rv_color rv_image rv_report rv_sun rv_raw
                      rv_sim_world rv_sim_optics rv_sim_sensor rv_sim_captures rv_rig_config rv_calib_ptc rv_calib_radiometric rv_calib_mirror
                      rv_calib_color rv_sim_chart
                      rv_atmosphere rv_thermal
                      rv_ingest rv_lwir rv_sphere rv_skyfill rv_unwarp rv_bundle
                      rv_brdf rv_geometry rv_render rv_render_scene rv_render_validation rv_composite rv_batch
                      CLI11::CLI11)
rv_set_warnings(rview)
# rview demo runs the source tree's tools/demo.sh.
set_source_files_properties(demo_command.cpp PROPERTIES COMPILE_DEFINITIONS
                            RV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS rview RUNTIME DESTINATION bin)
