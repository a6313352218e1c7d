# rview calib ptc: command-line checks (included from tests/cli/CMakeLists.txt, which defines
# rv_cli_test and RVIEW). The good series is the EMVA 1288 linear model written out by hand:
# K = 0.5 DN/e, σ²_y.dark = 2 DN² (σ_d = √(2 − 1/12)/0.5 = 2.769 e), dark level 50 DN,
# η = 0.5, 100 e per ms, the ADC clipping at 2000 e (the last two steps saturated).
set(RV_PTC_OUT ${RV_CLI_OUT}/ptc)
file(MAKE_DIRECTORY ${RV_PTC_OUT}/report)
file(WRITE ${RV_PTC_OUT}/good.csv "exposure_s,photons_per_pixel,mean_bright_dn,var_bright_dn2,mean_dark_dn,var_dark_dn2\n0.001,200,100,27,50,2\n0.002,400,150,52,50,2\n0.003,600,200,77,50,2\n0.004,800,250,102,50,2\n0.005,1000,300,127,50,2\n0.006,1200,350,152,50,2\n0.007,1400,400,177,50,2\n0.008,1600,450,202,50,2\n0.009,1800,500,227,50,2\n0.01,2000,550,252,50,2\n0.011,2200,600,277,50,2\n0.012,2400,650,302,50,2\n0.013,2600,700,327,50,2\n0.014,2800,750,352,50,2\n0.015,3000,800,377,50,2\n0.016,3200,850,402,50,2\n0.017,3400,900,427,50,2\n0.018,3600,950,452,50,2\n0.019,3800,1000,477,50,2\n0.02,4000,1050,502,50,2\n0.021,4200,1050,0,50,2\n0.022,4400,1050,0,50,2\n")
rv_cli_test(calib_ptc_good 0 "K +0\\.5 ± "
  COMMAND ${RVIEW} calib ptc --stats ${RV_PTC_OUT}/good.csv -o ${RV_PTC_OUT}/good.json
          --report-dir ${RV_PTC_OUT}/report)
rv_cli_test(calib_ptc_good_json 0 "\"schema\": \"rv\\.calib\\.ptc\""
  COMMAND ${RVIEW} --json calib ptc --stats ${RV_PTC_OUT}/good.csv -o ${RV_PTC_OUT}/good2.json)
rv_cli_test(calib_ptc_good_dark_noise 0 "dark noise +2\\.7688"
  COMMAND ${RVIEW} calib ptc --stats ${RV_PTC_OUT}/good.csv -o ${RV_PTC_OUT}/good3.json)
# Bad input: nothing is written.
file(WRITE ${RV_PTC_OUT}/missing.csv "exposure_s,photons_per_pixel,mean_bright_dn,var_bright_dn2,mean_dark_dn\n0.01,1,60,3,50\n")
rv_cli_test(calib_ptc_missing_column 1 "missing.csv:1: field 'var_dark_dn2': bad header: missing column"
  NO_FILE ${RV_PTC_OUT}/missing.json
  COMMAND ${RVIEW} calib ptc --stats ${RV_PTC_OUT}/missing.csv -o ${RV_PTC_OUT}/missing.json)
file(WRITE ${RV_PTC_OUT}/nan.csv "exposure_s,photons_per_pixel,mean_bright_dn,var_bright_dn2,mean_dark_dn,var_dark_dn2\n0.01,1,NaN,3,50,2\n")
rv_cli_test(calib_ptc_nan 1 "nan.csv:2: field 'mean_bright_dn': (non-finite|malformed)"
  NO_FILE ${RV_PTC_OUT}/nan.json
  COMMAND ${RVIEW} calib ptc --stats ${RV_PTC_OUT}/nan.csv -o ${RV_PTC_OUT}/nan.json)
# One exposure time, one step: the parameters are unidentifiable (null with the reason).
file(WRITE ${RV_PTC_OUT}/one.csv "exposure_s,photons_per_pixel,mean_bright_dn,var_bright_dn2,mean_dark_dn,var_dark_dn2\n0.001,200,100,27,50,2\n")
# K unidentifiable: the results with the reasons are written, and the exit status is 1.
rv_cli_test(calib_ptc_one_step 1 "K is unidentifiable in channel [a-z]+: 1 step"
  COMMAND ${RVIEW} calib ptc --stats ${RV_PTC_OUT}/one.csv -o ${RV_PTC_OUT}/one.json)
