# Command-line checks: each case runs rview as a user would and asserts the exit code, the
# message and, for bad input, that no output file was left behind.
set(RV_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(RV_CLI_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${RV_CLI_OUT})

# rv_cli_test(NAME EXIT REGEX [NO_FILE path] COMMAND args…)
function(rv_cli_test name exit_code regex)
  cmake_parse_arguments(ARG "" "NO_FILE" "COMMAND" ${ARGN})
  set(no_file_args "")
  if(ARG_NO_FILE)
    set(no_file_args --no-file ${ARG_NO_FILE})
  endif()
  add_test(NAME cli.${name}
           COMMAND ${RV_EXPECT} ${exit_code} ${regex} ${no_file_args} -- ${ARG_COMMAND})
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "RV_DATA_DIR=${RV_SOURCE_DATA_DIR}")
endfunction()

set(RVIEW $<TARGET_FILE:rview>)

# The synthetic bundle of the render and composite suites, written to disk for the checks that
# need one (composite_cli.cmake: a batch's outputs for any number of jobs).
add_executable(rv_write_test_bundle ${PROJECT_SOURCE_DIR}/tests/support/write_test_bundle_main.cpp
                                    ${PROJECT_SOURCE_DIR}/tests/unit/render/test_bundle.cpp)
target_link_libraries(rv_write_test_bundle PRIVATE rv_render rv_image rv_sphere rv_core)
rv_set_warnings(rv_write_test_bundle)
set(RV_WRITE_TEST_BUNDLE $<TARGET_FILE:rv_write_test_bundle>)

# Global behaviour
rv_cli_test(version 0 "^rview [0-9]+\\.[0-9]+\\.[0-9]+" COMMAND ${RVIEW} --version)
rv_cli_test(help 0 "Subcommands:" COMMAND ${RVIEW} --help)
rv_cli_test(unknown_subcommand 2 "rview: unknown argument 'frobnicate'" COMMAND ${RVIEW} frobnicate)
rv_cli_test(unknown_option 2 "rview: unknown argument '--bogus'" COMMAND ${RVIEW} color delta-e --bogus)
rv_cli_test(bad_log_level 1 "unknown log level" COMMAND ${RVIEW} --log-level loud spectrum list)

# color delta-e
rv_cli_test(delta_e_sharma_pair1 0 "\"delta_e\": 2\\.042(4[5-9]|5[0-4])"
  COMMAND ${RVIEW} --json color delta-e --lab1 50,2.6772,-79.7751 --lab2 50,0,-82.7485)
rv_cli_test(delta_e_cie76 0 "\"delta_e\": 5\\.0,"
  COMMAND ${RVIEW} color delta-e --lab1 50,0,0 --lab2 53,4,0 --metric cie76 --json)
rv_cli_test(delta_e_malformed 1 "field '--lab1': malformed number: expected a number, got '2,x'|field '--lab1'.*'x'"
  COMMAND ${RVIEW} color delta-e --lab1 50,2,x --lab2 50,0,0)
rv_cli_test(delta_e_count 1 "field '--lab2': wrong number of values"
  COMMAND ${RVIEW} color delta-e --lab1 50,2,1 --lab2 50,0)
rv_cli_test(delta_e_nan 1 "non-finite|malformed"
  COMMAND ${RVIEW} color delta-e --lab1 nan,2,1 --lab2 50,0,0)
rv_cli_test(delta_e_metric 1 "cie76.*ciede2000"
  COMMAND ${RVIEW} color delta-e --lab1 50,2,1 --lab2 50,0,0 --metric cie94)

# spectrum band-average
rv_cli_test(band_average_json 0 "\"band_averages\""
  COMMAND ${RVIEW} --json spectrum band-average --spectrum colorchecker-ohta/dark_skin
          --bands nikon-d70 --illuminant d65)
rv_cli_test(band_average_unknown 1 "unknown spectrum.*expected a built-in name"
  COMMAND ${RVIEW} spectrum band-average --spectrum no-such --bands nikon-d70)
