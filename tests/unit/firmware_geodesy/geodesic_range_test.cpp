// Geodesic range and azimuth against published values.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "rv/core/error.hpp"
#include "rv/firmware/geodesy/geodesic_range.hpp"

using rv::firmware::geodesy::geodesic_inverse;

namespace {
double dms(double degrees, double minutes, double seconds) {
  return degrees + minutes / 60.0 + seconds / 3600.0;
}
}  // namespace

TEST_CASE("JFK to Singapore Changi: GeodSolve(1) man page example") {
  // echo 40:38:23N 073:46:44W 01:21:33N 103:59:22E | GeodSolve -i -: -p 0
  //   => 003:18:29.9 177:29:09.2 15347628
  const auto range =
      geodesic_inverse(dms(40, 38, 23), -dms(73, 46, 44), dms(1, 21, 33), dms(103, 59, 22));
  CHECK(std::abs(range.distance_m - 15347628.0) <= 0.5);  // printed to the metre
  CHECK(std::abs(range.forward_azimuth_deg - dms(3, 18, 29.9)) < 0.05 / 3600.0);
  CHECK(std::abs(range.arrival_azimuth_deg - dms(177, 29, 9.2)) < 0.05 / 3600.0);
  CHECK(std::abs(range.back_azimuth_deg - (dms(177, 29, 9.2) + 180.0)) < 0.05 / 3600.0);
}

TEST_CASE("Wellington to Salamanca: GeographicLib's JavaScript README example") {
  // geod.Inverse(-41.32, 174.81, 40.96, -5.50) prints "The distance is 19959679.267 m."
  const auto range = geodesic_inverse(-41.32, 174.81, 40.96, -5.50);
  CHECK(std::abs(range.distance_m - 19959679.267) < 0.0005);
}

TEST_CASE("equator to pole is the WGS84 quarter meridian, heading north") {
  // GeographicLib documents the WGS84 quarter meridian as 10001965.7293127 m.
  const auto range = geodesic_inverse(0.0, 0.0, 90.0, 0.0);
  CHECK(std::abs(range.distance_m - 10001965.7293127) < 1e-6);
  CHECK(range.forward_azimuth_deg == doctest::Approx(0.0).epsilon(1e-12));
  const auto back = geodesic_inverse(90.0, 0.0, 0.0, 0.0);
  CHECK(std::abs(back.distance_m - 10001965.7293127) < 1e-6);
  CHECK(std::abs(back.forward_azimuth_deg - 180.0) < 1e-9);  // from the pole: due south
}

TEST_CASE("across the antimeridian the short way, east along the equator") {
  // One degree of the equator: a * pi / 180 with a = 6378137 m.
  const double one_degree_m = 6378137.0 * std::acos(-1.0) / 180.0;
  const auto east = geodesic_inverse(0.0, 179.5, 0.0, -179.5);
  CHECK(std::abs(east.distance_m - one_degree_m) < 1e-6);
  CHECK(std::abs(east.forward_azimuth_deg - 90.0) < 1e-9);
  CHECK(std::abs(east.back_azimuth_deg - 270.0) < 1e-9);
  const auto wrapped = geodesic_inverse(0.0, 179.5, 0.0, 180.5);  // the same point, unwrapped
  CHECK(std::abs(wrapped.distance_m - one_degree_m) < 1e-6);
}

TEST_CASE("azimuths are compass bearings, 0 up to 360 degrees") {
  const auto west = geodesic_inverse(10.0, 10.0, 10.0, 9.9);
  CHECK(west.forward_azimuth_deg > 269.0);
  CHECK(west.forward_azimuth_deg < 271.0);
  CHECK(west.back_azimuth_deg >= 0.0);
  CHECK(west.back_azimuth_deg < 91.0);
  const auto same = geodesic_inverse(10.0, 10.0, 10.0, 10.0);
  CHECK(same.distance_m == 0.0);
}

TEST_CASE("invalid coordinates are one rv::Error naming the field") {
  try {
    (void)geodesic_inverse(91.0, 0.0, 0.0, 0.0);
    FAIL("no error");
  } catch (const rv::Error& error) {
    CHECK(error.context().field == "lat1_deg");
    CHECK(std::string(error.what()) ==
          "field 'lat1_deg': invalid geodetic value: expected a latitude in [-90, 90] degrees, "
          "got 91");
  }
  CHECK_THROWS_WITH_AS((void)geodesic_inverse(0.0, std::numeric_limits<double>::quiet_NaN(), 0, 0),
                       doctest::Contains("field 'lon1_deg'"), rv::Error);
  CHECK_THROWS_WITH_AS((void)geodesic_inverse(0.0, 0.0, -90.5, 0.0),
                       doctest::Contains("field 'lat2_deg'"), rv::Error);
  CHECK_THROWS_WITH_AS((void)geodesic_inverse(0.0, 0.0, 0.0, 600.0),
                       doctest::Contains("field 'lon2_deg'"), rv::Error);
}
