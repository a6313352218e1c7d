// The observer-dependent part of the SPA (Reda & Andreas 2004, NREL/TP-560-34302 rev. 2008,
// sections 3.11-3.16 and Appendix A.1) and the input validation of its reference code
// (spa.c, validate_inputs), with one rv::Error per field.
#include "rv/sun/solar_position.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <spdlog/fmt/fmt.h>

#include "rv/core/error.hpp"
#include "spa_geocentric.hpp"
#include "sun_rise_transit_set.hpp"

namespace rv::sun {
namespace {

using detail::degrees;
using detail::radians;

// Sun radius in the refraction threshold (section 3.14.2: the sun is "above the horizon"
// while e0 ≥ −(0.26667° + refraction)).
constexpr double kSunRadiusDeg = 0.26667;

[[noreturn]] void reject(const std::string& field, const std::string& expected,
                         const std::string& got) {
  throw Error(ErrorContext{.field = field, .expected = expected, .got = got},
              "solar position input out of range");
}

std::string text(double value) {
  if (!std::isfinite(value))
    return std::isnan(value) ? "NaN" : (value > 0 ? "inf" : "-inf");
  return fmt::format("{}", value);
}

void check_finite(const std::string& field, double value) {
  if (!std::isfinite(value))
    reject(field, "a finite number", text(value));
}

void check_range(const std::string& field, double value, double low, double high,
                 const std::string& expected) {
  check_finite(field, value);
  if (value < low || value > high)
    reject(field, expected, text(value));
}

bool is_leap_year(int year) {
  // Julian calendar (every fourth year) before the Gregorian reform of 1582, as in Eq. 4.
  if (year <= 1582)
    return year % 4 == 0;
  return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

int days_in_month(int year, int month) {
  constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (month == 2 && is_leap_year(year))
    return 29;
  return kDays[month - 1];
}

// spa.c validate_inputs ranges; stricter only where spa.c lets a non-date through (day 31
// of a 30-day month) and where a value is not finite.
void validate(const SolarPositionInput& in) {
  const auto i = [](int v) { return std::to_string(v); };
  if (in.year < -2000 || in.year > 6000)
    reject("year", "-2000 ... 6000", i(in.year));
  if (in.month < 1 || in.month > 12)
    reject("month", "1 ... 12", i(in.month));
  const int month_days = days_in_month(in.year, in.month);
  if (in.day < 1 || in.day > month_days)
    reject("day", "1 ... " + std::to_string(month_days), i(in.day));
  if (in.hour < 0 || in.hour > 24)
    reject("hour", "0 ... 24", i(in.hour));
  if (in.minute < 0 || in.minute > 59)
    reject("minute", "0 ... 59", i(in.minute));
  check_finite("second", in.second);
  if (in.second < 0.0 || in.second >= 60.0)
    reject("second", "0 <= second < 60", text(in.second));
  if (in.hour == 24 && (in.minute > 0 || in.second > 0.0))
    reject(in.minute > 0 ? "minute" : "second", "0 when hour is 24",
           in.minute > 0 ? i(in.minute) : text(in.second));
  check_range("timezone_h", in.timezone_h, -18.0, 18.0, "-18 ... 18 hours");
  check_finite("delta_ut1_s", in.delta_ut1_s);
  if (in.delta_ut1_s <= -1.0 || in.delta_ut1_s >= 1.0)
    reject("delta_ut1_s", "-1 < delta_ut1_s < 1 seconds", text(in.delta_ut1_s));
  check_range("delta_t_s", in.delta_t_s, -8000.0, 8000.0, "-8000 ... 8000 seconds");
  check_range("latitude_deg", in.latitude_deg, -90.0, 90.0, "-90 ... 90 degrees");
  check_range("longitude_deg", in.longitude_deg, -180.0, 180.0, "-180 ... 180 degrees");
  check_finite("elevation_m", in.elevation_m);
  if (in.elevation_m < -6500000.0)
    reject("elevation_m", ">= -6500000 m", text(in.elevation_m));
  check_range("pressure_hpa", in.pressure_hpa, 0.0, 5000.0, "0 ... 5000 hPa");
  check_finite("temperature_c", in.temperature_c);
  if (in.temperature_c <= -273.0 || in.temperature_c > 6000.0)
    reject("temperature_c", "-273 < temperature_c <= 6000 degC", text(in.temperature_c));
  check_range("surface_slope_deg", in.surface_slope_deg, -360.0, 360.0, "-360 ... 360 degrees");
  check_range("surface_azimuth_rotation_deg", in.surface_azimuth_rotation_deg, -360.0, 360.0,
              "-360 ... 360 degrees");
  check_range("atmospheric_refraction_deg", in.atmospheric_refraction_deg, -5.0, 5.0,
              "-5 ... 5 degrees");
}

// Every reported number must be finite; the SPA has no singularity inside the valid input
// ranges, so a failure here is a bug, reported rather than passed on.
void check_output(const char* name, double value) {
  if (!std::isfinite(value))
    throw Error(ErrorContext{.field = name, .expected = "a finite value", .got = text(value)},
                "solar position computation failed");
}

}  // namespace

double sun_angular_radius_deg(double earth_sun_distance_au) {
  constexpr double kSunRadiusM = 6.957e8;                // IAU 2015 Resolution B3 nominal radius
  constexpr double kAstronomicalUnitM = 1.495978707e11;  // IAU 2012 Resolution B2
  if (!std::isfinite(earth_sun_distance_au) ||
      earth_sun_distance_au * kAstronomicalUnitM <= kSunRadiusM)
    throw Error(ErrorContext{.field = "earth_sun_distance_au",
                             .expected = "a finite distance larger than the solar radius",
                             .got = text(earth_sun_distance_au)},
                "cannot compute the sun's angular radius");
  return degrees(std::asin(kSunRadiusM / (earth_sun_distance_au * kAstronomicalUnitM)));
}

SolarPosition solar_position(const SolarPositionInput& input) {
  validate(input);
  SolarPosition out;

  // Sections 3.1-3.10: time and the geocentric sun.
  const double jd = detail::julian_day(input.year, input.month, input.day, input.hour, input.minute,
                                       input.second, input.delta_ut1_s, input.timezone_h);
  const detail::GeocentricSun sun = detail::geocentric_sun(jd, input.delta_t_s);
  out.julian_day = sun.julian_day;
  out.julian_ephemeris_day = sun.julian_ephemeris_day;
  out.heliocentric_longitude_deg = sun.heliocentric_longitude_deg;
  out.heliocentric_latitude_deg = sun.heliocentric_latitude_deg;
  out.earth_sun_distance_au = sun.radius_au;
  out.nutation_longitude_deg = sun.nutation_longitude_deg;
  out.nutation_obliquity_deg = sun.nutation_obliquity_deg;
  out.true_obliquity_deg = sun.true_obliquity_deg;
  out.aberration_deg = sun.aberration_deg;
  out.apparent_sun_longitude_deg = sun.apparent_longitude_deg;
  out.apparent_sidereal_time_deg = sun.apparent_sidereal_time_deg;
  out.geocentric_right_ascension_deg = sun.right_ascension_deg;
  out.geocentric_declination_deg = sun.declination_deg;

  // Section 3.11: observer local hour angle H = ν + σ − α (Eq. 32), σ east positive.
  out.observer_hour_angle_deg = detail::wrap_0_360(sun.apparent_sidereal_time_deg +
                                                   input.longitude_deg - sun.right_ascension_deg);

  // Section 3.12: parallax. Equatorial horizontal parallax ξ (Eq. 33); u, x, y (Eqs. 34-36)
  // with the Earth's flattening (0.99664719 = b/a) and equatorial radius 6,378,140 m.
  const double phi = radians(input.latitude_deg);
  const double xi = radians(8.794 / (3600.0 * sun.radius_au));
  const double u = std::atan(0.99664719 * std::tan(phi));
  const double x = std::cos(u) + input.elevation_m / 6378140.0 * std::cos(phi);
  const double y = 0.99664719 * std::sin(u) + input.elevation_m / 6378140.0 * std::sin(phi);
  const double h = radians(out.observer_hour_angle_deg);
  const double delta = radians(sun.declination_deg);
  const double denominator = std::cos(delta) - x * std::sin(xi) * std::cos(h);
  const double delta_alpha = std::atan2(-x * std::sin(xi) * std::sin(h), denominator);  // Eq. 37
  out.right_ascension_deg = sun.right_ascension_deg + degrees(delta_alpha);             // Eq. 38
  const double delta_prime =
      std::atan2((std::sin(delta) - y * std::sin(xi)) * std::cos(delta_alpha), denominator);  // 39
  out.declination_deg = degrees(delta_prime);
  // Section 3.13: topocentric local hour angle H' = H − Δα (Eq. 40), reported in −180 … 180.
  out.hour_angle_deg = detail::wrap_pm180(out.observer_hour_angle_deg - degrees(delta_alpha));
  const double h_prime = radians(out.hour_angle_deg);

  // Section 3.14: elevation without refraction (Eq. 41), refraction (Eq. 42, pressure in
  // hPa = mbar, temperature in °C) while the sun's upper limb is above the horizon.
  const double e0_deg =
      degrees(std::asin(std::clamp(std::sin(phi) * std::sin(delta_prime) +
                                       std::cos(phi) * std::cos(delta_prime) * std::cos(h_prime),
                                   -1.0, 1.0)));
  double refraction_deg = 0.0;
  // The Bennett-type formula of Eq. 42 has a pole at e0 = −5.11°; the paper's threshold is
  // far above it for any refraction up to the default, and the −2° floor keeps a large
  // user-given refraction (up to 5°) from reaching it.
  const double threshold_deg = std::max(-(kSunRadiusDeg + input.atmospheric_refraction_deg), -2.0);
  if (e0_deg >= threshold_deg) {
    refraction_deg = (input.pressure_hpa / 1010.0) * (283.0 / (273.0 + input.temperature_c)) *
                     1.02 / (60.0 * std::tan(radians(e0_deg + 10.3 / (e0_deg + 5.11))));
    out.refraction_applied = true;
  }
  out.elevation_deg = e0_deg + refraction_deg;  // Eq. 43
  out.zenith_deg = 90.0 - out.elevation_deg;    // Eq. 44

  // Section 3.15: astronomers' azimuth Γ (westward from south, Eq. 45) and the navigators'
  // Φ = Γ + 180 (eastward from north, Eq. 46).
  const double gamma_deg = detail::wrap_0_360(
      degrees(std::atan2(std::sin(h_prime), std::cos(h_prime) * std::sin(phi) -
                                                std::tan(delta_prime) * std::cos(phi))));
  out.azimuth_deg = detail::wrap_0_360(gamma_deg + 180.0);

  // Section 3.16: incidence on a surface of slope ω and azimuth rotation γ (Eq. 47).
  const double zenith = radians(out.zenith_deg);
  const double omega = radians(input.surface_slope_deg);
  const double cos_incidence =
      std::cos(zenith) * std::cos(omega) +
      std::sin(omega) * std::sin(zenith) *
          std::cos(radians(gamma_deg - input.surface_azimuth_rotation_deg));
  out.incidence_deg = degrees(std::acos(std::clamp(cos_incidence, -1.0, 1.0)));

  // Appendix A.1: equation of time. Sun's mean longitude M (Eq. A2), E (Eq. A1) in degrees
  // × 4 min/degree, reduced to ±20 minutes.
  const double jme = sun.julian_ephemeris_millennium;
  const double mean_longitude_deg = detail::wrap_0_360(
      280.4664567 + jme * (360007.6982779 +
                           jme * (0.03032028 + jme * (1.0 / 49931.0 +
                                                      jme * (-1.0 / 15300.0 - jme / 2000000.0)))));
  double eot_min = 4.0 * (mean_longitude_deg - 0.0057183 - sun.right_ascension_deg +
                          sun.nutation_longitude_deg * std::cos(radians(sun.true_obliquity_deg)));
  if (eot_min < -20.0)
    eot_min += 1440.0;
  if (eot_min > 20.0)
    eot_min -= 1440.0;
  out.equation_of_time_min = eot_min;

  // Appendix A.2: sunrise, transit, sunset.
  const detail::RiseTransitSet rts = detail::rise_transit_set(input);
  out.sunrise_h = rts.sunrise_h;
  out.transit_h = rts.transit_h;
  out.sunset_h = rts.sunset_h;

  out.sun_angular_radius_deg = sun_angular_radius_deg(sun.radius_au);

  const std::pair<const char*, double> checks[] = {
      {"julian_day", out.julian_day},
      {"heliocentric_longitude_deg", out.heliocentric_longitude_deg},
      {"earth_sun_distance_au", out.earth_sun_distance_au},
      {"true_obliquity_deg", out.true_obliquity_deg},
      {"declination_deg", out.declination_deg},
      {"hour_angle_deg", out.hour_angle_deg},
      {"elevation_deg", out.elevation_deg},
      {"azimuth_deg", out.azimuth_deg},
      {"incidence_deg", out.incidence_deg},
      {"equation_of_time_min", out.equation_of_time_min},
      {"transit_h", out.transit_h.value_or(0.0)},
      {"sunrise_h", out.sunrise_h.value_or(0.0)},
      {"sunset_h", out.sunset_h.value_or(0.0)}};
  for (const auto& [name, value] : checks)
    check_output(name, value);
  return out;
}

rv::Vec3 sun_direction_enu(const SolarPosition& position) {
  if (!std::isfinite(position.zenith_deg) || !std::isfinite(position.azimuth_deg))
    throw Error(ErrorContext{.field = "zenith_deg/azimuth_deg",
                             .expected = "finite angles",
                             .got = text(position.zenith_deg) + ", " + text(position.azimuth_deg)},
                "cannot form the sun direction");
  const double zenith = radians(position.zenith_deg);
  const double azimuth = radians(position.azimuth_deg);  // eastward from north
  return {std::sin(zenith) * std::sin(azimuth), std::sin(zenith) * std::cos(azimuth),
          std::cos(zenith)};
}

SolarPositionInput solar_position_input(const CivilTime& time, double latitude_deg,
                                        double longitude_deg, double elevation_m) {
  SolarPositionInput input;
  input.year = time.year;
  input.month = time.month;
  input.day = time.day;
  input.hour = time.hour;
  input.minute = time.minute;
  input.second = time.second;
  input.timezone_h = time.timezone_h;
  input.latitude_deg = latitude_deg;
  input.longitude_deg = longitude_deg;
  input.elevation_m = elevation_m;
  return input;
}

}  // namespace rv::sun
