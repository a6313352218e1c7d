#pragma once
// Solar position by the NREL Solar Position Algorithm (SPA): I. Reda and A. Andreas,
// "Solar Position Algorithm for Solar Radiation Applications", NREL/TP-560-34302,
// revised January 2008 (also Solar Energy 76 (2004) 577-589). Uncertainty ±0.0003° in zenith and
// azimuth for years −2000…6000 (paper, abstract and section 4). See
// docs/reference/solar-position.md.
#include <optional>

#include "rv/core/vec3.hpp"

#include "rv/sun/iso8601.hpp"

namespace rv::sun {

// Inputs in the paper's units (section 3 and Table A5.1). Every field is validated by
// solar_position() with the ranges of the paper's reference code (spa.c validate_inputs);
// a bad value raises rv::Error naming the field.
struct SolarPositionInput {
  int year = 2000;         // −2000 … 6000 (proleptic Julian before 1582-10-15, Gregorian after)
  int month = 1;           // 1 … 12
  int day = 1;             // 1 … days in the month
  int hour = 0;            // 0 … 24 (24 only as 24:00:00), local standard time
  int minute = 0;          // 0 … 59
  double second = 0;       // [0, 60)
  double timezone_h = 0;   // local standard time − UT, hours, |tz| ≤ 18 (Denver: −7)
  double delta_ut1_s = 0;  // UT1 − UTC, seconds, (−1, 1) (IERS Bulletin A)
  double delta_t_s = 69.2;   // ΔT = TT − UT1, seconds, |ΔT| ≤ 8000 (see the reference doc)
  double latitude_deg = 0;   // geodetic latitude, north positive, −90 … 90
  double longitude_deg = 0;  // east positive, −180 … 180
  double elevation_m = 0;    // above mean sea level, ≥ −6,500,000
  double pressure_hpa = 1013.25;            // annual mean local pressure (hPa = mbar), 0 … 5000
  double temperature_c = 15;                // annual mean local temperature, (−273, 6000]
  double surface_slope_deg = 0;             // surface tilt from horizontal, |ω| ≤ 360
  double surface_azimuth_rotation_deg = 0;  // γ, from south, positive west, |γ| ≤ 360
  double atmospheric_refraction_deg = 0.5667;  // refraction at sunrise/sunset, |r| ≤ 5
};

struct SolarPosition {
  // Time (section 3.1).
  double julian_day = 0;            // JD, UT (Eq. 4)
  double julian_ephemeris_day = 0;  // JDE, TT (Eq. 5)
  // Earth heliocentric position (section 3.2) and geocentric sun (sections 3.3-3.10).
  double heliocentric_longitude_deg = 0;      // L, 0 … 360
  double heliocentric_latitude_deg = 0;       // B
  double earth_sun_distance_au = 0;           // R, radius vector
  double nutation_longitude_deg = 0;          // Δψ (Eq. 22)
  double nutation_obliquity_deg = 0;          // Δε (Eq. 23)
  double true_obliquity_deg = 0;              // ε (Eq. 25)
  double aberration_deg = 0;                  // Δτ (Eq. 26)
  double apparent_sun_longitude_deg = 0;      // λ (Eq. 27)
  double apparent_sidereal_time_deg = 0;      // ν, Greenwich (Eq. 29)
  double geocentric_right_ascension_deg = 0;  // α, 0 … 360 (Eq. 30)
  double geocentric_declination_deg = 0;      // δ (Eq. 31)
  double observer_hour_angle_deg = 0;         // H, 0 … 360 (Eq. 32)
  // Topocentric sun as seen by the observer (sections 3.12-3.16).
  double right_ascension_deg = 0;   // α' (Eq. 38)
  double declination_deg = 0;       // δ' (Eq. 39)
  double hour_angle_deg = 0;        // H' (Eq. 40), −180 … 180 (west positive)
  double elevation_deg = 0;         // e, with refraction when applied (Eq. 43)
  double zenith_deg = 0;            // θ = 90 − e (Eq. 44)
  double azimuth_deg = 0;           // Φ, eastward from north, 0 … 360 (Eq. 46)
  double incidence_deg = 0;         // I on the surface (ω, γ) (Eq. 47)
  bool refraction_applied = false;  // false when the sun is below −(radius + refraction)
  // Appendix A.1 and A.2.
  double equation_of_time_min = 0;  // E = apparent − mean solar time, minutes (Eq. A1)
  // Local standard time hours in [0, 24) of the UT day of the input date (paper A.2);
  // sunrise and sunset are empty when the sun does not cross −0.8333° that day (polar
  // day or night). Transit is always given.
  std::optional<double> sunrise_h;
  std::optional<double> transit_h;
  std::optional<double> sunset_h;
  // Apparent angular radius of the sun's disk from R (IAU 2015 nominal solar radius).
  double sun_angular_radius_deg = 0;
};

// The whole SPA for one instant and place; throws rv::Error for an invalid input (naming
// the field) or a non-finite intermediate (never expected inside the valid ranges).
SolarPosition solar_position(const SolarPositionInput& input);

// Unit vector toward the sun's (refracted) centre in the local ENU frame (x east, y north,
// z up) from zenith and azimuth.
rv::Vec3 sun_direction_enu(const SolarPosition& position);

// The input for a local civil time at a place (other fields at their defaults).
SolarPositionInput solar_position_input(const CivilTime& time, double latitude_deg,
                                        double longitude_deg, double elevation_m);

// Apparent radius of the solar disk at a distance in AU: asin(R_sun / d), R_sun = 695,700 km
// (IAU 2015 Resolution B3), 1 AU = 149,597,870.7 km (IAU 2012 Resolution B2).
double sun_angular_radius_deg(double earth_sun_distance_au);

}  // namespace rv::sun
