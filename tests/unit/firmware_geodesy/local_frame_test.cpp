// The rig's ENU frame: axes, round trips to < 1 mm over 10 km, agreement with the geodesic.
#include <doctest/doctest.h>

#include <cmath>

#include "rv/core/error.hpp"
#include "rv/firmware/geodesy/geodesic_range.hpp"
#include "rv/firmware/geodesy/local_frame.hpp"

using namespace rv::firmware::geodesy;

namespace {
// The first fix of bu353s4.log (Hamilton, NZ): 37 47.0873' S, 175 18.8938' E, h = 59.9 + 23.7.
const GeodeticPoint kRig{-(37.0 + 47.0873 / 60.0), 175.0 + 18.8938 / 60.0, 83.6};

double norm(const EnuPoint& a, const EnuPoint& b) {
  return std::hypot(a.east_m - b.east_m, a.north_m - b.north_m, a.up_m - b.up_m);
}
}  // namespace

TEST_CASE("the origin is (0, 0, 0), x east, y north, z up") {
  const LocalFrame frame(kRig);
  const EnuPoint origin = frame.to_enu(kRig);
  CHECK(norm(origin, EnuPoint{}) < 1e-9);

  const EnuPoint north =
      frame.to_enu({kRig.latitude_deg + 0.01, kRig.longitude_deg, kRig.height_m});
  CHECK(north.north_m > 1100.0);
  CHECK(std::abs(north.east_m) < 1e-6);
  CHECK(north.up_m < 0.0);  // the ellipsoid curves away below the tangent plane

  const EnuPoint east = frame.to_enu({kRig.latitude_deg, kRig.longitude_deg + 0.01, kRig.height_m});
  CHECK(east.east_m > 800.0);  // cos(37.8 deg) shorter than a degree of latitude
  // A parallel is not a great circle: it bends towards the nearer pole, here the south one,
  // by x^2 tan(lat) / (2 R), about 5 cm at 880 m.
  CHECK(east.north_m < -0.02);
  CHECK(east.north_m > -0.1);

  const EnuPoint up = frame.to_enu({kRig.latitude_deg, kRig.longitude_deg, kRig.height_m + 10.0});
  CHECK(std::abs(up.up_m - 10.0) < 1e-6);
  CHECK(std::abs(up.east_m) < 1e-6);
  CHECK(std::abs(up.north_m) < 1e-6);
}

TEST_CASE("ENU -> geodetic -> ENU round trip is better than 1 mm out to 10 km") {
  for (const GeodeticPoint& origin :
       {kRig, GeodeticPoint{0.0, 0.0, 0.0}, GeodeticPoint{89.99, 45.0, 2000.0},
        GeodeticPoint{-60.0, 179.99, -30.0}}) {
    const LocalFrame frame(origin);
    for (int i = 0; i < 24; ++i) {
      const double bearing = i * 15.0 * std::acos(-1.0) / 180.0;
      for (const double range_m : {1.0, 500.0, 10'000.0}) {
        const EnuPoint point{range_m * std::sin(bearing), range_m * std::cos(bearing),
                             (i % 3 - 1) * 150.0};
        const EnuPoint back = frame.to_enu(frame.to_geodetic(point));
        CAPTURE(origin.latitude_deg);
        CAPTURE(range_m);
        CHECK(norm(point, back) < 1e-3);
      }
    }
  }
}

TEST_CASE("the ENU distance to a target 10 km away matches the geodesic within centimetres") {
  // On the ellipsoid (h = 0), where the geodesic lies: at height h the chord would be longer
  // by about d h / R (0.13 m at 10 km and 84 m).
  const GeodeticPoint rig{kRig.latitude_deg, kRig.longitude_deg, 0.0};
  const LocalFrame frame(rig);
  const GeodeticPoint target{rig.latitude_deg + 0.06, rig.longitude_deg + 0.05, 0.0};
  const EnuPoint enu = frame.to_enu(target);
  const auto range = geodesic_inverse(rig.latitude_deg, rig.longitude_deg, target.latitude_deg,
                                      target.longitude_deg);
  REQUIRE(range.distance_m > 7000.0);
  REQUIRE(range.distance_m < 12000.0);
  // The straight chord is shorter than the arc by about d^3 / (24 R^2), ~1 mm at 10 km.
  CHECK(std::abs(std::hypot(enu.east_m, enu.north_m, enu.up_m) - range.distance_m) < 0.005);
  const double enu_bearing_deg = std::atan2(enu.east_m, enu.north_m) * 180.0 / std::acos(-1.0);
  CHECK(std::abs(enu_bearing_deg - range.forward_azimuth_deg) < 0.01);
}

TEST_CASE("a frame at the pole and across the antimeridian still round-trips") {
  const LocalFrame pole({90.0, 0.0, 0.0});
  const GeodeticPoint near_pole = pole.to_geodetic({0.0, -1000.0, 0.0});
  CHECK(near_pole.latitude_deg < 90.0);
  CHECK(norm(pole.to_enu(near_pole), EnuPoint{0.0, -1000.0, 0.0}) < 1e-3);

  const LocalFrame dateline({0.0, 180.0, 0.0});
  const EnuPoint across = dateline.to_enu({0.0, -179.99, 0.0});  // just east of 180
  CHECK(across.east_m > 1000.0);
  CHECK(across.east_m < 1200.0);
}

TEST_CASE("an invalid origin or point names the field") {
  CHECK_THROWS_WITH_AS(LocalFrame({95.0, 0.0, 0.0}),
                       doctest::Contains("field 'origin.latitude_deg'"), rv::Error);
  const LocalFrame frame(kRig);
  CHECK_THROWS_WITH_AS((void)frame.to_enu({0.0, 0.0, std::nan("")}),
                       doctest::Contains("field 'point.height_m'"), rv::Error);
  CHECK_THROWS_WITH_AS((void)frame.to_geodetic({INFINITY, 0.0, 0.0}),
                       doctest::Contains("field 'point.east_m'"), rv::Error);
}
