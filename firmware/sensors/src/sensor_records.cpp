#include "rv/firmware/sensors/sensor_records.hpp"

namespace rv::firmware::sensors {

const char* to_string(FixQuality quality) noexcept {
  switch (quality) {
    case FixQuality::none:
      return "none";
    case FixQuality::gps:
      return "gps";
    case FixQuality::dgps:
      return "dgps";
    case FixQuality::pps:
      return "pps";
    case FixQuality::rtk:
      return "rtk";
    case FixQuality::float_rtk:
      return "float-rtk";
    case FixQuality::estimated:
      return "estimated";
    case FixQuality::manual:
      return "manual";
    case FixQuality::simulation:
      return "simulation";
  }
  return "unknown";
}

const char* to_string(FixMode mode) noexcept {
  switch (mode) {
    case FixMode::no_fix:
      return "no-fix";
    case FixMode::fix_2d:
      return "2d";
    case FixMode::fix_3d:
      return "3d";
  }
  return "unknown";
}

const char* to_string(SensorSource source) noexcept {
  switch (source) {
    case SensorSource::nmea:
      return "nmea";
    case SensorSource::gpsd:
      return "gpsd";
    case SensorSource::wxt:
      return "wxt";
  }
  return "unknown";
}

const char* to_string(WindReference reference) noexcept {
  switch (reference) {
    case WindReference::true_north:
      return "true-north";
    case WindReference::magnetic_north:
      return "magnetic-north";
    case WindReference::instrument_north_mark:
      return "instrument-north-mark";
    case WindReference::relative_apparent:
      return "relative-apparent";
    case WindReference::relative_true:
      return "relative-true";
  }
  return "unknown";
}

bool MetSample::empty() const noexcept {
  return !air_temperature_c && !relative_humidity_percent && !pressure_pa && !dew_point_c &&
         !wind_direction_deg && !wind_direction_min_deg && !wind_direction_max_deg &&
         !wind_speed_m_s && !wind_speed_min_m_s && !wind_speed_max_m_s && !rain_accumulation_mm &&
         !rain_duration_s && !rain_intensity_mm_h && !water_temperature_c &&
         !global_horizontal_irradiance_w_m2 && !heating_temperature_c && !supply_voltage_v;
}

}  // namespace rv::firmware::sensors
