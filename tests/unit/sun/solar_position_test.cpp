// The SPA against its published test case (Reda & Andreas 2004, NREL/TP-560-34302 rev. 2008,
// Table A5.1 inputs, Table A5.2 outputs) and against the Julian-day examples of Table A4.1.
#include <doctest/doctest.h>

#include <cmath>

#include "rv/sun/solar_position.hpp"

namespace {

using rv::sun::SolarPositionInput;

// Table A5.1: Golden, Colorado, 17 October 2003, 12:30:30 local standard time (UTC−7).
SolarPositionInput paper_input() {
  SolarPositionInput in;
  in.year = 2003;
  in.month = 10;
  in.day = 17;
  in.hour = 12;
  in.minute = 30;
  in.second = 30;
  in.timezone_h = -7.0;
  in.delta_ut1_s = 0.0;
  in.delta_t_s = 67.0;
  in.latitude_deg = 39.742476;
  in.longitude_deg = -105.1786;
  in.elevation_m = 1830.14;
  in.pressure_hpa = 820.0;
  in.temperature_c = 11.0;
  in.surface_slope_deg = 30.0;
  in.surface_azimuth_rotation_deg = -10.0;
  in.atmospheric_refraction_deg = 0.5667;
  return in;
}

// h:m:s of a time in hours, truncated as the paper's tester prints it.
struct Hms {
  int h, m, s;
};
Hms to_hms(double hours) {
  const int total_s = static_cast<int>(std::floor(hours * 3600.0));
  return {total_s / 3600, (total_s / 60) % 60, total_s % 60};
}

// Tolerances are half a unit in the last digit the paper prints.
void check_close(double value, double expected, double half_unit, const char* name) {
  INFO(name << " = " << value << ", paper " << expected);
  CHECK(std::abs(value - expected) <= half_unit);
}

}  // namespace

TEST_CASE("paper example (Table A5.2): time and Earth heliocentric position") {
  const auto sun = rv::sun::solar_position(paper_input());
  check_close(sun.julian_day, 2452930.312847, 5e-7, "JD");
  check_close(sun.heliocentric_longitude_deg, 24.0182616917, 5e-11, "L");
  check_close(sun.heliocentric_latitude_deg, -0.0001011219, 5e-11, "B");
  check_close(sun.earth_sun_distance_au, 0.9965422974, 5e-11, "R");
}

TEST_CASE("paper example (Table A5.2): nutation, obliquity, hour angle, declination") {
  const auto sun = rv::sun::solar_position(paper_input());
  check_close(sun.nutation_longitude_deg, -0.00399840, 5e-9, "delta psi");
  check_close(sun.nutation_obliquity_deg, 0.00166657, 5e-9, "delta epsilon");
  check_close(sun.true_obliquity_deg, 23.440465, 5e-7, "epsilon");
  check_close(sun.observer_hour_angle_deg, 11.105902, 5e-7, "H");
  check_close(sun.declination_deg, -9.316179, 5e-7, "topocentric declination");
}

TEST_CASE("paper example (Table A5.2): zenith, azimuth, incidence") {
  const auto sun = rv::sun::solar_position(paper_input());
  check_close(sun.zenith_deg, 50.11162, 5e-6, "zenith");
  check_close(sun.azimuth_deg, 194.34024, 5e-6, "azimuth");
  check_close(sun.incidence_deg, 25.18700, 5e-6, "incidence");
  CHECK(sun.refraction_applied);
  CHECK(sun.elevation_deg == doctest::Approx(90.0 - sun.zenith_deg).epsilon(1e-14));
}

TEST_CASE("paper example (Table A5.2): sunrise 06:12:43, transit 11:46:04, sunset 17:20:19") {
  const auto sun = rv::sun::solar_position(paper_input());
  REQUIRE(sun.sunrise_h.has_value());
  REQUIRE(sun.transit_h.has_value());
  REQUIRE(sun.sunset_h.has_value());
  const Hms rise = to_hms(*sun.sunrise_h);
  const Hms transit = to_hms(*sun.transit_h);
  const Hms set = to_hms(*sun.sunset_h);
  CHECK(rise.h == 6);
  CHECK(rise.m == 12);
  CHECK(rise.s == 43);
  CHECK(transit.h == 11);
  CHECK(transit.m == 46);
  CHECK(transit.s == 4);
  CHECK(set.h == 17);
  CHECK(set.m == 20);
  CHECK(set.s == 19);
}

TEST_CASE("paper example: equation of time, distance and angular radius") {
  const auto sun = rv::sun::solar_position(paper_input());
  // Mid-October the equation of time is near its +14 to +15 minute maximum (early November
  // +16.4); the apparent noon 11:46:04 local at 105.1786° W (mean noon 12:00:42.9 at UTC−7)
  // fixes it to 14.6 minutes to within the transit's own second.
  const double mean_noon_h = 12.0 - (-105.1786 / 15.0 - -7.0);
  CHECK(sun.equation_of_time_min ==
        doctest::Approx((mean_noon_h - *sun.transit_h) * 60.0).epsilon(2e-3));
  // 695,700 km at 0.9965423 AU: 959.63″ × (1/0.9965423)… computed independently here.
  const double expected_deg =
      std::asin(6.957e8 / (0.9965422974 * 1.495978707e11)) * 180.0 / 3.14159265358979323846;
  CHECK(sun.sun_angular_radius_deg == doctest::Approx(expected_deg).epsilon(1e-9));
  CHECK(sun.sun_angular_radius_deg == doctest::Approx(0.2675).epsilon(1e-3));
}

TEST_CASE("Julian day: the examples of Table A4.1 (Meeus), Julian and Gregorian calendars") {
  struct Case {
    int year, month, day, hour, minute;
    double jd;
  };
  // Day fractions of the table written as hours and minutes (e.g. 837 April 10.3 = 07:12).
  const Case cases[] = {
      {2000, 1, 1, 12, 0, 2451545.0},
      {1999, 1, 1, 0, 0, 2451179.5},
      {1987, 1, 27, 0, 0, 2446822.5},
      {1987, 6, 19, 12, 0, 2446966.0},
      {1988, 1, 27, 0, 0, 2447187.5},
      {1988, 6, 19, 12, 0, 2447332.0},
      {1900, 1, 1, 0, 0, 2415020.5},
      {1600, 1, 1, 0, 0, 2305447.5},
      {1600, 12, 31, 0, 0, 2305812.5},
      {837, 4, 10, 7, 12, 2026871.8},
      {-123, 12, 31, 0, 0, 1676496.5},
      {-122, 1, 1, 0, 0, 1676497.5},
      {-1000, 7, 12, 12, 0, 1356001.0},
      {-1000, 2, 29, 0, 0, 1355866.5},
      {-1001, 8, 17, 21, 36, 1355671.4},
      // The Gregorian reform: Thursday 4 October 1582 (Julian) is followed by Friday 15th.
      {1582, 10, 4, 0, 0, 2299159.5},
      {1582, 10, 15, 0, 0, 2299160.5}};
  for (const Case& c : cases) {
    SolarPositionInput in;
    in.year = c.year;
    in.month = c.month;
    in.day = c.day;
    in.hour = c.hour;
    in.minute = c.minute;
    const auto sun = rv::sun::solar_position(in);
    INFO(c.year << "-" << c.month << "-" << c.day << " " << c.hour << ":" << c.minute);
    CHECK(std::abs(sun.julian_day - c.jd) < 1e-6);  // 0.09 s; the table values are exact
    CHECK(sun.julian_ephemeris_day - sun.julian_day ==
          doctest::Approx(69.2 / 86400.0).epsilon(1e-6));
  }
}
