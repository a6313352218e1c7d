#pragma once
// The records the sensor parsers produce: one GNSS fix per receiver epoch, one met sample per
// weather message, one PPS/TOFF sample per gpsd report. Every measured quantity is optional:
// a field is set only when the source sent a valid value for it. Units are SI (or named in the
// field: _deg, _c, _mm, _mm_h) and every record carries the CLOCK_MONOTONIC time at which its
// first line was received (the transport supplies it; the parsers never read a clock).
#include <cstdint>
#include <optional>
#include <string>

namespace rv::firmware::sensors {

// GGA field 6, "GPS quality indicator" (NMEA 0183 v4.11): the meaning of each value.
enum class FixQuality : std::uint8_t {
  none = 0,        // fix not available or invalid
  gps = 1,         // autonomous GNSS (SPS)
  dgps = 2,        // differential (SBAS, DGPS beacon)
  pps = 3,         // precise positioning service (P(Y) code)
  rtk = 4,         // real-time kinematic, integer ambiguities fixed
  float_rtk = 5,   // real-time kinematic, float ambiguities
  estimated = 6,   // dead reckoning
  manual = 7,      // manual input / surveyed position
  simulation = 8,  // simulator
};

// GSA field 2 or gpsd TPV "mode".
enum class FixMode : std::uint8_t { no_fix = 1, fix_2d = 2, fix_3d = 3 };

const char* to_string(FixQuality quality) noexcept;
const char* to_string(FixMode mode) noexcept;

// Which parser produced a record.
enum class SensorSource : std::uint8_t { nmea, gpsd, wxt };
const char* to_string(SensorSource source) noexcept;

struct GnssFix {
  std::int64_t monotonic_ns = 0;  // receipt of the epoch's first sentence (or the gpsd TPV)
  SensorSource source = SensorSource::nmea;
  std::string talker{};  // NMEA talker of the position sentence ("GP", "GN"...)

  // UTC of the epoch, milliseconds since 1970-01-01T00:00:00Z (leap seconds not counted, as
  // POSIX time). Set when a date is known (RMC, ZDA, or a date seen earlier in the stream).
  std::optional<std::int64_t> utc_unix_ms{};
  // UTC time of day of the epoch in ms since midnight, set whenever the sentences carry one.
  std::optional<std::int32_t> utc_time_of_day_ms{};

  std::optional<double> latitude_deg{};          // WGS84, north positive
  std::optional<double> longitude_deg{};         // WGS84, east positive
  std::optional<double> altitude_msl_m{};        // above mean sea level (geoid)
  std::optional<double> geoid_separation_m{};    // geoid above the WGS84 ellipsoid
  std::optional<double> ellipsoidal_height_m{};  // = altitude_msl_m + geoid_separation_m

  std::optional<FixQuality> quality{};
  std::optional<FixMode> mode{};
  std::optional<int> satellites_used{};
  std::optional<int> satellites_in_view{};
  std::optional<double> hdop{};
  std::optional<double> vdop{};
  std::optional<double> pdop{};
  std::optional<double> dgps_age_s{};

  // GST pseudorange error statistics, 1 sigma, metres (NMEA GST or gpsd GST).
  std::optional<double> range_rms_m{};
  std::optional<double> error_ellipse_major_m{};
  std::optional<double> error_ellipse_minor_m{};
  std::optional<double> error_ellipse_orientation_deg{};  // of the major axis, from true north
  std::optional<double> latitude_sigma_m{};
  std::optional<double> longitude_sigma_m{};
  std::optional<double> altitude_sigma_m{};

  // gpsd's own error estimates (TPV eph, epx, epy, epv); gpsd documents their certainty as
  // unknown, so they are kept apart from the 1-sigma GST values.
  std::optional<double> gpsd_eph_m{};
  std::optional<double> gpsd_epx_m{};
  std::optional<double> gpsd_epy_m{};
  std::optional<double> gpsd_epv_m{};

  std::optional<double> speed_m_s{};   // over ground
  std::optional<double> course_deg{};  // over ground, from true north

  bool has_position() const noexcept {
    return latitude_deg.has_value() && longitude_deg.has_value();
  }
};

// Reference of a wind direction. NMEA MWV angles are relative to the vessel/instrument
// reference direction ("R" apparent, "T" theoretical/true wind); MWD gives directions from
// true and magnetic north; a WXT's ASCII directions are relative to its north mark, which the
// rig aligns with true north when it installs the station.
enum class WindReference : std::uint8_t {
  true_north,
  magnetic_north,
  instrument_north_mark,
  relative_apparent,
  relative_true,
};
const char* to_string(WindReference reference) noexcept;

struct MetSample {
  std::int64_t monotonic_ns = 0;
  SensorSource source = SensorSource::wxt;

  std::optional<double> air_temperature_c{};
  std::optional<double> relative_humidity_percent{};
  std::optional<double> pressure_pa{};
  std::optional<double> dew_point_c{};

  // Direction the wind blows FROM, degrees; wind_reference says from what.
  std::optional<double> wind_direction_deg{};
  std::optional<double> wind_direction_min_deg{};
  std::optional<double> wind_direction_max_deg{};
  std::optional<WindReference> wind_reference{};
  std::optional<double> wind_speed_m_s{};      // average (WXT Sm) or the only speed sent
  std::optional<double> wind_speed_min_m_s{};  // WXT Sn
  std::optional<double> wind_speed_max_m_s{};  // WXT Sx (gust)

  std::optional<double> rain_accumulation_mm{};  // since the station's last reset
  std::optional<double> rain_duration_s{};
  std::optional<double> rain_intensity_mm_h{};

  std::optional<double> water_temperature_c{};
  std::optional<double> global_horizontal_irradiance_w_m2{};  // pyranometer channel

  // Station health (WXT supervisor message).
  std::optional<double> heating_temperature_c{};
  std::optional<double> supply_voltage_v{};

  bool empty() const noexcept;
};

// A gpsd PPS or TOFF report: the true time of an event and the system clock when it was seen.
enum class TimeOffsetKind : std::uint8_t { pps, toff };
struct PpsSample {
  std::int64_t monotonic_ns = 0;
  TimeOffsetKind kind = TimeOffsetKind::pps;
  std::int64_t real_unix_ns = 0;          // real_sec, real_nsec: the true UTC of the event
  std::int64_t clock_unix_ns = 0;         // clock_sec, clock_nsec: the system clock at the event
  std::int64_t offset_ns = 0;             // real - clock: add to the system clock to get UTC
  std::optional<int> precision_log2_s{};  // gpsd "precision", log2 seconds
};

}  // namespace rv::firmware::sensors
