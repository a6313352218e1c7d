# rview unwarp and rview sphere merge|picture: command-line checks (included from
# tests/cli/CMakeLists.txt, which defines rv_cli_test and RVIEW). The resampling itself is
# tested in rv_test_unwarp; the whole chain runs in tools/demo.sh. The mirror calibration is
# a real `rview calib mirror` result on the virtual rig's boards at half resolution
# (tests/data/mirror-calibration-sim-half.json, the file's required fields only).
set(RV_UNWARP_OUT ${RV_CLI_OUT}/unwarp)
file(MAKE_DIRECTORY ${RV_UNWARP_OUT})
set(RV_UNWARP_MIRROR ${PROJECT_SOURCE_DIR}/tests/data/mirror-calibration-sim-half.json)
file(WRITE ${RV_UNWARP_OUT}/not-json.json "{ \"schema\": ")
file(WRITE ${RV_UNWARP_OUT}/frame.dng "not a raw file")

rv_cli_test(unwarp_no_orientation 1 "field '--orient'.*the mirror's role \\(up or down\\)"
  NO_FILE ${RV_UNWARP_OUT}/a.exr
  COMMAND ${RVIEW} unwarp ${RV_UNWARP_OUT}/none.exr --mirror ${RV_UNWARP_MIRROR} -o ${RV_UNWARP_OUT}/a.exr)
rv_cli_test(unwarp_bad_role 1 "field '--role': unknown mirror role: expected up \\(sky\\) or down \\(ground\\), got 'sideways'"
  NO_FILE ${RV_UNWARP_OUT}/b.exr
  COMMAND ${RVIEW} unwarp ${RV_UNWARP_OUT}/none.exr --mirror ${RV_UNWARP_MIRROR} --role sideways -o ${RV_UNWARP_OUT}/b.exr)
rv_cli_test(unwarp_missing_mirror 1 "nope\\.json"
  NO_FILE ${RV_UNWARP_OUT}/c.exr
  COMMAND ${RVIEW} unwarp ${RV_UNWARP_OUT}/none.exr --mirror ${RV_UNWARP_OUT}/nope.json --role up -o ${RV_UNWARP_OUT}/c.exr)
rv_cli_test(unwarp_malformed_mirror 1 "not-json\\.json"
  NO_FILE ${RV_UNWARP_OUT}/d.exr
  COMMAND ${RVIEW} unwarp ${RV_UNWARP_OUT}/none.exr --mirror ${RV_UNWARP_OUT}/not-json.json --role up -o ${RV_UNWARP_OUT}/d.exr)
rv_cli_test(unwarp_malformed_orientation 1 "not-json\\.json"
  NO_FILE ${RV_UNWARP_OUT}/d2.exr
  COMMAND ${RVIEW} unwarp ${RV_UNWARP_OUT}/none.exr --mirror ${RV_UNWARP_MIRROR} --orient ${RV_UNWARP_OUT}/not-json.json
          -o ${RV_UNWARP_OUT}/d2.exr)
rv_cli_test(unwarp_raw_without_calib 1 "frame\\.dng: field '--calib'.*needs its calibration"
  NO_FILE ${RV_UNWARP_OUT}/e.exr
  COMMAND ${RVIEW} unwarp ${RV_UNWARP_OUT}/frame.dng --mirror ${RV_UNWARP_MIRROR} --role up -o ${RV_UNWARP_OUT}/e.exr)
rv_cli_test(unwarp_bad_mount 1 "field '--mount'"
  NO_FILE ${RV_UNWARP_OUT}/f.exr
  COMMAND ${RVIEW} unwarp ${RV_UNWARP_OUT}/none.exr --mirror ${RV_UNWARP_MIRROR} --role up --mount 90 -o ${RV_UNWARP_OUT}/f.exr)
rv_cli_test(unwarp_bad_reflectance 1 "field '--mirror-reflectance'.*got '1\\.5'"
  NO_FILE ${RV_UNWARP_OUT}/g.exr
  COMMAND ${RVIEW} unwarp ${RV_UNWARP_OUT}/none.exr --mirror ${RV_UNWARP_MIRROR} --role up --mirror-reflectance 1.5
          -o ${RV_UNWARP_OUT}/g.exr)
rv_cli_test(unwarp_blind_spot_past_rim 1 "field '--blind-spot-deg'"
  NO_FILE ${RV_UNWARP_OUT}/h.exr
  COMMAND ${RVIEW} unwarp ${RV_UNWARP_OUT}/none.exr --mirror ${RV_UNWARP_MIRROR} --role up --blind-spot-deg 120
          -o ${RV_UNWARP_OUT}/h.exr)
# The library names the option's field (height, rim_zenith_deg); the command line names its
# flag (issue 23: cli_support's with_flag_names), by the field's name or by an alias.
rv_cli_test(unwarp_bad_margin_names_the_flag 1 "field '--rim-margin-deg': invalid unwarp option: expected 0 <= margin < rim angle"
  NO_FILE ${RV_UNWARP_OUT}/h2.exr
  COMMAND ${RVIEW} unwarp ${RV_UNWARP_OUT}/none.exr --mirror ${RV_UNWARP_MIRROR} --role up --rim-margin-deg 150
          -o ${RV_UNWARP_OUT}/h2.exr)
rv_cli_test(unwarp_bad_rim_names_the_flag 1 "field '--rim-deg': invalid unwarp option"
  NO_FILE ${RV_UNWARP_OUT}/h3.exr
  COMMAND ${RVIEW} unwarp ${RV_UNWARP_OUT}/none.exr --mirror ${RV_UNWARP_MIRROR} --role up --rim-deg 200
          -o ${RV_UNWARP_OUT}/h3.exr)
rv_cli_test(unwarp_missing_input 1 "none\\.exr"
  NO_FILE ${RV_UNWARP_OUT}/i.exr
  COMMAND ${RVIEW} unwarp ${RV_UNWARP_OUT}/none.exr --mirror ${RV_UNWARP_MIRROR} --role up --no-map-cache
          -o ${RV_UNWARP_OUT}/i.exr)
rv_cli_test(unwarp_bad_supersample 2 "supersample" COMMAND ${RVIEW} unwarp x.exr --mirror m.json --supersample 9 -o y.exr)
rv_cli_test(sphere_merge_missing 1 "sky\\.exr"
  NO_FILE ${RV_UNWARP_OUT}/merged.exr
  COMMAND ${RVIEW} sphere merge ${RV_UNWARP_OUT}/sky.exr ${RV_UNWARP_OUT}/ground.exr -o ${RV_UNWARP_OUT}/merged.exr)
rv_cli_test(sphere_picture_missing 1 "sphere\\.exr"
  NO_FILE ${RV_UNWARP_OUT}/sphere.png
  COMMAND ${RVIEW} sphere picture ${RV_UNWARP_OUT}/sphere.exr -o ${RV_UNWARP_OUT}/sphere.png)
rv_cli_test(unwarp_help 0 "latitude-longitude sphere map" COMMAND ${RVIEW} unwarp --help)
