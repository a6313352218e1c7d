# rview calib sphere and rview apply-calib: command-line checks (included from
# tests/cli/CMakeLists.txt, which defines rv_cli_test, RVIEW and RV_CLI_OUT). A small virtual-rig
# sphere series (120 × 80 photosites, two source levels, 5 exposures × 2 frames + darks) is
# simulated by a fixture; its certificate is written from CIE illuminant A scaled to the set
# radiance at 560 nm (what the lab's certificate would say), never from truth/.
set(RV_SPH_OUT ${RV_CLI_OUT}/sphere)
set(RV_SPH_A ${PROJECT_SOURCE_DIR}/calib/data/spectra/cie-illuminant-a.csv)
add_test(NAME cli.calib_sphere_setup
         COMMAND sh -c "rm -rf '${RV_SPH_OUT}' && mkdir -p '${RV_SPH_OUT}/report' && \
'$<TARGET_FILE:rview>' simulate sphere --rig '${PROJECT_SOURCE_DIR}/rigs/sim.toml' --out '${RV_SPH_OUT}/sim' \
--scale 0.04 --levels 6e-6 2.4e-5 --no-previews > /dev/null && \
awk -F, 'NR == 1 { print \"wavelength_nm,low,high\"; next } { printf \"%s,%.9g,%.9g\\n\", $1, $2 * 6e-6 / 100, $2 * 2.4e-5 / 100 }' \
'${RV_SPH_A}' > '${RV_SPH_OUT}/cert.csv' && \
for i in 0 1 2 3 4 5 6 7 8 9; do echo sphere-$i.dng,low; echo sphere-1$i.dng,high; done > '${RV_SPH_OUT}/settings.csv'")
set_tests_properties(cli.calib_sphere_setup PROPERTIES FIXTURES_SETUP rv_sphere_series
                     ENVIRONMENT "RV_DATA_DIR=${RV_SOURCE_DATA_DIR}")

rv_cli_test(calib_sphere_good 0 "channel g: responsivity [0-9.e+]+ ± [0-9.e+]+ DN/s per W m-2 sr-1 nm-1 \\(0\\.0[0-9]+ %\\)"
  COMMAND ${RVIEW} calib sphere --series ${RV_SPH_OUT}/sim --source ${RV_SPH_OUT}/cert.csv
          --settings ${RV_SPH_OUT}/settings.csv --camera-response nikon-d70 -o ${RV_SPH_OUT}/calib.json --flat-field ${RV_SPH_OUT}/flat.exr
          --report-dir ${RV_SPH_OUT}/report)
rv_cli_test(calib_sphere_good_json 0 "\"schema\": \"rv\\.calib\\.radiometric/1\""
  COMMAND ${RVIEW} --json calib sphere --series ${RV_SPH_OUT}/sim --source ${RV_SPH_OUT}/cert.csv
          --settings ${RV_SPH_OUT}/settings.csv --camera-response nikon-d70 -o ${RV_SPH_OUT}/calib2.json)
set_tests_properties(cli.calib_sphere_good PROPERTIES FIXTURES_REQUIRED rv_sphere_series
                     FIXTURES_SETUP rv_sphere_calib)
set_tests_properties(cli.calib_sphere_good_json PROPERTIES FIXTURES_REQUIRED rv_sphere_series)

# Certificates with a gap and with NaN: exit 1, the message names the file and the line, and
# no calibration is written.
set(RV_SPH_GAP "wavelength_nm,lamp\n")
set(RV_SPH_NAN "wavelength_nm,lamp\n")
foreach(w RANGE 300 1100 10)
  if(w LESS 600 OR w GREATER 640)
    string(APPEND RV_SPH_GAP "${w},0.01\n")
  endif()
  if(w EQUAL 350)
    string(APPEND RV_SPH_NAN "${w},NaN\n")
  else()
    string(APPEND RV_SPH_NAN "${w},0.01\n")
  endif()
endforeach()
file(WRITE ${RV_CLI_OUT}/sphere-gap.csv "${RV_SPH_GAP}")
file(WRITE ${RV_CLI_OUT}/sphere-nan.csv "${RV_SPH_NAN}")
rv_cli_test(calib_sphere_cert_gap 1 "sphere-gap\\.csv:32:.*gap"
  NO_FILE ${RV_SPH_OUT}/gap.json
  COMMAND ${RVIEW} calib sphere --series ${RV_SPH_OUT}/sim --source ${RV_CLI_OUT}/sphere-gap.csv
          --camera-response nikon-d70 -o ${RV_SPH_OUT}/gap.json)
