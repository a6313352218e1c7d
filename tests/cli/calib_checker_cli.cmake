# rview calib checker and rview validate colorchecker: command-line checks (included from
# tests/cli/CMakeLists.txt, which defines rv_cli_test, RVIEW and RV_CLI_OUT). A fixture
# photographs the virtual rig's at-range chart with the simulated sensor (rv_sim_chart) and
# runs the seed's Figure 5 test on it; the other cases reuse its chart.exr, irradiance.csv and
# corners.json, and `rview chart predict` images (exact patch values, no chart surround).
set(RV_CC_OUT ${RV_CLI_OUT}/checker)
add_test(NAME cli.validate_colorchecker_setup
         COMMAND sh -c "rm -rf '${RV_CC_OUT}' && mkdir -p '${RV_CC_OUT}/report' '${RV_CC_OUT}/report2' && \
'$<TARGET_FILE:rview>' chart predict -o '${RV_CC_OUT}/pred.exr' > /dev/null && \
'$<TARGET_FILE:rview>' chart predict -o '${RV_CC_OUT}/tiny.exr' --patch-px 1 --gap-px 1 > /dev/null && \
echo '{\"corners_px\": [[7.5,7.5],[287.5,7.5],[287.5,191.5],[7.5,191.5]]}' > '${RV_CC_OUT}/pred-corners.json' && \
echo '{\"corners_px\": [[7.5,7.5],[287.5,191.5],[287.5,7.5],[7.5,191.5]]}' > '${RV_CC_OUT}/bowtie.json' && \
echo '{\"corners_px\": [[7.5,7.5],' > '${RV_CC_OUT}/truncated.json' && \
echo '{\"schema\": \"rv.calib.radiometric/1\", \"inputs\": {\"camera_response\": \"nikon-d200\"}}' > '${RV_CC_OUT}/radiometric.json'")
set_tests_properties(cli.validate_colorchecker_setup PROPERTIES FIXTURES_SETUP rv_checker_inputs
                     ENVIRONMENT "RV_DATA_DIR=${RV_SOURCE_DATA_DIR}")

# The seed's Figure 5 test on the virtual rig: largest ΔE*ab of our render below 2 (0.30
# measured), the seed's unweighted formula reported beside it. It also leaves the simulated
# chart for the calib checker cases.
rv_cli_test(validate_colorchecker_simulated 0 "refined responses, weighted \\(ours\\) +[01]\\.[0-9]+ "
  COMMAND ${RVIEW} validate colorchecker --simulate ${RV_CC_OUT}/sim -o ${RV_CC_OUT}/validation.json
          --side-by-side ${RV_CC_OUT}/side-by-side.png)
set_tests_properties(cli.validate_colorchecker_simulated PROPERTIES FIXTURES_REQUIRED rv_checker_inputs
                     FIXTURES_SETUP rv_checker_sim)
rv_cli_test(validate_colorchecker_json 0 "\"largest_delta_e_ab\": [01]\\.[0-9]+"
  COMMAND ${RVIEW} --json validate colorchecker --simulate ${RV_CC_OUT}/sim2 --no-noise)
# Out of sample (issue 22, item 16): the virtual chart photographed with Ohta's spectra, the
# render and the refinement given BabelColor's. The two catalogues of the same chart differ by
# 3.39 ΔE*ab at most by colourimetry alone (no camera), a floor no render passes: the test
# fails (exit 1) and says so, with the in-sample refinement beside the leave-one-out one.
rv_cli_test(validate_colorchecker_independent_spectra 1 "photographed vs rendered spectra \\(no camera\\) +3\\.3[0-9]"
  COMMAND ${RVIEW} validate colorchecker --simulate ${RV_CC_OUT}/independent --photographed-reflectances colorchecker-ohta
          --reflectances colorchecker-babelcolor -o ${RV_CC_OUT}/independent.json)
rv_cli_test(validate_colorchecker_in_sample_row 0 "the same refined in sample \\(all patches\\) +0\\.[0-9]+ "
  COMMAND ${RVIEW} validate colorchecker --simulate ${RV_CC_OUT}/in-sample)
rv_cli_test(validate_colorchecker_no_input 2 "--photo or --simulate"
  COMMAND ${RVIEW} validate colorchecker)

# Detection (mcc) on the simulated photograph, all five fits and the OpenCV peer; the 3×3
# training mean ΔE00 is the photon-counting D70's theory, 1.11 (unit test), so 0.9–1.3.
rv_cli_test(calib_checker_detect 0 "linear-3x3/xyz-least-squares +(0\\.9|1\\.[0-2])[0-9]* "
  COMMAND ${RVIEW} calib checker ${RV_CC_OUT}/sim/chart.exr --illuminant ${RV_CC_OUT}/sim/irradiance.csv
          --reflectances colorchecker-ohta -o ${RV_CC_OUT}/colour.json --report-dir ${RV_CC_OUT}/report)
