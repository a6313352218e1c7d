#pragma once
// Range and bearing between two WGS84 points along the geodesic (the shortest path on the
// ellipsoid), e.g. from the rig to a named target, through GeographicLib::Geodesic::WGS84()
// (Karney, "Algorithms for geodesics", J. Geodesy 87, 43-55, 2013; accurate to ~15 nm).
namespace rv::firmware::geodesy {

struct GeodesicRange {
  double distance_m = 0.0;
  // Azimuths in [0, 360) degrees, clockwise from true north.
  double forward_azimuth_deg = 0.0;  // at point 1, towards point 2
  double arrival_azimuth_deg = 0.0;  // at point 2, continuing away from point 1 (azi2)
  double back_azimuth_deg = 0.0;     // at point 2, towards point 1: arrival + 180
};

// Throws rv::Error naming the invalid field ("lat1_deg", "lon2_deg", ...). For coincident or
// antipodal points the azimuths are one of the many valid ones.
GeodesicRange geodesic_inverse(double lat1_deg, double lon1_deg, double lat2_deg, double lon2_deg);

}  // namespace rv::firmware::geodesy
