// The SPA at its stiff and extreme ends: polar night and midnight sun, the sun below the
// horizon, the date range limits, every invalid input, the equator at an equinox, and the
// ENU direction helper.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

#include "rv/core/error.hpp"
#include "rv/sun/solar_position.hpp"

namespace {

using rv::sun::SolarPositionInput;

SolarPositionInput at(int year, int month, int day, int hour, double latitude_deg,
                      double longitude_deg = 0.0) {
  SolarPositionInput in;
  in.year = year;
  in.month = month;
  in.day = day;
  in.hour = hour;
  in.latitude_deg = latitude_deg;
  in.longitude_deg = longitude_deg;
  return in;
}

bool finite_position(const rv::sun::SolarPosition& p) {
  return std::isfinite(p.zenith_deg) && std::isfinite(p.azimuth_deg) &&
         std::isfinite(p.incidence_deg) && std::isfinite(p.declination_deg) &&
         std::isfinite(p.equation_of_time_min) && p.zenith_deg >= 0.0 && p.zenith_deg <= 180.0 &&
         p.azimuth_deg >= 0.0 && p.azimuth_deg < 360.0;
}

}  // namespace

TEST_CASE("polar night: no sunrise or sunset, sun below the horizon all day") {
  // 80° N at the December solstice: the sun stays ~13° below the horizon.
  const auto sun = rv::sun::solar_position(at(2024, 12, 21, 12, 80.0));
  CHECK_FALSE(sun.sunrise_h.has_value());
  CHECK_FALSE(sun.sunset_h.has_value());
  CHECK(sun.transit_h.has_value());  // the sun still crosses the meridian
  CHECK(sun.zenith_deg > 90.0 + 10.0);
  CHECK_FALSE(sun.refraction_applied);
}

TEST_CASE("midnight sun: no sunrise or sunset, sun above the horizon at midnight") {
  const auto noon = rv::sun::solar_position(at(2024, 6, 21, 12, 80.0));
  CHECK_FALSE(noon.sunrise_h.has_value());
  CHECK_FALSE(noon.sunset_h.has_value());
  const auto midnight = rv::sun::solar_position(at(2024, 6, 21, 0, 80.0));
  CHECK(midnight.zenith_deg < 90.0);
  // Due north (within a degree: local midnight at longitude 0 is 00:00 UT ± the equation of
  // time), either side of 0/360.
  CHECK(std::min(midnight.azimuth_deg, 360.0 - midnight.azimuth_deg) < 1.0);
  // Southern hemisphere mirror: 80° S in December has the midnight sun.
  const auto south = rv::sun::solar_position(at(2024, 12, 21, 0, -80.0));
  CHECK_FALSE(south.sunrise_h.has_value());
  CHECK(south.zenith_deg < 90.0);
}

TEST_CASE("at the poles rise/set are empty and nothing is NaN") {
  for (double latitude : {90.0, -90.0}) {
    for (int month = 1; month <= 12; ++month) {
      const auto sun = rv::sun::solar_position(at(2024, month, 15, 6, latitude));
      INFO("latitude " << latitude << " month " << month);
      CHECK(finite_position(sun));
      CHECK_FALSE(sun.sunrise_h.has_value());
      // At a pole the elevation is (nearly) the declination all day.
      CHECK(std::abs(sun.elevation_deg - (latitude > 0 ? 1 : -1) * sun.declination_deg) < 0.7);
    }
  }
}

