// UTM/UPS and MGRS against GeoConvert(1)'s documented examples, poles and the antimeridian.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "rv/core/error.hpp"
#include "rv/firmware/geodesy/grid_reference.hpp"

using rv::firmware::geodesy::mgrs_of;
using rv::firmware::geodesy::utm_of;

TEST_CASE("33.3N 44.4E (Baghdad): GeoConvert man page, 38n 444140.54 3684706.36") {
  const auto utm = utm_of(33.3, 44.4);
  CHECK(utm.zone == 38);
  CHECK(utm.northern);
  CHECK(utm.designator == "38n");
  CHECK(std::abs(utm.easting_m - 444140.54) < 0.005);
  CHECK(std::abs(utm.northing_m - 3684706.36) < 0.005);
  CHECK(mgrs_of(33.3, 44.4) == "38SMB4414084706");  // truncated to the metre
  CHECK(mgrs_of(33.3, 44.4, 0) == "38SMB");
}

TEST_CASE("GeoConvert examples: E44d24 N33d20 at 1 km, 79.9S 6.1E, 1S 3E") {
  // echo E44d24 N33d20 | GeoConvert -m -p -3 => 38SMB4488
  CHECK(mgrs_of(33.0 + 20.0 / 60.0, 44.4, 2) == "38SMB4488");
  // 79.9S 6.1E => 32CMS4324728161 (standard UTM zone = 32); at -p -3 => 32CMS4328
  CHECK(mgrs_of(-79.9, 6.1) == "32CMS4324728161");
  CHECK(mgrs_of(-79.9, 6.1, 2) == "32CMS4328");
  // echo -1 3 | GeoConvert -u => 31s 500000 9889470
  const auto utm = utm_of(-1.0, 3.0);
  CHECK(utm.designator == "31s");
  CHECK_FALSE(utm.northern);
  CHECK(std::abs(utm.easting_m - 500000.0) < 0.5);
  CHECK(std::abs(utm.northing_m - 9889470.0) < 0.5);
}

TEST_CASE("the poles are UPS (zone 0) at the false origin 2000 km, 2000 km") {
  for (const double latitude : {90.0, -90.0}) {
    CAPTURE(latitude);
    const auto ups = utm_of(latitude, 0.0);
    CHECK(ups.zone == 0);
    CHECK(ups.northern == (latitude > 0));
    CHECK(ups.designator == (latitude > 0 ? "n" : "s"));
    CHECK(std::abs(ups.easting_m - 2000000.0) < 1e-6);
    CHECK(std::abs(ups.northing_m - 2000000.0) < 1e-6);
    const std::string mgrs = mgrs_of(latitude, 0.0);
    CHECK(mgrs.front() == (latitude > 0 ? 'Z' : 'B'));  // UPS band letters east of 0
  }
  CHECK(utm_of(84.5, 0.0).zone == 0);   // north of 84N
  CHECK(utm_of(83.9, 0.0).zone == 31);  // still UTM
  CHECK(utm_of(-80.5, 0.0).zone == 0);  // south of 80S
}

TEST_CASE("the antimeridian: 180E and 180W are the same place in zone 1, 179.9E is zone 60") {
  const auto east = utm_of(10.0, 180.0);
  const auto west = utm_of(10.0, -180.0);
  CHECK(east.zone == 1);
  CHECK(west.zone == 1);
  CHECK(east.easting_m == doctest::Approx(west.easting_m));
  CHECK(utm_of(10.0, 179.9).zone == 60);
  CHECK(utm_of(10.0, 540.0 - 0.1).zone == 60);  // wrapped longitude
}

TEST_CASE("Norway and Svalbard exceptions of the standard zones") {
  CHECK(utm_of(60.0, 4.0).zone == 32);   // southwest Norway: zone 32V is widened
  CHECK(utm_of(78.0, 10.0).zone == 33);  // Svalbard: 32X is not used
}

TEST_CASE("invalid inputs name the field") {
  CHECK_THROWS_WITH_AS((void)utm_of(-91.0, 0.0), doctest::Contains("field 'latitude_deg'"),
                       rv::Error);
  CHECK_THROWS_WITH_AS((void)mgrs_of(0.0, 1e9), doctest::Contains("field 'longitude_deg'"),
                       rv::Error);
  CHECK_THROWS_WITH_AS((void)mgrs_of(0.0, 0.0, 12), doctest::Contains("field 'digits'"), rv::Error);
}