rv_cli_test(band_average_missing_file 1 "/nonexistent.csv: cannot open file"
  COMMAND ${RVIEW} spectrum band-average --spectrum /nonexistent.csv --bands nikon-d70)
file(WRITE ${RV_CLI_OUT}/non-monotonic.csv "wavelength_nm,s\n400,1\n500,1\n450,1\n")
rv_cli_test(band_average_non_monotonic 1 "non-monotonic.csv:4: field 'wavelength_nm': non-monotonic"
  COMMAND ${RVIEW} spectrum band-average --spectrum ${RV_CLI_OUT}/non-monotonic.csv --bands nikon-d70)
file(WRITE ${RV_CLI_OUT}/nan.csv "wavelength_nm,s\n400,1\n500,NaN\n")
rv_cli_test(band_average_nan 1 "nan.csv:3: field 's': non-finite number"
  COMMAND ${RVIEW} spectrum band-average --spectrum ${RV_CLI_OUT}/nan.csv --bands nikon-d70)
file(WRITE ${RV_CLI_OUT}/header.csv "nm,s\n400,1\n500,1\n")
rv_cli_test(band_average_header 1 "header.csv:1: bad header"
  COMMAND ${RVIEW} spectrum band-average --spectrum ${RV_CLI_OUT}/header.csv --bands nikon-d70)

# chart predict: output is written whole or not at all
rv_cli_test(chart_predict 0 "\"patches\""
  COMMAND ${RVIEW} --json chart predict --reflectances colorchecker-ohta --illuminant d65
          --camera nikon-d70 -o ${RV_CLI_OUT}/chart.exr)
rv_cli_test(chart_predict_bad_dir 1 "does not exist" NO_FILE ${RV_CLI_OUT}/missing/chart.exr
  COMMAND ${RVIEW} chart predict -o ${RV_CLI_OUT}/missing/chart.exr)

# image info on bad files
file(WRITE ${RV_CLI_OUT}/not-an-exr.exr "this is text")
rv_cli_test(image_info_not_exr 1 "not-an-exr.exr"
  COMMAND ${RVIEW} image info ${RV_CLI_OUT}/not-an-exr.exr)
# simulate: the virtual rig from the command line (tiny scale: the physics is in the unit tests)
set(RV_SIM_RIG ${PROJECT_SOURCE_DIR}/rigs/sim.toml)
rv_cli_test(simulate_capture 0 "\"kind\": \"capture\""
  COMMAND ${RVIEW} --json simulate capture --rig ${RV_SIM_RIG} --out ${RV_CLI_OUT}/sim-capture
          --scale 0.02 --no-previews)
rv_cli_test(simulate_bad_time 1 "field '--time'"
  COMMAND ${RVIEW} simulate capture --rig ${RV_SIM_RIG} --out ${RV_CLI_OUT}/sim-bad-time
          --time 2026-13-01T10:00:00Z --scale 0.02)
rv_cli_test(simulate_missing_rig 1 "nonexistent-rig.toml"
  COMMAND ${RVIEW} simulate capture --rig ${RV_CLI_OUT}/nonexistent-rig.toml --out ${RV_CLI_OUT}/x)
rv_cli_test(simulate_missing_out 2 "--out is required"
  COMMAND ${RVIEW} simulate sphere --rig ${RV_SIM_RIG})
rv_cli_test(simulate_bad_scale 1 "field '--scale'"
  COMMAND ${RVIEW} simulate target --rig ${RV_SIM_RIG} --out ${RV_CLI_OUT}/sim-scale --scale 2)
rv_cli_test(simulate_bad_exposure 2 "--exposures"
  COMMAND ${RVIEW} simulate sphere --rig ${RV_SIM_RIG} --out ${RV_CLI_OUT}/sim-exp --exposures 60)

include(${CMAKE_CURRENT_SOURCE_DIR}/sun_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/clear_sky_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/thermal_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/decode_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/calib_ptc_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/calib_sphere_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/calib_checker_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/ingest_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/lwir_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/unwarp_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/bundle_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sky_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/calib_mirror_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/calib_orient_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/render_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/composite_cli.cmake)
