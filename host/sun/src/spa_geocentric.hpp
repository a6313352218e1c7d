#pragma once
// The parts of the SPA that depend only on time (Reda & Andreas 2004, sections 3.1-3.10):
// Julian days, the Earth's heliocentric position, nutation, obliquity, aberration, the
// apparent sun longitude, Greenwich apparent sidereal time and the geocentric right
// ascension and declination. Shared by the position and the rise/transit/set (A.2) code.
// Private to rv_sun.
#include <cmath>
#include <numbers>

namespace rv::sun::detail {

inline double radians(double degrees) {
  return degrees * (std::numbers::pi / 180.0);
}
inline double degrees(double radians) {
  return radians * (180.0 / std::numbers::pi);
}
// Angle reduced to [0, 360) (paper section 3.2.6).
double wrap_0_360(double angle_deg);
// Angle reduced to [−180, 180).
double wrap_pm180(double angle_deg);
// Fraction reduced to [0, 1) (paper A.2, "limit to 0-1").
double wrap_0_1(double fraction);

// Eq. 4 (section 3.1.1): Julian day of a civil instant. The date is Julian before JD
// 2299160 (1582-10-15) and Gregorian after; hour/minute/second are local standard time,
// so UT = local − timezone, and UT1 = UT + ΔUT1.
double julian_day(int year, int month, int day, int hour, int minute, double second,
                  double delta_ut1_s, double timezone_h);

struct GeocentricSun {
  double julian_day;                   // JD (UT)
  double julian_ephemeris_day;         // JDE (Eq. 5)
  double julian_century;               // JC (Eq. 6)
  double julian_ephemeris_century;     // JCE (Eq. 7)
  double julian_ephemeris_millennium;  // JME (Eq. 8)
  double heliocentric_longitude_deg;   // L (Eqs. 9-12)
  double heliocentric_latitude_deg;    // B (section 3.2.7)
  double radius_au;                    // R (section 3.2.8)
  double geocentric_longitude_deg;     // Θ (Eq. 13)
  double geocentric_latitude_deg;      // β (Eq. 14)
  double nutation_longitude_deg;       // Δψ (Eq. 22)
  double nutation_obliquity_deg;       // Δε (Eq. 23)
  double true_obliquity_deg;           // ε (Eq. 25)
  double aberration_deg;               // Δτ (Eq. 26)
  double apparent_longitude_deg;       // λ (Eq. 27)
  double apparent_sidereal_time_deg;   // ν (Eq. 29)
  double right_ascension_deg;          // α (Eq. 30)
  double declination_deg;              // δ (Eq. 31)
};

// Sections 3.1.2-3.10 for a Julian day (UT) and ΔT = TT − UT1 in seconds.
GeocentricSun geocentric_sun(double julian_day_ut, double delta_t_s);

}  // namespace rv::sun::detail