TEST_CASE("sun below the horizon: no refraction, zenith > 90°") {
  // Golden, Colorado at 00:30 local: the sun is deep below the horizon.
  SolarPositionInput in = at(2003, 10, 17, 0, 39.742476, -105.1786);
  in.timezone_h = -7.0;
  in.minute = 30;
  const auto night = rv::sun::solar_position(in);
  CHECK(night.zenith_deg > 90.0);
  CHECK_FALSE(night.refraction_applied);
  in.pressure_hpa = 0.0;  // refraction off: a sun below the horizon must not move
  CHECK(rv::sun::solar_position(in).zenith_deg == night.zenith_deg);

  // Near sunrise the refraction is about half a degree (Eq. 42 at e0 ≈ 0).
  in.hour = 6;
  in.minute = 13;
  in.pressure_hpa = 1010.0;
  in.temperature_c = 10.0;
  const auto refracted = rv::sun::solar_position(in);
  in.pressure_hpa = 0.0;
  const auto geometric = rv::sun::solar_position(in);
  CHECK(refracted.refraction_applied);
  const double refraction_deg = geometric.zenith_deg - refracted.zenith_deg;
  CHECK(refraction_deg > 0.3);
  CHECK(refraction_deg < 0.7);
}

TEST_CASE("refraction threshold stays finite for the largest allowed refraction") {
  SolarPositionInput in = at(2003, 10, 17, 6, 39.742476, -105.1786);
  in.timezone_h = -7.0;
  for (double refraction : {-5.0, 0.0, 5.0}) {
    in.atmospheric_refraction_deg = refraction;
    for (int minute = 0; minute < 60; minute += 3) {
      in.minute = minute;
      const auto sun = rv::sun::solar_position(in);
      INFO("refraction " << refraction << " minute " << minute);
      CHECK(finite_position(sun));
    }
  }
}

TEST_CASE("date range limits: years -2000 and 6000 compute, -2001 and 6001 are rejected") {
  for (const auto& in : {at(-2000, 1, 1, 0, 45.0), at(6000, 12, 31, 23, -45.0)}) {
    const auto sun = rv::sun::solar_position(in);
    CHECK(finite_position(sun));
    CHECK(sun.earth_sun_distance_au > 0.98);
    CHECK(sun.earth_sun_distance_au < 1.02);
    CHECK(std::abs(sun.true_obliquity_deg - 23.44) < 1.0);
  }
  CHECK_THROWS_WITH_AS(rv::sun::solar_position(at(-2001, 1, 1, 0, 0.0)),
                       doctest::Contains("field 'year'"), rv::Error);
  CHECK_THROWS_WITH_AS(rv::sun::solar_position(at(6001, 1, 1, 0, 0.0)),
                       doctest::Contains("field 'year'"), rv::Error);
}

TEST_CASE("a sweep of places and times stays finite and in range") {
  for (double latitude : {-89.9, -66.56, -23.44, 0.0, 23.44, 45.0, 66.56, 89.9}) {
    for (int month = 1; month <= 12; month += 1) {
      for (int hour = 0; hour <= 24; hour += 4) {
        const auto sun = rv::sun::solar_position(at(2024, month, 28, hour, latitude, 170.0));
        INFO("lat " << latitude << " month " << month << " hour " << hour);
        REQUIRE(finite_position(sun));
        CHECK(sun.sunrise_h.has_value() == sun.sunset_h.has_value());
        for (const auto& t : {sun.sunrise_h, sun.transit_h, sun.sunset_h})
          if (t)
            CHECK((*t >= 0.0 && *t < 24.0));
      }
    }
  }
}

TEST_CASE("equator at the March equinox, local noon: zenith = |latitude - declination|") {
  // 2024-03-20 (equinox 03:06 UT) at 0°, 0°: find the transit, then evaluate there with the
  // refraction switched off (pressure 0) so the geometric relation holds exactly.
  SolarPositionInput in = at(2024, 3, 20, 12, 0.0, 0.0);
  in.pressure_hpa = 0.0;
  const double transit_h = *rv::sun::solar_position(in).transit_h;
  in.hour = static_cast<int>(transit_h);
  in.minute = static_cast<int>((transit_h - in.hour) * 60.0);
  in.second = ((transit_h - in.hour) * 60.0 - in.minute) * 60.0;
  const auto noon = rv::sun::solar_position(in);
  CHECK(std::abs(noon.declination_deg) < 0.5);
  // The hour angle is within a second of time (0.004°) of zero, a 1e-5° effect on zenith.
  CHECK(std::abs(noon.hour_angle_deg) < 0.01);
  CHECK(std::abs(noon.zenith_deg - std::abs(0.0 - noon.declination_deg)) < 1e-4);
}

