# rview clear-sky spectrum: command-line checks (included from tests/cli/CMakeLists.txt).
# The good case is the SPECTRL2 reference case of tests/data/spectrl2-example-spectra.csv
# (its README inputs); the unit tests check it per wavelength to 1e-5. Its integrals over
# 300–4000 nm (trapezoid on the 122 wavelengths): direct normal 908.09, global 708.49 W m⁻².
set(RV_CLEAR_SKY_REFERENCE --zenith 47.912086486816406 --aoi 47.91208648681641 --tilt 0
    --albedo 0.2 --pressure 1013 --ozone 0.344 --water 1.42 --turbidity 0.1 --day-of-year 75
    --air-mass 1.4899535986910446)
rv_cli_test(clear_sky_reference_direct 0 "\"direct_normal\": 908\\.0[89]"
  COMMAND ${RVIEW} --json clear-sky spectrum ${RV_CLEAR_SKY_REFERENCE})
rv_cli_test(clear_sky_reference_global 0 "\"global_on_plane\": 708\\.4[89]"
  COMMAND ${RVIEW} --json clear-sky spectrum ${RV_CLEAR_SKY_REFERENCE})
rv_cli_test(clear_sky_csv 0 "spectra written to"
  COMMAND ${RVIEW} clear-sky spectrum ${RV_CLEAR_SKY_REFERENCE} -o ${RV_CLI_OUT}/clear-sky.csv)
rv_cli_test(clear_sky_met 0 "\"precipitable_water_source\": \"gueymard94 from temperature and humidity\""
  COMMAND ${RVIEW} --json clear-sky spectrum --zenith 30 --ozone 0.3 --turbidity 0.1
          --day-of-year 172 --temperature 20 --humidity 30 -o ${RV_CLI_OUT}/clear-sky-met.csv)
# Gueymard (1994) at 20 °C and 30 %: 1.1204 cm (pvlib's test value 1.12040963).
rv_cli_test(clear_sky_met_water 0 "\"precipitable_water_cm\": 1\\.120409"
  COMMAND ${RVIEW} --json clear-sky spectrum --zenith 30 --ozone 0.3 --turbidity 0.1
          --day-of-year 172 --temperature 20 --humidity 30 -o ${RV_CLI_OUT}/clear-sky-met2.csv)
rv_cli_test(clear_sky_below_horizon 0 "\"sun_below_horizon\": true"
  COMMAND ${RVIEW} --json clear-sky spectrum --zenith 95 --ozone 0.3 --turbidity 0.1
          --day-of-year 172 --water 1)
rv_cli_test(clear_sky_grazing 0 "\"relative_air_mass\": 26\\.310"
  COMMAND ${RVIEW} --json clear-sky spectrum --zenith 89 --ozone 0.3 --turbidity 0.1
          --day-of-year 172 --water 1 -o ${RV_CLI_OUT}/clear-sky-89.csv)
# Bad input.
rv_cli_test(clear_sky_pressure_in_pa 1 "field '--pressure': SPECTRL2 input out of range"
  COMMAND ${RVIEW} clear-sky spectrum --zenith 30 --ozone 0.3 --turbidity 0.1 --day-of-year 172
          --water 1 --pressure 101300)
rv_cli_test(clear_sky_bad_humidity 1 "field '--humidity': out of range: expected 0 \\.\\.\\. 100 %"
  COMMAND ${RVIEW} clear-sky spectrum --zenith 30 --ozone 0.3 --turbidity 0.1 --day-of-year 172
          --temperature 20 --humidity 130)
rv_cli_test(clear_sky_bad_day 1 "field '--day-of-year': bad day of year: expected a whole day"
  COMMAND ${RVIEW} clear-sky spectrum --zenith 30 --ozone 0.3 --turbidity 0.1 --day-of-year 17.5
          --water 1)
rv_cli_test(clear_sky_malformed_zenith 1 "field '--zenith': malformed number"
  COMMAND ${RVIEW} clear-sky spectrum --zenith 30x --ozone 0.3 --turbidity 0.1 --day-of-year 172
          --water 1)
rv_cli_test(clear_sky_no_water 2 "--water or --temperature with --humidity is required"
  COMMAND ${RVIEW} clear-sky spectrum --zenith 30 --ozone 0.3 --turbidity 0.1 --day-of-year 172)
rv_cli_test(clear_sky_humidity_alone 2 "--humidity requires --temperature"
  COMMAND ${RVIEW} clear-sky spectrum --zenith 30 --ozone 0.3 --turbidity 0.1 --day-of-year 172
          --humidity 40)
rv_cli_test(clear_sky_water_and_met 2 "excludes"
  COMMAND ${RVIEW} clear-sky spectrum --zenith 30 --ozone 0.3 --turbidity 0.1 --day-of-year 172
          --water 1 --temperature 20 --humidity 40)
rv_cli_test(clear_sky_bad_dir 1 "does not exist|cannot" NO_FILE ${RV_CLI_OUT}/missing/sky.csv
  COMMAND ${RVIEW} clear-sky spectrum --zenith 30 --ozone 0.3 --turbidity 0.1 --day-of-year 172
          --water 1 -o ${RV_CLI_OUT}/missing/sky.csv)
