# rview sun: command-line checks (included from tests/cli/CMakeLists.txt, which defines
# rv_cli_test and RVIEW). The good case is the SPA paper's example (Reda & Andreas 2004,
# Tables A5.1/A5.2): zenith 50.11162, azimuth 194.34024, incidence 25.18700, sunrise 06:12:43,
# transit 11:46:04, sunset 17:20:19 local. The paper's A.2 events are those of the UT day
# starting at 0h UT on the input date; at UTC−7 its sunset (00:20 UT) is that of the local
# evening before (the unit test checks it). rview reports the events of the local date, so
# its sunset is the same A.2 computation for the next UT day: 2003-10-17 17:18:51.
set(RV_SUN_PAPER --lat 39.742476 --lon -105.1786 --elevation 1830.14
    --time 2003-10-17T12:30:30-07:00 --pressure 820 --temperature 11 --delta-t 67)
rv_cli_test(sun_paper_zenith 0 "\"zenith_deg\": 50\\.1116(1[5-9]|2[0-4])"
  COMMAND ${RVIEW} --json sun ${RV_SUN_PAPER} --slope 30 --surface-azimuth -10)
rv_cli_test(sun_paper_azimuth 0 "\"azimuth_deg\": 194\\.3402(3[5-9]|4[0-4])"
  COMMAND ${RVIEW} --json sun ${RV_SUN_PAPER} --slope 30 --surface-azimuth -10)
rv_cli_test(sun_paper_incidence 0 "\"incidence_deg\": 25\\.18(69[5-9]|70[0-4])"
  COMMAND ${RVIEW} --json sun ${RV_SUN_PAPER} --slope 30 --surface-azimuth -10)
rv_cli_test(sun_paper_sunrise 0 "\"sunrise\": \"2003-10-17T06:12:43-07:00\""
  COMMAND ${RVIEW} --json sun ${RV_SUN_PAPER})
rv_cli_test(sun_paper_transit 0 "\"transit\": \"2003-10-17T11:46:04-07:00\""
  COMMAND ${RVIEW} --json sun ${RV_SUN_PAPER})
rv_cli_test(sun_paper_sunset 0 "\"sunset\": \"2003-10-17T17:18:5[0-2]-07:00\""
  COMMAND ${RVIEW} --json sun ${RV_SUN_PAPER})
rv_cli_test(sun_human 0 "sunrise 06:12:43, transit 11:46:04, sunset 17:18:5[0-2] \\(local time, UTC-07:00, on 2003-10-17\\)"
  COMMAND ${RVIEW} sun ${RV_SUN_PAPER})
# West of Greenwich in summer the sunset is after 0h UT of the next day; east of it, with
# +13:00, the sunrise is before 0h UT of the local date: each still on the local date.
rv_cli_test(sun_local_day_west 0 "\"sunset\": \"2026-06-21T21:13:0[0-9]-04:00\""
  COMMAND ${RVIEW} --json sun --lat 42.5128 --lon -83.0353 --elevation 155 --time 2026-06-21T10:30:00-04:00)
rv_cli_test(sun_local_day_east 0 "\"sunrise\": \"2014-12-31T05:59:0[0-9]\\+13:00\""
  COMMAND ${RVIEW} --json sun --lat -37.78 --lon 175.3 --elevation 0 --time 2014-12-31T16:00:00+13:00)
# Polar night: no sunrise or sunset (null), the sun below the horizon.
rv_cli_test(sun_polar_night 0 "\"sunrise\": null"
  COMMAND ${RVIEW} --json sun --lat 80 --lon 0 --elevation 0 --time 2024-12-21T12:00:00Z)
# Bad input: each names the option.
rv_cli_test(sun_malformed_lat 1 "field '--lat': malformed number.*got '39x'"
  COMMAND ${RVIEW} sun --lat 39x --lon 0 --elevation 0 --time 2024-06-01T12:00:00Z)
rv_cli_test(sun_nan_pressure 1 "field '--pressure': (non-finite|malformed)"
  COMMAND ${RVIEW} sun --lat 0 --lon 0 --elevation 0 --time 2024-06-01T12:00:00Z --pressure nan)
rv_cli_test(sun_lat_range 1 "field '--lat': .*expected -90 \\.\\.\\. 90 degrees, got 91"
  COMMAND ${RVIEW} sun --lat 91 --lon 0 --elevation 0 --time 2024-06-01T12:00:00Z)
rv_cli_test(sun_lon_range 1 "field '--lon': .*got -181"
  COMMAND ${RVIEW} sun --lat 0 --lon -181 --elevation 0 --time 2024-06-01T12:00:00Z)
rv_cli_test(sun_time_no_offset 1 "field '--time': malformed date-time \\(UTC offset missing"
  COMMAND ${RVIEW} sun --lat 0 --lon 0 --elevation 0 --time 2024-06-01T12:00:00)
rv_cli_test(sun_time_bad_day 1 "field '--time': malformed date-time \\(no such day"
  COMMAND ${RVIEW} sun --lat 0 --lon 0 --elevation 0 --time 2023-02-29T12:00:00Z)
rv_cli_test(sun_year_range 1 "field '--time': .*expected -2000 \\.\\.\\. 6000.*\\(year\\)"
  COMMAND ${RVIEW} sun --lat 0 --lon 0 --elevation 0 --time 7000-01-01T00:00:00Z)
rv_cli_test(sun_delta_t_range 1 "field '--delta-t': .*8000"
  COMMAND ${RVIEW} sun --lat 0 --lon 0 --elevation 0 --time 2024-06-01T12:00:00Z --delta-t 9000)
rv_cli_test(sun_azimuth_needs_slope 2 "--surface-azimuth requires --slope"
  COMMAND ${RVIEW} sun --lat 0 --lon 0 --elevation 0 --time 2024-06-01T12:00:00Z
          --surface-azimuth 10)
rv_cli_test(sun_missing_time 2 "--time is required"
  COMMAND ${RVIEW} sun --lat 0 --lon 0 --elevation 0)
