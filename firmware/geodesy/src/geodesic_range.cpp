#include "rv/firmware/geodesy/geodesic_range.hpp"

#include <GeographicLib/Geodesic.hpp>

#include <cmath>

#include "rv/firmware/geodesy/geodetic_point.hpp"

namespace rv::firmware::geodesy {

namespace {
// GeographicLib returns azimuths in [-180, 180]; records use [0, 360).
double compass_deg(double azimuth_deg) {
  double wrapped = std::fmod(azimuth_deg, 360.0);
  if (wrapped < 0.0)
    wrapped += 360.0;
  return wrapped >= 360.0 ? 0.0 : wrapped;
}
}  // namespace

GeodesicRange geodesic_inverse(double lat1_deg, double lon1_deg, double lat2_deg, double lon2_deg) {
  check_latitude(lat1_deg, "lat1_deg");
  check_longitude(lon1_deg, "lon1_deg");
  check_latitude(lat2_deg, "lat2_deg");
  check_longitude(lon2_deg, "lon2_deg");
  double distance_m = 0.0;
  double azimuth1_deg = 0.0;
  double azimuth2_deg = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(lat1_deg, lon1_deg, lat2_deg, lon2_deg, distance_m,
                                           azimuth1_deg, azimuth2_deg);
  GeodesicRange range;
  range.distance_m = distance_m;
  range.forward_azimuth_deg = compass_deg(azimuth1_deg);
  range.arrival_azimuth_deg = compass_deg(azimuth2_deg);
  range.back_azimuth_deg = compass_deg(azimuth2_deg + 180.0);
  return range;
}

}  // namespace rv::firmware::geodesy