rv_cli_test(calib_checker_detect_all_patches 0 "chart: mcc detector \\(24 of 24 patches usable\\)"
  COMMAND ${RVIEW} calib checker ${RV_CC_OUT}/sim/chart.exr --illuminant ${RV_CC_OUT}/sim/irradiance.csv
          --reflectances colorchecker-ohta -o ${RV_CC_OUT}/colour3.json --no-peer)
rv_cli_test(calib_checker_peer 0 "opencv-ccm-3x3-ciede2000 +(0\\.9|1\\.[0-2])[0-9]* "
  COMMAND ${RVIEW} calib checker ${RV_CC_OUT}/sim/chart.exr --illuminant ${RV_CC_OUT}/sim/irradiance.csv
          --reflectances colorchecker-ohta -o ${RV_CC_OUT}/colour4.json)
rv_cli_test(calib_checker_json 0 "\"schema\": \"rv\\.calib\\.colour/1\""
  COMMAND ${RVIEW} --json calib checker ${RV_CC_OUT}/sim/chart.exr --corners ${RV_CC_OUT}/sim/corners.json
          --illuminant ${RV_CC_OUT}/sim/irradiance.csv --reflectances colorchecker-ohta -o ${RV_CC_OUT}/colour2.json)
# The same test from files, as for a field capture: photograph, measured irradiance, corners.
rv_cli_test(validate_colorchecker_photo 0 "refined responses, weighted \\(ours\\) +[01]\\.[0-9]+ "
  COMMAND ${RVIEW} validate colorchecker --photo ${RV_CC_OUT}/sim/chart.exr --irradiance ${RV_CC_OUT}/sim/irradiance.csv
          --reflectances colorchecker-ohta --corners ${RV_CC_OUT}/sim/corners.json)
# The report: the overlay, the per-patch table and (checked here) the ΔE00-per-patch plot.
rv_cli_test(calib_checker_report_files 0 "wrote .*report2/checker-delta-e\\.png"
  COMMAND ${RVIEW} calib checker ${RV_CC_OUT}/sim/chart.exr --corners ${RV_CC_OUT}/sim/corners.json
          --illuminant ${RV_CC_OUT}/sim/irradiance.csv --reflectances colorchecker-ohta
          -o ${RV_CC_OUT}/colour-report.json --report-dir ${RV_CC_OUT}/report2)
set_tests_properties(cli.calib_checker_report_files PROPERTIES FIXTURES_REQUIRED rv_checker_sim)
# The responses refined on the chart, written for calib sphere --camera-response: the file is
# reported, and it reads back as a band set (chart predict takes it as the camera).
rv_cli_test(calib_checker_refined_responses 0 "wrote .*refined\\.csv"
  COMMAND ${RVIEW} calib checker ${RV_CC_OUT}/sim/chart.exr --corners ${RV_CC_OUT}/sim/corners.json
          --illuminant ${RV_CC_OUT}/sim/irradiance.csv --reflectances colorchecker-ohta --no-peer
          --refined-responses ${RV_CC_OUT}/refined.csv -o ${RV_CC_OUT}/colour-refined.json)
set_tests_properties(cli.calib_checker_refined_responses PROPERTIES FIXTURES_REQUIRED rv_checker_sim
                     FIXTURES_SETUP rv_checker_refined)
rv_cli_test(calib_checker_refined_responses_read 0 "wrote .*refined-pred\\.exr"
  COMMAND ${RVIEW} chart predict --camera ${RV_CC_OUT}/refined.csv -o ${RV_CC_OUT}/refined-pred.exr)
set_tests_properties(cli.calib_checker_refined_responses_read PROPERTIES FIXTURES_REQUIRED rv_checker_refined)
set_tests_properties(cli.validate_colorchecker_photo cli.calib_checker_detect cli.calib_checker_detect_all_patches cli.calib_checker_peer
                     cli.calib_checker_json PROPERTIES FIXTURES_REQUIRED rv_checker_sim)

# Exact predicted patches (BabelColor × D65 × D70) at known corners: the 3×3 reaches the
# theory value for those curves (0.81 ΔE00 mean).
rv_cli_test(calib_checker_predicted_theory 0 "linear-3x3/xyz-least-squares +0\\.8[0-9]+ "
  COMMAND ${RVIEW} calib checker ${RV_CC_OUT}/pred.exr --corners ${RV_CC_OUT}/pred-corners.json -o ${RV_CC_OUT}/pred.json)
