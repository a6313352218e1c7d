# rview calib orient: command-line checks (included from tests/cli/CMakeLists.txt, which
# defines rv_cli_test and RVIEW). The bad inputs need no data; the "too few frames" case runs
# on a tiny simulated day (60 × 40 px, three frames: at that size the sun disk falls between
# the rays, so no frame shows a saturated sun) with a mirror calibration file written here
# as input (plausible unified intrinsics for that size; only its format matters).
set(RV_ORIENT_OUT ${RV_CLI_OUT}/orient)
file(MAKE_DIRECTORY ${RV_ORIENT_OUT}/empty)
set(RV_ORIENT_FIELDS "")
foreach(pair "xi;1.0" "gamma1_px;15.0" "gamma2_px;15.0" "u0_px;29.5" "v0_px;19.5" "skew;0.0"
             "k1;0.0" "k2;0.0" "p1;0.0" "p2;0.0")
  list(GET pair 0 name)
  list(GET pair 1 value)
  string(APPEND RV_ORIENT_FIELDS "\"${name}\": {\"value\": ${value}, \"sigma\": 0.1}, ")
endforeach()
string(REGEX REPLACE ", $" "" RV_ORIENT_FIELDS "${RV_ORIENT_FIELDS}")
file(WRITE ${RV_ORIENT_OUT}/mirror.json
  "{\"schema\": \"rv.calib.mirror\", \"schema_version\": 1, \"image\": {\"width_px\": 60, \"height_px\": 40}, \"rms_px\": 0.1, \"intrinsics\": {${RV_ORIENT_FIELDS}}}\n")

rv_cli_test(calib_orient_no_dir 1 "nope: day folder does not exist"
  NO_FILE ${RV_ORIENT_OUT}/no-dir.json
  COMMAND ${RVIEW} calib orient ${RV_ORIENT_OUT}/nope --mirror ${RV_ORIENT_OUT}/mirror.json
          -o ${RV_ORIENT_OUT}/no-dir.json)
rv_cli_test(calib_orient_no_mirror 1 "missing\\.json: cannot open JSON file"
  NO_FILE ${RV_ORIENT_OUT}/no-mirror.json
  COMMAND ${RVIEW} calib orient ${RV_ORIENT_OUT}/empty --mirror ${RV_ORIENT_OUT}/missing.json
          -o ${RV_ORIENT_OUT}/no-mirror.json)
rv_cli_test(calib_orient_no_site 1 "field '--site'.*the site of the sun track is unknown"
  NO_FILE ${RV_ORIENT_OUT}/no-site.json
  COMMAND ${RVIEW} calib orient ${RV_ORIENT_OUT}/empty --mirror ${RV_ORIENT_OUT}/mirror.json
          -o ${RV_ORIENT_OUT}/no-site.json)
rv_cli_test(calib_orient_bad_site 1 "field '--site'.*(wrong number of values|malformed)"
  NO_FILE ${RV_ORIENT_OUT}/bad-site.json
  COMMAND ${RVIEW} calib orient ${RV_ORIENT_OUT}/empty --mirror ${RV_ORIENT_OUT}/mirror.json
          --site 42.5,-83 -o ${RV_ORIENT_OUT}/bad-site.json)
rv_cli_test(calib_orient_no_offset 1 "field '--utc-offset-h'.*UTC offset is unknown"
  NO_FILE ${RV_ORIENT_OUT}/no-offset.json
  COMMAND ${RVIEW} calib orient ${RV_ORIENT_OUT}/empty --mirror ${RV_ORIENT_OUT}/mirror.json
          --site 42.5,-83,155 -o ${RV_ORIENT_OUT}/no-offset.json)
rv_cli_test(calib_orient_bad_offset 1 "field '--utc-offset-h'.*bad UTC offset"
  NO_FILE ${RV_ORIENT_OUT}/bad-offset.json
  COMMAND ${RVIEW} calib orient ${RV_ORIENT_OUT}/empty --mirror ${RV_ORIENT_OUT}/mirror.json
          --site 42.5,-83,155 --utc-offset-h 30 -o ${RV_ORIENT_OUT}/bad-offset.json)
rv_cli_test(calib_orient_empty 1 "empty day folder"
  NO_FILE ${RV_ORIENT_OUT}/empty.json
  COMMAND ${RVIEW} calib orient ${RV_ORIENT_OUT}/empty --mirror ${RV_ORIENT_OUT}/mirror.json
          --site 42.5,-83,155 --utc-offset-h -4 -o ${RV_ORIENT_OUT}/empty.json)
rv_cli_test(calib_orient_bad_role 1 "field '--role'.*unknown mirror role"
  NO_FILE ${RV_ORIENT_OUT}/role.json
  COMMAND ${RVIEW} calib orient ${RV_ORIENT_OUT}/empty --mirror ${RV_ORIENT_OUT}/mirror.json
          --role sideways -o ${RV_ORIENT_OUT}/role.json)
rv_cli_test(calib_orient_no_output 2 "output is required"
  COMMAND ${RVIEW} calib orient ${RV_ORIENT_OUT}/empty --mirror ${RV_ORIENT_OUT}/mirror.json)

# A tiny day: too few usable frames is an error naming each rejected frame, and no file.
add_test(NAME cli.calib_orient_day_setup
         COMMAND ${RVIEW} simulate day --out ${RV_ORIENT_OUT}/day --scale 0.02 --interval-min 480
                 --no-previews --heading-deg 3.2)
set_tests_properties(cli.calib_orient_day_setup PROPERTIES
  FIXTURES_SETUP rv_orient_day ENVIRONMENT "RV_DATA_DIR=${RV_SOURCE_DATA_DIR}"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
rv_cli_test(calib_orient_too_few 1 "too few sun observations to orient the mirror.*day-0\\.dng: "
  NO_FILE ${RV_ORIENT_OUT}/few.json
  COMMAND ${RVIEW} calib orient ${RV_ORIENT_OUT}/day --mirror ${RV_ORIENT_OUT}/mirror.json
          -o ${RV_ORIENT_OUT}/few.json)
set_tests_properties(cli.calib_orient_too_few PROPERTIES FIXTURES_REQUIRED rv_orient_day)
