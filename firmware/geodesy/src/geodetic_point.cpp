#include "rv/firmware/geodesy/geodetic_point.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "rv/core/error.hpp"

namespace rv::firmware::geodesy {

namespace {

std::string shown(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

[[noreturn]] void reject(double value, std::string_view field, std::string expected) {
  throw Error(
      ErrorContext{
          .field = std::string(field), .expected = std::move(expected), .got = shown(value)},
      "invalid geodetic value");
}

}  // namespace

void check_latitude(double latitude_deg, std::string_view field) {
  if (!std::isfinite(latitude_deg) || latitude_deg < -90.0 || latitude_deg > 90.0)
    reject(latitude_deg, field, "a latitude in [-90, 90] degrees");
}

void check_longitude(double longitude_deg, std::string_view field) {
  if (!std::isfinite(longitude_deg) || longitude_deg < -540.0 || longitude_deg > 540.0)
    reject(longitude_deg, field, "a finite longitude in [-540, 540] degrees");
}

void check_finite(double value, std::string_view field) {
  if (!std::isfinite(value))
    reject(value, field, "a finite number");
}

void check_point(const GeodeticPoint& point, std::string_view field) {
  const std::string prefix = field.empty() ? std::string() : std::string(field) + ".";
  check_latitude(point.latitude_deg, prefix + "latitude_deg");
  check_longitude(point.longitude_deg, prefix + "longitude_deg");
  check_finite(point.height_m, prefix + "height_m");
}

double ellipsoidal_height_m(double msl_altitude_m, double geoid_separation_m) {
  check_finite(msl_altitude_m, "msl_altitude_m");
  check_finite(geoid_separation_m, "geoid_separation_m");
  return msl_altitude_m + geoid_separation_m;
}

}  // namespace rv::firmware::geodesy