# 350 nm is data row 6, line 7 (after the header).
rv_cli_test(calib_sphere_cert_nan 1 "sphere-nan\\.csv:7:"
  NO_FILE ${RV_SPH_OUT}/nan.json
  COMMAND ${RVIEW} calib sphere --series ${RV_SPH_OUT}/sim --source ${RV_CLI_OUT}/sphere-nan.csv
          --camera-response nikon-d70 -o ${RV_SPH_OUT}/nan.json)
# A missing --report-dir is refused before any decoding or fitting, as by the other calib
# commands, and not created behind a misspelt path.
rv_cli_test(calib_sphere_missing_report_dir 1 "no-such-report: field '--report-dir': report directory does not exist"
  NO_FILE ${RV_SPH_OUT}/no-such-report
  COMMAND ${RVIEW} calib sphere --series ${RV_SPH_OUT}/sim --source ${RV_SPH_OUT}/cert.csv
          --camera-response nikon-d70 -o ${RV_SPH_OUT}/no-report.json --report-dir ${RV_SPH_OUT}/no-such-report)
rv_cli_test(calib_ptc_missing_report_dir 1 "field '--report-dir': report directory does not exist"
  COMMAND ${RVIEW} calib ptc --stats ${RV_SPH_OUT}/none.csv -o ${RV_SPH_OUT}/ptc.json --report-dir ${RV_SPH_OUT}/no-such-report)
rv_cli_test(calib_sphere_missing_series 1 "nope: field '--series'.*series directory does not exist"
  NO_FILE ${RV_SPH_OUT}/missing.json
  COMMAND ${RVIEW} calib sphere --series ${RV_SPH_OUT}/nope --source ${RV_SPH_OUT}/cert.csv
          --camera-response nikon-d70 -o ${RV_SPH_OUT}/missing.json)
set_tests_properties(cli.calib_sphere_cert_gap cli.calib_sphere_cert_nan cli.calib_sphere_missing_series PROPERTIES
                     FIXTURES_REQUIRED rv_sphere_series)

# apply-calib: a lit frame (sphere-14.dng: the high level at 1/60 s, unsaturated), with the model and with the
# flat-field map; the mean green radiance is the certificate's band radiance (1.9148e-05
# W m-2 sr-1 nm-1 for nikon-d70 g at 2.4e-5 at 560 nm) to 4 digits.
rv_cli_test(apply_calib_good 0 "band G1: mean 1\\.91[45][0-9]*e-05 ± "
  COMMAND ${RVIEW} apply-calib ${RV_SPH_OUT}/sim/raw/sphere-14.dng --calib ${RV_SPH_OUT}/calib.json
          -o ${RV_SPH_OUT}/radiance.exr)
rv_cli_test(apply_calib_flat 0 "\"saturated_photosites\": 0"
  COMMAND ${RVIEW} --json apply-calib ${RV_SPH_OUT}/sim/raw/sphere-14.dng --calib ${RV_SPH_OUT}/calib.json
          --flat-field ${RV_SPH_OUT}/flat.exr -o ${RV_SPH_OUT}/radiance-flat.exr)
file(WRITE ${RV_CLI_OUT}/bad-calib.json "{\"schema\": \"rv.calib.radiometric/1\", \"sensor\": {\"width\": 120}}\n")
rv_cli_test(apply_calib_bad_calib 1 "bad-calib\\.json: field 'sensor\\.height'"
  NO_FILE ${RV_SPH_OUT}/bad.exr
  COMMAND ${RVIEW} apply-calib ${RV_SPH_OUT}/sim/raw/sphere-14.dng --calib ${RV_CLI_OUT}/bad-calib.json
          -o ${RV_SPH_OUT}/bad.exr)
file(WRITE ${RV_CLI_OUT}/not-json.json "{ this is not json\n")
rv_cli_test(apply_calib_not_json 1 "not-json\\.json: field '--calib'.*malformed calibration file"
  NO_FILE ${RV_SPH_OUT}/bad2.exr
  COMMAND ${RVIEW} apply-calib ${RV_SPH_OUT}/sim/raw/sphere-14.dng --calib ${RV_CLI_OUT}/not-json.json
          -o ${RV_SPH_OUT}/bad2.exr)
rv_cli_test(apply_calib_bad_flat 1 "not-an-exr\\.exr"
  NO_FILE ${RV_SPH_OUT}/bad3.exr
  COMMAND ${RVIEW} apply-calib ${RV_SPH_OUT}/sim/raw/sphere-14.dng --calib ${RV_SPH_OUT}/calib.json
          --flat-field ${RV_CLI_OUT}/not-an-exr.exr -o ${RV_SPH_OUT}/bad3.exr)
set_tests_properties(cli.apply_calib_good cli.apply_calib_flat cli.apply_calib_bad_calib cli.apply_calib_not_json
                     cli.apply_calib_bad_flat PROPERTIES FIXTURES_REQUIRED "rv_sphere_series;rv_sphere_calib")
