#include "rv/firmware/sensor_sim/weather_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/sensor_sim/utc_clock.hpp"

namespace rv::firmware::sensor_sim {

namespace {

constexpr double kPi = std::numbers::pi;

// Saturation vapour pressure over water, hPa (Magnus; Alduchov & Eskridge 1996, eq. 21).
double saturation_hpa(double t_c) {
  return 6.1094 * std::exp(17.625 * t_c / (t_c + 243.04));
}

double wrap_deg(double angle) {
  angle = std::fmod(angle, 360.0);
  return angle < 0.0 ? angle + 360.0 : angle;
}

}  // namespace

std::string WeatherModelOptions::validate() const {
  if (!(std::fabs(latitude_deg) <= 90.0))
    return "latitude_deg must be within +-90";
  if (!(std::fabs(longitude_deg) <= 180.0))
    return "longitude_deg must be within +-180";
  if (!(mean_temperature_c > -60.0 && mean_temperature_c < 60.0))
    return "mean_temperature_c must be within -60..60";
  if (!(temperature_amplitude_c >= 0.0 && temperature_amplitude_c <= 30.0))
    return "temperature_amplitude_c must be within 0..30";
  if (!(max_temperature_solar_hour > 9.0 && max_temperature_solar_hour < 20.0))
    return "max_temperature_solar_hour must be within 9..20";
  if (!(dew_point_depression_c >= 0.0))
    return "dew_point_depression_c must be >= 0";
  if (!(mean_pressure_hpa > 500.0 && mean_pressure_hpa < 1100.0))
    return "mean_pressure_hpa must be within 500..1100";
  if (!(mean_wind_speed_m_s >= 0.0 && mean_wind_speed_m_s < 40.0))
    return "mean_wind_speed_m_s must be within 0..40";
  return {};
}

WeatherModel::WeatherModel(WeatherModelOptions options)
    : options_(options),
      random_(options.seed),
      temperature_noise_c_(0.15, 600.0),
      speed_noise_m_s_(0.4, 120.0),
      direction_noise_deg_(12.0, 300.0) {
  if (const std::string problem = options_.validate(); !problem.empty())
    throw rv::Error("simulated weather: " + problem);
}

double WeatherModel::solar_hour(std::int64_t utc_unix_ms) const noexcept {
  const double utc_hour =
      static_cast<double>(((utc_unix_ms % 86'400'000) + 86'400'000) % 86'400'000) / 3'600'000.0;
  return std::fmod(utc_hour + options_.longitude_deg / 15.0 + 48.0, 24.0);
}

double WeatherModel::sunrise_solar_hour(std::int64_t utc_unix_ms) const noexcept {
  const int day = utc_breakdown(utc_unix_ms).day_of_year;
  const double declination = -23.44 * kRadiansPerDegree * std::cos(2.0 * kPi * (day + 10) / 365.0);
  const double cos_h0 = std::clamp(
      -std::tan(options_.latitude_deg * kRadiansPerDegree) * std::tan(declination), -1.0, 1.0);
  const double h0_hours = std::acos(cos_h0) / kRadiansPerDegree / 15.0;
  return 12.0 - h0_hours;  // polar day: 0; polar night: 12
}

double WeatherModel::diurnal_shape(std::int64_t utc_unix_ms) const noexcept {
  // Keep sunrise a little before the maximum even in polar night.
  const double peak = options_.max_temperature_solar_hour;
  const double sunrise = std::min(sunrise_solar_hour(utc_unix_ms), peak - 3.0);
  const double hour = solar_hour(utc_unix_ms);
  const double rise_h = peak - sunrise;
  if (hour >= sunrise && hour < peak)
    return -std::cos(kPi * (hour - sunrise) / rise_h);
  const double fall_h = 24.0 - rise_h;
  const double since_peak = std::fmod(hour - peak + 24.0, 24.0);
  return std::cos(kPi * since_peak / fall_h);
}

WeatherState WeatherModel::sample(std::int64_t utc_unix_ms) {
  const double dt_s = started_ ? static_cast<double>(utc_unix_ms - last_ms_) / 1000.0 : 0.0;
  started_ = true;
  last_ms_ = utc_unix_ms;
  const double t_s = static_cast<double>(utc_unix_ms) / 1000.0;
  const double shape = diurnal_shape(utc_unix_ms);
  const WeatherModelOptions& o = options_;

  WeatherState w;
  w.air_temperature_c = o.mean_temperature_c + o.temperature_amplitude_c * shape +
                        temperature_noise_c_.step(random_, dt_s);
  const double dew_point_c = o.mean_temperature_c - o.dew_point_depression_c;
  w.relative_humidity_percent =
      std::clamp(100.0 * saturation_hpa(dew_point_c) / saturation_hpa(w.air_temperature_c) +
                     random_.gaussian(0.3),
                 1.0, 100.0);
  const double solar = solar_hour(utc_unix_ms);
  w.pressure_hpa = o.mean_pressure_hpa + 4.0 * std::sin(2.0 * kPi * t_s / (4.3 * 86'400.0)) +
                   0.6 * std::cos(2.0 * kPi * (solar - 10.0) / 12.0) + random_.gaussian(0.03);

  w.wind_speed_m_s = std::max(
      0.0, o.mean_wind_speed_m_s * (1.0 + 0.35 * shape) + speed_noise_m_s_.step(random_, dt_s));
  w.wind_speed_min_m_s = w.wind_speed_m_s * random_.uniform(0.2, 0.7);
  w.wind_speed_max_m_s = w.wind_speed_m_s * (1.0 + random_.uniform(0.2, 0.8));
  w.wind_direction_deg =
      wrap_deg(o.mean_wind_direction_deg + 30.0 * std::sin(2.0 * kPi * t_s / (9.0 * 3600.0)) +
               direction_noise_deg_.step(random_, dt_s));
  const double spread_deg = random_.uniform(10.0, 40.0);
  w.wind_direction_min_deg = wrap_deg(w.wind_direction_deg - spread_deg);
  w.wind_direction_max_deg =
      wrap_deg(w.wind_direction_deg + spread_deg * random_.uniform(0.6, 1.0));
  return w;
}

}  // namespace rv::firmware::sensor_sim
