// The latitude-longitude sphere: exact solid angles (4π, and π for the cosine-weighted upper
// hemisphere, even at the poles and for rows straddling the horizon), direction round trips,
// the compass convention, the map's validation and its EXR round trip.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include <unistd.h>

#include "rv/core/error.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/sphere/sphere_map.hpp"

namespace rv::sphere {
namespace {

constexpr double kPi = std::numbers::pi;

TEST_CASE("solid angles sum to 4π and projected solid angles to π, for any height") {
  for (const std::size_t h : {2U, 3U, 7U, 90U, 1024U, 4096U}) {
    const LatLongGrid g = LatLongGrid::with_height(h);
    long double total = 0, projected = 0;
    for (std::size_t y = 0; y < h; ++y) {
      total += static_cast<long double>(g.solid_angle_sr(y)) * static_cast<long double>(g.width());
      projected += static_cast<long double>(g.horizontal_projected_solid_angle_sr(y)) *
                   static_cast<long double>(g.width());
      CHECK(g.solid_angle_sr(y) > 0.0);
    }
    INFO("height " << h);
    CHECK(std::abs(static_cast<double>(total) / (4 * kPi) - 1) < 1e-12);
    CHECK(std::abs(static_cast<double>(projected) / kPi - 1) < 1e-12);
  }
}

TEST_CASE("the polar row's solid angle has no cancellation error") {
  // 2^20 rows: the top row spans 1.7e-4 deg; sin(top) − sin(bottom) by subtraction would
  // keep ~5 digits (it is 4.5e-12), the product form about 10.
  const LatLongGrid g = LatLongGrid::with_height(std::size_t{1} << 20);
  // Reference: 1 − sin(π/2 − δ) = 2 sin²(δ/2), δ = π/H, in long double.
  const long double delta = std::numbers::pi_v<long double> / static_cast<long double>(g.height());
  const long double exact = 2 * std::numbers::pi_v<long double> /
                            static_cast<long double>(g.width()) * 2 * std::sin(delta / 2) *
                            std::sin(delta / 2);
  CHECK(std::abs(g.solid_angle_sr(0) / static_cast<double>(exact) - 1) < 1e-9);
}

TEST_CASE("directions: compass convention and round trips") {
  const LatLongGrid g = LatLongGrid::with_height(90);
  const auto c_north = g.coordinate_of({0, 1, 0});
  CHECK(c_north.x == doctest::Approx(0.0));
  CHECK(c_north.y == doctest::Approx(45.0));
  CHECK(g.coordinate_of({1, 0, 0}).x == doctest::Approx(45.0));    // east: a quarter round
  CHECK(g.coordinate_of({-1, 0, 0}).x == doctest::Approx(135.0));  // west
  CHECK(g.coordinate_of({0, 0, 1}).y == doctest::Approx(0.0));     // zenith: top edge
  CHECK(g.coordinate_of({0, 0, -1}).y == doctest::Approx(90.0));   // nadir: bottom edge
  CHECK(g.coordinate_of({0, 0, 0}).x == 0.0);                      // degenerate, no NaN
  double worst = 0;
  for (std::size_t y = 0; y < g.height(); ++y)
    for (std::size_t x = 0; x < g.width(); ++x) {
      const Direction d = g.direction(x, y);
      CHECK(std::abs(std::hypot(d[0], d[1], d[2]) - 1) < 1e-15);
      const auto c = g.coordinate_of(d);
      worst = std::max({worst, std::abs(c.x - (static_cast<double>(x) + 0.5)),
                        std::abs(c.y - (static_cast<double>(y) + 0.5))});
    }
  CHECK(worst < 1e-9);
  CHECK_THROWS_AS(LatLongGrid(100, 60), Error);
  CHECK_THROWS_AS(LatLongGrid(2, 1), Error);
}

image::RadianceImage uniform_sky(std::size_t h, float radiance) {
  const LatLongGrid g = LatLongGrid::with_height(h);
  auto map = make_sphere_map(g, {{.name = "G", .unit = "W m-2 sr-1 nm-1"}});
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < g.width(); ++x) {
      const std::size_t i = map.index(x, y);
      if (g.elevation_bottom_rad(y) >= -1e-12) {  // rows wholly above the horizon
        map.plane(0)[i] = radiance;
        map.extra_plane("uncertainty.G")[i] = 0.01F * radiance;
        set_pixel(map, i, Provenance::measured);
      }
    }
  return map;
}

TEST_CASE(
    "a uniform upper hemisphere gives π L on a horizontal plane, and the solid angles close to "
    "4π") {
  for (const std::size_t h : {4U, 64U, 361U}) {
    const auto map = uniform_sky(h, 0.25F);
    const SphereStatistics s = sphere_statistics(map);
    double total = 0;
    for (const double o : s.solid_angle_sr)
      total += o;
    CHECK(std::abs(total / (4 * kPi) - 1) < 1e-12);
    // Odd heights leave the row that straddles the horizon invalid.
    if (h % 2 == 0) {
      CHECK(std::abs(s.horizontal_irradiance[0] / (kPi * 0.25) - 1) < 1e-12);
      CHECK(s.upper_invalid_projected_sr == 0.0);
    } else {
      CHECK(s.upper_invalid_projected_sr > 0.0);
      CHECK(s.horizontal_irradiance[0] < kPi * 0.25);
    }
    CHECK(s.horizontal_irradiance_sigma[0] > 0.0);
    CHECK(s.horizontal_irradiance_sigma[0] <
          0.01 * s.horizontal_irradiance[0]);  // independent errors average down
  }
}

TEST_CASE("sphere map validation names what is wrong, and the map survives an EXR round trip") {
  auto map = uniform_sky(8, 1.0F);
  CHECK_NOTHROW((void)check_sphere_map(map, "sky.exr"));
  map.plane(0)[map.index(3, 7)] =
      std::numeric_limits<float>::quiet_NaN();  // an invalid pixel: allowed
  CHECK_NOTHROW((void)check_sphere_map(map, "sky.exr"));
  const auto path =
      std::filesystem::temp_directory_path() / ("rv-sphere-" + std::to_string(::getpid()) + ".exr");
  image::write_exr(path, map);
  const auto back = image::read_exr(path);
  std::filesystem::remove(path);
  CHECK(check_sphere_map(back, "sky.exr").height() == 8);
  CHECK(sphere_statistics(back).horizontal_irradiance[0] ==
        doctest::Approx(sphere_statistics(map).horizontal_irradiance[0]));

  auto bad = map;
  bad.extra_plane("provenance")[5] = 7.0F;
  CHECK_THROWS_WITH_AS((void)check_sphere_map(bad, "sky.exr"), doctest::Contains("provenance"),
                       Error);
  bad = map;
  bad.invalid_mask()[5] = 1;  // provenance says measured
  CHECK_THROWS_WITH_AS((void)check_sphere_map(bad, "sky.exr"), doctest::Contains("mask.invalid"),
                       Error);
  bad = map;
  bad.plane(0)[5] = std::numeric_limits<float>::infinity();  // a measured pixel
  CHECK_THROWS_WITH_AS((void)check_sphere_map(bad, "sky.exr"), doctest::Contains("(5, 0)"), Error);
  bad = map;
  bad.metadata().erase("sphere");
  CHECK_THROWS_WITH_AS((void)check_sphere_map(bad, "sky.exr"), doctest::Contains("schema"), Error);
  image::RadianceImage wide(20, 8, {{.name = "G"}});
  CHECK_THROWS_WITH_AS((void)check_sphere_map(wide, "sky.exr"),
                       doctest::Contains("width = 2 x height"), Error);
}

}  // namespace
}  // namespace rv::sphere