TEST_CASE("sun_direction_enu is the unit vector of zenith and azimuth") {
  SolarPositionInput in = at(2003, 10, 17, 12, 39.742476, -105.1786);
  in.timezone_h = -7.0;
  for (int hour : {7, 10, 12, 15, 17, 22}) {
    in.hour = hour;
    const auto sun = rv::sun::solar_position(in);
    const rv::Vec3 d = rv::sun::sun_direction_enu(sun);
    INFO("hour " << hour);
    CHECK(rv::norm(d) == doctest::Approx(1.0).epsilon(1e-14));
    CHECK(std::acos(d.z) * 180.0 / std::numbers::pi ==
          doctest::Approx(sun.zenith_deg).epsilon(1e-12));
    double azimuth = std::atan2(d.x, d.y) * 180.0 / std::numbers::pi;  // eastward from north
    if (azimuth < 0)
      azimuth += 360.0;
    CHECK(azimuth == doctest::Approx(sun.azimuth_deg).epsilon(1e-12));
  }
  // Morning sun is east (x > 0), afternoon west; at 12:30 local (azimuth 194°) south-south-west.
  in.hour = 12;
  in.minute = 30;
  const rv::Vec3 d = rv::sun::sun_direction_enu(rv::sun::solar_position(in));
  CHECK(d.x < 0.0);
  CHECK(d.y < 0.0);
  CHECK(d.z > 0.0);
}

TEST_CASE("invalid inputs: each field gives an rv::Error naming it") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* field;
    std::function<void(SolarPositionInput&)> spoil;
  };
  const Case cases[] = {
      {"year", [](SolarPositionInput& in) { in.year = 7000; }},
      {"month", [](SolarPositionInput& in) { in.month = 13; }},
      {"month", [](SolarPositionInput& in) { in.month = 0; }},
      {"day", [](SolarPositionInput& in) { in.day = 0; }},
      {"day", [](SolarPositionInput& in) { in.month = 4, in.day = 31; }},
      {"day", [](SolarPositionInput& in) { in.year = 2023, in.month = 2, in.day = 29; }},
      {"day", [](SolarPositionInput& in) { in.year = 1900, in.month = 2, in.day = 29; }},
      {"hour", [](SolarPositionInput& in) { in.hour = 25; }},
      {"hour", [](SolarPositionInput& in) { in.hour = -1; }},
      {"minute", [](SolarPositionInput& in) { in.minute = 60; }},
      {"minute", [](SolarPositionInput& in) { in.hour = 24, in.minute = 1; }},
      {"second", [](SolarPositionInput& in) { in.second = 60.0; }},
      {"second", [](SolarPositionInput& in) { in.second = -0.5; }},
      {"second", [nan](SolarPositionInput& in) { in.second = nan; }},
      {"second", [](SolarPositionInput& in) { in.hour = 24, in.second = 0.5; }},
      {"timezone_h", [](SolarPositionInput& in) { in.timezone_h = 18.5; }},
      {"delta_ut1_s", [](SolarPositionInput& in) { in.delta_ut1_s = 1.0; }},
      {"delta_t_s", [](SolarPositionInput& in) { in.delta_t_s = 8000.5; }},
      {"delta_t_s",
       [](SolarPositionInput& in) { in.delta_t_s = std::numeric_limits<double>::infinity(); }},
      {"latitude_deg", [](SolarPositionInput& in) { in.latitude_deg = 90.0001; }},
      {"latitude_deg", [nan](SolarPositionInput& in) { in.latitude_deg = nan; }},
      {"longitude_deg", [](SolarPositionInput& in) { in.longitude_deg = -180.5; }},
      {"elevation_m", [](SolarPositionInput& in) { in.elevation_m = -6500001.0; }},
      {"elevation_m", [nan](SolarPositionInput& in) { in.elevation_m = nan; }},
      {"pressure_hpa", [](SolarPositionInput& in) { in.pressure_hpa = -1.0; }},
      {"pressure_hpa", [](SolarPositionInput& in) { in.pressure_hpa = 5000.1; }},
      {"temperature_c", [](SolarPositionInput& in) { in.temperature_c = -273.0; }},
      {"surface_slope_deg", [](SolarPositionInput& in) { in.surface_slope_deg = 361.0; }},
      {"surface_azimuth_rotation_deg",
       [](SolarPositionInput& in) { in.surface_azimuth_rotation_deg = -361.0; }},
      {"atmospheric_refraction_deg",
       [](SolarPositionInput& in) { in.atmospheric_refraction_deg = 5.5; }},
  };
  for (const Case& c : cases) {
    SolarPositionInput in = at(2024, 6, 1, 12, 45.0);
    c.spoil(in);
    INFO("field " << c.field);
    try {
      (void)rv::sun::solar_position(in);
      FAIL("no error for a bad " << c.field);
    } catch (const rv::Error& error) {
      CHECK(error.context().field == c.field);
      CHECK(std::string(error.what()).find("expected") != std::string::npos);
    }
  }
  // The valid edges pass: 24:00:00, ±18 h, ±90°, ±180°, leap days.
  SolarPositionInput edge = at(2000, 2, 29, 24, 90.0, -180.0);
  edge.timezone_h = 18.0;
  CHECK_NOTHROW((void)rv::sun::solar_position(edge));
  CHECK_NOTHROW((void)rv::sun::solar_position(at(1500, 2, 29, 0, -90.0, 180.0)));  // Julian leap
}