rv_cli_test(calib_ptc_one_step_json 1 "\"unidentifiable\": true"
  COMMAND ${RVIEW} --json calib ptc --stats ${RV_PTC_OUT}/one.csv -o ${RV_PTC_OUT}/one2.json)
# One exposure time, many levels, no photon counts: K yes, linearity unidentifiable.
file(WRITE ${RV_PTC_OUT}/same.csv "exposure_s,photons_per_pixel,mean_bright_dn,var_bright_dn2,mean_dark_dn,var_dark_dn2\n0.01,,100,27,50,2\n0.01,,150,52,50,2\n0.01,,200,77,50,2\n0.01,,250,102,50,2\n0.01,,300,127,50,2\n0.01,,350,152,50,2\n0.01,,400,177,50,2\n0.01,,450,202,50,2\n0.01,,500,227,50,2\n0.01,,550,252,50,2\n0.01,,600,277,50,2\n0.01,,650,302,50,2\n0.01,,700,327,50,2\n0.01,,750,352,50,2\n0.01,,800,377,50,2\n0.01,,850,402,50,2\n0.01,,900,427,50,2\n0.01,,950,452,50,2\n0.01,,1000,477,50,2\n0.01,,1050,502,50,2\n0.01,,1050,0,50,2\n0.01,,1050,0,50,2\n")
rv_cli_test(calib_ptc_one_exposure 0 "LE +unidentifiable \\(all steps share one exposure time"
  COMMAND ${RVIEW} calib ptc --stats ${RV_PTC_OUT}/same.csv -o ${RV_PTC_OUT}/same.json)
rv_cli_test(calib_ptc_no_input 2 "--series or --stats"
  COMMAND ${RVIEW} calib ptc -o ${RV_PTC_OUT}/x.json)
rv_cli_test(calib_ptc_both_inputs 2 "excludes"
  COMMAND ${RVIEW} calib ptc --stats a.csv --series b -o ${RV_PTC_OUT}/x.json)
rv_cli_test(calib_ptc_missing_series 1 "series directory does not exist"
  COMMAND ${RVIEW} calib ptc --series ${RV_PTC_OUT}/nope -o ${RV_PTC_OUT}/x.json)
# Physically impossible statistics (issue 22, item 13): one signal, variances rising. K
# cannot be a slope at one signal: refused with the reason, exit 1.
file(WRITE ${RV_PTC_OUT}/constant.csv "exposure_s,photons_per_pixel,mean_bright_dn,var_bright_dn2,mean_dark_dn,var_dark_dn2\n0.001,200,600,100,50,2\n0.002,400,600,150,50,2\n0.003,600,600,200,50,2\n0.004,800,600,250,50,2\n0.005,1000,600,300,50,2\n")
rv_cli_test(calib_ptc_constant_mean 1 "K is unidentifiable in channel [a-z]+: the signal .* does not vary over the fit range"
  COMMAND ${RVIEW} calib ptc --stats ${RV_PTC_OUT}/constant.csv -o ${RV_PTC_OUT}/constant.json)
# Values no sensor can give are refused by field and line before any fit (no solver lines).
file(WRITE ${RV_PTC_OUT}/huge.csv "exposure_s,photons_per_pixel,mean_bright_dn,var_bright_dn2,mean_dark_dn,var_dark_dn2\n0.001,200,1e300,27,50,2\n0.002,400,150,52,50,2\n0.003,600,200,77,50,2\n")
rv_cli_test(calib_ptc_huge 1 "mean_dn.*2³² DN"
  NO_FILE ${RV_PTC_OUT}/huge.json
  COMMAND ${RVIEW} calib ptc --stats ${RV_PTC_OUT}/huge.csv -o ${RV_PTC_OUT}/huge.json)
# The linearity error is read off the data: printed without a ± (no σ = 0).
rv_cli_test(calib_ptc_no_zero_sigma 0 "LE .* % \\(no uncertainty estimate\\)"
  COMMAND ${RVIEW} calib ptc --stats ${RV_PTC_OUT}/good.csv -o ${RV_PTC_OUT}/good4.json)
