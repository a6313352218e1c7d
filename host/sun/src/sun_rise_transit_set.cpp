// Sunrise, transit and sunset: Reda & Andreas 2004 (NREL/TP-560-34302 rev. 2008),
// Appendix A.2 (steps A.2.1-A.2.17, Eqs. A3-A15).
#include "sun_rise_transit_set.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "spa_geocentric.hpp"

namespace rv::sun::detail {
namespace {

// Sun radius used for the rise/set altitude h0' (spa.c SUN_RADIUS), degrees.
constexpr double kSunRadiusDeg = 0.26667;

// Interpolation of a quantity tabulated at 0h TT of days D−1, D, D+1 (A.2.9-A.2.10, Eqs. A9-A10):
// y = y0 + n (a + b + c n) / 2 with a = y0 − y−1, b = y+1 − y0, c = b − a. For the right
// ascension the paper limits |a|, |b| > 2 to [0, 1); wrapping the differences to
// [−180, 180) instead is exact across 0/360 and identical elsewhere.
double interpolate(const std::array<double, 3>& y, double n, bool is_angle) {
  double a = y[1] - y[0];
  double b = y[2] - y[1];
  if (is_angle) {
    a = wrap_pm180(a);
    b = wrap_pm180(b);
  }
  const double c = b - a;
  return y[1] + n * (a + b + c * n) / 2.0;
}

// Local standard time hours of a UT day fraction (A.2.16-A.2.17).
double local_hours(double day_fraction_ut, double timezone_h) {
  return 24.0 * wrap_0_1(day_fraction_ut + timezone_h / 24.0);
}

}  // namespace

RiseTransitSet rise_transit_set(const SolarPositionInput& input) {
  const double latitude = radians(input.latitude_deg);
  const double longitude_deg = input.longitude_deg;
  // A.2.1: ν at 0h UT of the day (ΔT = 0, so JD = JDE; A.2.1 uses ν of section 3.8).
  const double jd0 = julian_day(input.year, input.month, input.day, 0, 0, 0.0, 0.0, 0.0);
  const double nu_deg = geocentric_sun(jd0, 0.0).apparent_sidereal_time_deg;
  // A.2.2: α and δ at 0h TT of the previous, same and next day (ΔT = 0 for these).
  std::array<double, 3> alpha_deg{};
  std::array<double, 3> delta_deg{};
  for (std::size_t i = 0; i < 3; ++i) {
    const GeocentricSun sun = geocentric_sun(jd0 + static_cast<double>(i) - 1.0, 0.0);
    alpha_deg[i] = sun.right_ascension_deg;
    delta_deg[i] = sun.declination_deg;
  }
  // A.2.3 (Eq. A3): approximate transit time as a fraction of the UT day.
  const double m0 = (alpha_deg[1] - longitude_deg - nu_deg) / 360.0;

  // A.2.4 (Eq. A4): local hour angle at sunrise/sunset for h0' = −(radius + refraction)
  // (−0.8333° with the default refraction).
  const double h0_prime_deg = -(kSunRadiusDeg + input.atmospheric_refraction_deg);
  const double denominator = std::cos(latitude) * std::cos(radians(delta_deg[1]));
  const double cos_h0 =
      (std::sin(radians(h0_prime_deg)) - std::sin(latitude) * std::sin(radians(delta_deg[1]))) /
      denominator;
  // |cos H0| > 1: the sun stays above (polar day) or below (polar night) h0' all day;
  // at a pole the denominator is zero and the same holds.
  const bool rises_and_sets = std::isfinite(cos_h0) && std::abs(cos_h0) <= 1.0;
  const double h0_deg = rises_and_sets ? degrees(std::acos(cos_h0)) : 0.0;  // [0, 180]

  // A.2.5-A.2.7 (Eqs. A5-A6): transit, sunrise, sunset day fractions in [0, 1).
  const std::array<double, 3> m = {wrap_0_1(m0), wrap_0_1(m0 - h0_deg / 360.0),
                                   wrap_0_1(m0 + h0_deg / 360.0)};
  RiseTransitSet result;
  std::array<double, 3> hour_angle_deg{};  // H'_i
  std::array<double, 3> altitude_deg{};    // h_i
  std::array<double, 3> delta_prime_deg{};
  for (std::size_t i = 0; i < 3; ++i) {
    // A.2.8 (Eq. A7): sidereal time at each event; A.2.9 (Eq. A8): n_i = m_i + ΔT/86400.
    const double nu_i_deg = nu_deg + 360.985647 * m[i];
    const double n_i = m[i] + input.delta_t_s / 86400.0;
    // A.2.10 (Eqs. A9-A10): interpolated α'_i and δ'_i.
    const double alpha_i_deg = interpolate(alpha_deg, n_i, true);
    delta_prime_deg[i] = interpolate(delta_deg, n_i, false);
    // A.2.11 (Eq. A11): local hour angle, −180 … 180.
    hour_angle_deg[i] = wrap_pm180(nu_i_deg + longitude_deg - alpha_i_deg);
    // A.2.12 (Eq. A12): sun altitude at each event.
    altitude_deg[i] = degrees(
        std::asin(std::clamp(std::sin(latitude) * std::sin(radians(delta_prime_deg[i])) +
                                 std::cos(latitude) * std::cos(radians(delta_prime_deg[i])) *
                                     std::cos(radians(hour_angle_deg[i])),
                             -1.0, 1.0)));
  }
  // A.2.13 (Eq. A13): sun transit.
  result.transit_h = local_hours(m[0] - hour_angle_deg[0] / 360.0, input.timezone_h);
  if (rises_and_sets) {
    // A.2.14-A.2.15 (Eqs. A14-A15): one Newton step on the altitude for rise and set.
    for (std::size_t i = 1; i < 3; ++i) {
      const double slope = 360.0 * std::cos(radians(delta_prime_deg[i])) * std::cos(latitude) *
                           std::sin(radians(hour_angle_deg[i]));
      // A vanishing slope (sun grazing h0' at the meridian) leaves the first estimate.
      const double correction =
          std::abs(slope) > 1e-12 ? (altitude_deg[i] - h0_prime_deg) / slope : 0.0;
      const double hours = local_hours(m[i] + correction, input.timezone_h);
      (i == 1 ? result.sunrise_h : result.sunset_h) = hours;
    }
  }
  return result;
}

}  // namespace rv::sun::detail
