// SPA sections 3.1-3.10 (Reda & Andreas 2004, NREL/TP-560-34302 rev. 2008); equation
// numbers are the paper's.
#include "spa_geocentric.hpp"

#include <array>
#include <span>

#include "spa_periodic_terms.hpp"

namespace rv::sun::detail {
namespace {

// Sum of A cos(B + C·JME) over one row group of Table A4.2 (Eqs. 9-10).
double periodic_sum(std::span<const EarthPeriodicTerm> terms, double jme) {
  double sum = 0.0;
  for (const EarthPeriodicTerm& term : terms)
    sum += term.a * std::cos(term.b + term.c * jme);
  return sum;
}

// (X0 + X1·JME + X2·JME² + …) / 1e8 (Eq. 11), in radians (L, B) or AU (R).
template <std::size_t N>
double earth_value(const std::array<std::span<const EarthPeriodicTerm>, N>& groups, double jme) {
  double value = 0.0;
  // Horner evaluation of the polynomial in JME whose coefficients are the group sums.
  for (std::size_t i = N; i-- > 0;)
    value = value * jme + periodic_sum(groups[i], jme);
  return value / 1.0e8;
}

double cubic(double a, double b, double c, double d, double x) {
  return ((a * x + b) * x + c) * x + d;
}

}  // namespace

double wrap_0_360(double angle_deg) {
  double wrapped = std::fmod(angle_deg, 360.0);
  if (wrapped < 0.0)
    wrapped += 360.0;
  return wrapped >= 360.0 ? 0.0 : wrapped;
}

double wrap_pm180(double angle_deg) {
  const double wrapped = wrap_0_360(angle_deg + 180.0) - 180.0;
  return wrapped;
}

double wrap_0_1(double fraction) {
  double wrapped = fraction - std::floor(fraction);
  return wrapped >= 1.0 ? 0.0 : wrapped;
}

double julian_day(int year, int month, int day, int hour, int minute, double second,
                  double delta_ut1_s, double timezone_h) {
  // Eq. 4: D includes the fraction of the day in UT1.
  const double day_decimal =
      day + (hour - timezone_h + (minute + (second + delta_ut1_s) / 60.0) / 60.0) / 24.0;
  int y = year;
  int m = month;
  if (m < 3) {  // January and February count as months 13 and 14 of the previous year
    m += 12;
    --y;
  }
  // INT is truncation toward zero; Y + 4716 > 0 over the valid range (year ≥ −2000).
  double jd =
      std::trunc(365.25 * (y + 4716.0)) + std::trunc(30.6001 * (m + 1.0)) + day_decimal - 1524.5;
  if (jd > 2299160.0) {  // Gregorian calendar: B = 2 − A + INT(A/4), A = INT(Y/100)
    const double a = std::trunc(y / 100.0);
    jd += 2.0 - a + std::trunc(a / 4.0);
  }
  return jd;
}

GeocentricSun geocentric_sun(double julian_day_ut, double delta_t_s) {
  GeocentricSun sun{};
  sun.julian_day = julian_day_ut;
  sun.julian_ephemeris_day = julian_day_ut + delta_t_s / 86400.0;                   // Eq. 5
  sun.julian_century = (julian_day_ut - 2451545.0) / 36525.0;                       // Eq. 6
  sun.julian_ephemeris_century = (sun.julian_ephemeris_day - 2451545.0) / 36525.0;  // Eq. 7
  sun.julian_ephemeris_millennium = sun.julian_ephemeris_century / 10.0;            // Eq. 8
  const double jme = sun.julian_ephemeris_millennium;
  const double jce = sun.julian_ephemeris_century;

  // Section 3.2: Earth heliocentric longitude, latitude (degrees) and radius vector (AU).
  sun.heliocentric_longitude_deg = wrap_0_360(degrees(earth_value(kEarthLongitudeTerms, jme)));
  sun.heliocentric_latitude_deg = degrees(earth_value(kEarthLatitudeTerms, jme));
  sun.radius_au = earth_value(kEarthRadiusTerms, jme);

  // Section 3.3: geocentric longitude and latitude (Eqs. 13-14).
  sun.geocentric_longitude_deg = wrap_0_360(sun.heliocentric_longitude_deg + 180.0);
  sun.geocentric_latitude_deg = -sun.heliocentric_latitude_deg;

  // Section 3.4: nutation. Fundamental arguments in degrees (Eqs. 15-19): mean elongation
  // of the moon from the sun, mean anomalies of the sun and the moon, the moon's argument
  // of latitude and the longitude of its ascending node.
  const std::array<double, 5> x = {cubic(1.0 / 189474.0, -0.0019142, 445267.11148, 297.85036, jce),
                                   cubic(-1.0 / 300000.0, -0.0001603, 35999.05034, 357.52772, jce),
                                   cubic(1.0 / 56250.0, 0.0086972, 477198.867398, 134.96298, jce),
                                   cubic(1.0 / 327270.0, -0.0036825, 483202.017538, 93.27191, jce),
                                   cubic(1.0 / 450000.0, 0.0020708, -1934.136261, 125.04452, jce)};
  double sum_psi = 0.0;
  double sum_epsilon = 0.0;
  for (const NutationTerm& term : kNutationTerms) {
    double argument_deg = 0.0;
    for (std::size_t j = 0; j < x.size(); ++j)
      argument_deg += x[j] * term.y[j];
    const double argument = radians(argument_deg);
    sum_psi += (term.a + term.b * jce) * std::sin(argument);      // Eq. 20
    sum_epsilon += (term.c + term.d * jce) * std::cos(argument);  // Eq. 21
  }
  sun.nutation_longitude_deg = sum_psi / 36000000.0;      // Eq. 22 (0.0001″ → degrees)
  sun.nutation_obliquity_deg = sum_epsilon / 36000000.0;  // Eq. 23

  // Section 3.5: mean obliquity of the ecliptic in arc seconds (Eq. 24, Laskar's series
  // in U = JME/10, valid for |U| < 1), then the true obliquity (Eq. 25).
  const double u = jme / 10.0;
  constexpr std::array<double, 11> kObliquityArcsec = {
      84381.448, -4680.93, -1.55, 1999.25, -51.38, -249.67, -39.05, 7.12, 27.87, 5.79, 2.45};
  double epsilon0_arcsec = 0.0;
  for (std::size_t i = kObliquityArcsec.size(); i-- > 0;)
    epsilon0_arcsec = epsilon0_arcsec * u + kObliquityArcsec[i];
  sun.true_obliquity_deg = epsilon0_arcsec / 3600.0 + sun.nutation_obliquity_deg;

  // Section 3.6: aberration correction (Eq. 26); section 3.7: apparent longitude (Eq. 27).
  sun.aberration_deg = -20.4898 / (3600.0 * sun.radius_au);
  sun.apparent_longitude_deg =
      sun.geocentric_longitude_deg + sun.nutation_longitude_deg + sun.aberration_deg;

  // Section 3.8: mean sidereal time at Greenwich (Eq. 28) reduced to
  // [0, 360), then apparent (Eq. 29).
  const double jc = sun.julian_century;
  const double nu0_deg = wrap_0_360(280.46061837 + 360.98564736629 * (julian_day_ut - 2451545.0) +
                                    jc * jc * (0.000387933 - jc / 38710000.0));
  const double epsilon = radians(sun.true_obliquity_deg);
  sun.apparent_sidereal_time_deg = nu0_deg + sun.nutation_longitude_deg * std::cos(epsilon);

  // Sections 3.9-3.10: geocentric right ascension (Eq. 30) and declination (Eq. 31).
  const double lambda = radians(sun.apparent_longitude_deg);
  const double beta = radians(sun.geocentric_latitude_deg);
  sun.right_ascension_deg = wrap_0_360(
      degrees(std::atan2(std::sin(lambda) * std::cos(epsilon) - std::tan(beta) * std::sin(epsilon),
                         std::cos(lambda))));
  sun.declination_deg = degrees(std::asin(std::sin(beta) * std::cos(epsilon) +
                                          std::cos(beta) * std::sin(epsilon) * std::sin(lambda)));
  return sun;
}

}  // namespace rv::sun::detail