# --calib names the camera response (here D200) when --camera-response is not given.
rv_cli_test(calib_checker_calib_response 0 "\"camera_response\": \"nikon-d200\""
  COMMAND ${RVIEW} --json calib checker ${RV_CC_OUT}/pred.exr --corners ${RV_CC_OUT}/pred-corners.json
          --calib ${RV_CC_OUT}/radiometric.json --no-peer -o ${RV_CC_OUT}/pred-d200.json)
# No chart: a clear message asking for corners, and no output.
rv_cli_test(calib_checker_no_chart 1 "no (usable )?ColorChecker found.*the corners option"
  NO_FILE ${RV_CC_OUT}/tiny.json
  COMMAND ${RVIEW} calib checker ${RV_CC_OUT}/tiny.exr -o ${RV_CC_OUT}/tiny.json)
# A bow-tie corner file: the file is named.
rv_cli_test(calib_checker_bad_corners 1 "bowtie\\.json.*corners_px"
  NO_FILE ${RV_CC_OUT}/bad.json
  COMMAND ${RVIEW} calib checker ${RV_CC_OUT}/pred.exr --corners ${RV_CC_OUT}/bowtie.json -o ${RV_CC_OUT}/bad.json)
rv_cli_test(calib_checker_missing_image 1 "nope\\.exr"
  NO_FILE ${RV_CC_OUT}/missing.json
  COMMAND ${RVIEW} calib checker ${RV_CC_OUT}/nope.exr -o ${RV_CC_OUT}/missing.json)
rv_cli_test(calib_checker_bad_calib 1 "pred-corners\\.json.*rv\\.calib\\.radiometric/1"
  NO_FILE ${RV_CC_OUT}/badcal.json
  COMMAND ${RVIEW} calib checker ${RV_CC_OUT}/pred.exr --calib ${RV_CC_OUT}/pred-corners.json -o ${RV_CC_OUT}/badcal.json)
# A corner file cut short: the file and the line and column of the end are named.
rv_cli_test(calib_checker_truncated_corners 1 "truncated\\.json:[12]:[0-9]+"
  NO_FILE ${RV_CC_OUT}/trunc.json
  COMMAND ${RVIEW} calib checker ${RV_CC_OUT}/pred.exr --corners ${RV_CC_OUT}/truncated.json -o ${RV_CC_OUT}/trunc.json)
set_tests_properties(cli.validate_colorchecker_json cli.calib_checker_predicted_theory cli.calib_checker_calib_response cli.calib_checker_no_chart
                     cli.calib_checker_bad_corners cli.calib_checker_missing_image cli.calib_checker_bad_calib
                     cli.calib_checker_truncated_corners
                     PROPERTIES FIXTURES_REQUIRED rv_checker_inputs)
# Degenerate input (issue 22, item 14): corners on the photograph's background (no chart
# there) and the chart's corners given mirrored are refused, with what to check; no file.
add_test(NAME cli.calib_checker_bad_corners_setup
         COMMAND sh -c "echo '{\"corners_px\": [[4,4],[54,4],[54,40],[4,40]]}' > '${RV_CC_OUT}/background.json' && \
echo '{\"corners_px\": [[287.5,7.5],[7.5,7.5],[7.5,191.5],[287.5,191.5]]}' > '${RV_CC_OUT}/mirrored.json'")
set_tests_properties(cli.calib_checker_bad_corners_setup PROPERTIES FIXTURES_REQUIRED rv_checker_inputs
                     FIXTURES_SETUP rv_checker_bad_corners)
rv_cli_test(calib_checker_corners_no_chart 1 "do not look like a ColorChecker: check that the corners outline"
  NO_FILE ${RV_CC_OUT}/no-chart.json
  COMMAND ${RVIEW} calib checker ${RV_CC_OUT}/sim/chart.exr --corners ${RV_CC_OUT}/background.json
          --illuminant ${RV_CC_OUT}/sim/irradiance.csv -o ${RV_CC_OUT}/no-chart.json)
set_tests_properties(cli.calib_checker_corners_no_chart PROPERTIES FIXTURES_REQUIRED "rv_checker_sim;rv_checker_bad_corners")
rv_cli_test(calib_checker_mirrored_corners 1 "field '--corners': .*got r = -"
  NO_FILE ${RV_CC_OUT}/mirrored-out.json
  COMMAND ${RVIEW} calib checker ${RV_CC_OUT}/pred.exr --corners ${RV_CC_OUT}/mirrored.json
          -o ${RV_CC_OUT}/mirrored-out.json)
set_tests_properties(cli.calib_checker_mirrored_corners PROPERTIES FIXTURES_REQUIRED rv_checker_bad_corners)