TEST_CASE("at the computed sunrise and sunset the geometric elevation is h0' = -0.8333 deg") {
  // Independent of A.2's interpolation: evaluate the full position at the reported times
  // with refraction off. A.2 ignores parallax (0.0024 deg) and its one Newton step leaves
  // a few seconds (a few 0.001 deg); 0.02 deg bounds both. As in the paper, the events are
  // those of the UT day 0h-24h of the input date (an evening event west of Greenwich can
  // belong to the previous local day), so the check evaluates them at that UT instant.
  struct Place {
    double latitude_deg, longitude_deg, timezone_h;
    int month;
  };
  const Place places[] = {
      {39.742476, -105.1786, -7.0, 10}, {0.0, 0.0, 0.0, 3},      {-33.9, 18.4, 2.0, 6},
      {64.8, -147.7, -9.0, 12},         {64.8, -147.7, -9.0, 6}, {51.5, -0.1, 0.0, 9}};
  for (const Place& p : places) {
    SolarPositionInput in = at(2024, p.month, 15, 12, p.latitude_deg, p.longitude_deg);
    in.timezone_h = p.timezone_h;
    const auto day = rv::sun::solar_position(in);
    REQUIRE(day.sunrise_h.has_value());
    for (const double local_h : {*day.sunrise_h, *day.sunset_h}) {
      double ut_h = std::fmod(local_h - p.timezone_h + 48.0, 24.0);
      SolarPositionInput event = in;
      event.timezone_h = 0.0;
      event.hour = static_cast<int>(ut_h);
      ut_h = (ut_h - event.hour) * 60.0;
      event.minute = static_cast<int>(ut_h);
      event.second = (ut_h - event.minute) * 60.0;
      event.pressure_hpa = 0.0;
      const auto sun = rv::sun::solar_position(event);
      INFO("lat " << p.latitude_deg << " month " << p.month << " at " << local_h << " h local");
      CHECK(std::abs(sun.elevation_deg - -0.8333) < 0.02);
    }
  }
}
