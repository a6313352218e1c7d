// Relative air mass (Kasten & Young 1989), the Earth–Sun distance factor (Spencer 1971) and
// precipitable water from temperature and humidity (Gueymard 1994).
#include "rv/atmosphere/air_mass.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"

namespace rv::atmosphere {
namespace {

void require_range(double value, double lo, double hi, const char* field, const char* unit) {
  if (std::isfinite(value) && value >= lo && value <= hi)
    return;
  throw Error(ErrorContext{.field = field,
                           .expected = fmt::format("{} ... {} {}", lo, hi, unit),
                           .got = fmt::format("{}", value)},
              "out of range");
}

}  // namespace

double kasten_young_1989_air_mass(double apparent_zenith_deg) {
  if (!std::isfinite(apparent_zenith_deg) || apparent_zenith_deg < 0.0 ||
      apparent_zenith_deg >= 90.0)
    throw Error(ErrorContext{.field = "apparent_zenith_deg",
                             .expected = "0 <= zenith < 90 degrees (sun above the horizon)",
                             .got = fmt::format("{}", apparent_zenith_deg)},
                "no relative air mass");
  // Kasten & Young (1989), eq. 3 (a = 0.50572, b = 6.07995°, c = 1.6364).
  return 1.0 / (std::cos(apparent_zenith_deg * kRadiansPerDegree) +
                0.50572 * std::pow(96.07995 - apparent_zenith_deg, -1.6364));
}

double earth_sun_distance_factor(int day_of_year) {
  if (day_of_year < 1 || day_of_year > 366)
    throw Error(
        ErrorContext{
            .field = "day_of_year", .expected = "1 ... 366", .got = fmt::format("{}", day_of_year)},
        "out of range");
  // Spencer (1971) Fourier series for (r0/r)², Bird & Riordan (1986) eqs. 2-2, 2-3.
  const double day_angle = 2.0 * std::numbers::pi * (day_of_year - 1) / 365.0;
  return 1.00011 + 0.034221 * std::cos(day_angle) + 0.00128 * std::sin(day_angle) +
         0.000719 * std::cos(2.0 * day_angle) + 0.000077 * std::sin(2.0 * day_angle);
}

double precipitable_water_gueymard94_cm(double temperature_c, double relative_humidity_pct) {
  require_range(temperature_c, -60.0, 60.0, "temperature_c", "deg C");
  require_range(relative_humidity_pct, 0.0, 100.0, "relative_humidity_pct", "%");
  const double temperature_k = temperature_c + 273.15;
  const double theta = temperature_k / 273.15;
  // Apparent water-vapour scale height, km (Gueymard 1994, eq. 4).
  const double scale_height_km =
      0.4976 + 1.5265 * theta + std::exp(13.6897 * theta - 14.9188 * theta * theta * theta);
  // Saturation vapour pressure, hPa (Gueymard 1993, eq. 1).
  const double inv = 100.0 / temperature_k;
  const double saturation_hpa =
      std::exp(22.330 - 49.140 * inv - 10.922 * inv * inv - 0.39015 * temperature_k / 100.0);
  // Surface vapour density, g m⁻³ (Gueymard 1994, eq. 2), then w = 0.1 H_v ρ_v (eq. 1).
  const double vapour_density_g_m3 =
      216.7 * relative_humidity_pct / (100.0 * temperature_k) * saturation_hpa;
  return std::max(0.1 * scale_height_km * vapour_density_g_m3, 0.1);
}

}  // namespace rv::atmosphere
