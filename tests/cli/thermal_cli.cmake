# rview thermal: command-line checks (included from tests/cli/CMakeLists.txt, which defines
# rv_cli_test and RVIEW). 8–12 µm at 300 K is 38.5004239333 W m⁻² sr⁻¹ (the library agrees
# with long-double quadrature to 1e-12 in tests/unit/thermal; a 20000-panel midpoint rule
# gives 38.50042394).
rv_cli_test(thermal_radiance_300k 0 "\"radiance_w_m2_sr\": 38\\.50042393"
  COMMAND ${RVIEW} --json thermal radiance --band 8:12um --temperature 300K)
rv_cli_test(thermal_radiance_nm 0 "\"radiance_w_m2_sr\": 38\\.50042393"
  COMMAND ${RVIEW} --json thermal radiance --band 8000:12000nm --temperature 300K)
rv_cli_test(thermal_radiance_human 0 "blackbody at 300 K, 8-12 um: 38\\.50042393"
  COMMAND ${RVIEW} thermal radiance --band 8:12um --temperature 300K)
rv_cli_test(thermal_temperature_300k 0 "\"temperature_k\": (300\\.0,?$|300\\.00000000000|299\\.99999999999)"
  COMMAND ${RVIEW} --json thermal temperature --band 8:12um --radiance 38.500423933347605)
# 1 K in 3–5 µm: e^-2873, below the smallest double: zero, flagged, with its log.
rv_cli_test(thermal_radiance_underflow 0 "\"log_radiance\": -2873\\.35964963"
  COMMAND ${RVIEW} --json thermal radiance --band 3:5um --temperature 1K)
rv_cli_test(thermal_radiance_underflow_flag 0 "\"underflow\": true"
  COMMAND ${RVIEW} --json thermal radiance --band 3:5um --temperature 1K)
rv_cli_test(thermal_temperature_from_log 0 "\"temperature_k\": (1\\.0,?$|1\\.00000000000|0\\.99999999999)"
  COMMAND ${RVIEW} --json thermal temperature --band 3:5um --log-radiance -2873.3596496313348)
# Bad input: each names the option and what was expected.
rv_cli_test(thermal_band_no_unit 1 "field '--band': malformed band: expected LO:HI with a unit"
  COMMAND ${RVIEW} thermal radiance --band 8:12 --temperature 300K)
rv_cli_test(thermal_band_dash 1 "field '--band': malformed band.*got '8-12um'"
  COMMAND ${RVIEW} thermal radiance --band 8-12um --temperature 300K)
rv_cli_test(thermal_band_reversed 1 "field '--band': bad band limits: expected 0 < LO < HI"
  COMMAND ${RVIEW} thermal radiance --band 12:8um --temperature 300K)
rv_cli_test(thermal_band_number 1 "field '--band': malformed number"
  COMMAND ${RVIEW} thermal radiance --band 8:x12um --temperature 300K)
rv_cli_test(thermal_temperature_no_unit 1 "field '--temperature': malformed temperature: expected a temperature in kelvin with its unit, e.g. 300K, got '300'"
  COMMAND ${RVIEW} thermal radiance --band 8:12um --temperature 300)
rv_cli_test(thermal_temperature_celsius 1 "field '--temperature': malformed temperature.*got '27C'"
  COMMAND ${RVIEW} thermal radiance --band 8:12um --temperature 27C)
rv_cli_test(thermal_temperature_negative 1 "field '--temperature': temperature out of range"
  COMMAND ${RVIEW} thermal radiance --band 8:12um --temperature -5K)
rv_cli_test(thermal_radiance_zero 1 "field '--radiance': no brightness temperature: expected a positive finite band radiance, got 0"
  COMMAND ${RVIEW} thermal temperature --band 8:12um --radiance 0)
rv_cli_test(thermal_radiance_too_bright 1 "field '--radiance': band radiance outside the temperature range"
  COMMAND ${RVIEW} thermal temperature --band 8:12um --radiance 1e30)
rv_cli_test(thermal_radiance_nan 1 "field '--radiance': (non-finite|malformed)"
  COMMAND ${RVIEW} thermal temperature --band 8:12um --radiance nan)
rv_cli_test(thermal_radiance_missing 2 "--radiance or --log-radiance is required"
  COMMAND ${RVIEW} thermal temperature --band 8:12um)
rv_cli_test(thermal_radiance_both 2 "excludes"
  COMMAND ${RVIEW} thermal temperature --band 8:12um --radiance 1 --log-radiance 0)
rv_cli_test(thermal_needs_subcommand 2 "subcommand"
  COMMAND ${RVIEW} thermal)
