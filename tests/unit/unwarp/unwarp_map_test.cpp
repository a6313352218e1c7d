// The unwarp map on its own: categories tile the sphere (4π to 1e-6), the measured solid
// angle is what the mirror's cone minus the blind spot and the mount predicts, the cache
// reads back what was written and refuses damaged files, and bad options are named.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <utility>

#include "rv/core/error.hpp"
#include "rv/unwarp/mirror_reflectance.hpp"
#include "rv/unwarp/unwarp_map.hpp"
#include "rv/unwarp/unwarp_map_cache.hpp"
#include "scratch_dir.hpp"

using namespace rv::unwarp;
using rv::calib::mirror::MirrorRole;
using rv::calib::mirror::UnifiedIntrinsics;

namespace {

constexpr double kPi = std::numbers::pi;

// An ideal paraboloid (ξ = 1) whose rim (102.68° from the axis) fits in a 1200 × 1000 frame.
UnifiedIntrinsics ideal(double gamma = 380.0) {
  UnifiedIntrinsics i;
  i.xi = 1.0;
  i.gamma1_px = i.gamma2_px = gamma;
  i.u0_px = 601.3;
  i.v0_px = 498.7;
  return i;
}

}  // namespace

TEST_CASE("the categories tile the sphere and the measured cone has the predicted solid angle") {
  UnwarpMapOptions o;
  o.height = 256;
  o.supersample = 2;
  o.mounts = {{90.0, 3.0}};
  const auto map = build_unwarp_map(ideal(), rv::calib::mirror::nominal_orientation(MirrorRole::up),
                                    1200, 1000, o);
  double total = 0;
  for (std::size_t c = 0; c < kMapCategoryCount; ++c)
    total += map.solid_angle_sr(static_cast<MapCategory>(c));
  CHECK(std::abs(total - 4 * kPi) < 1e-6);
  // The measured cone: 2π (cos 5° − cos 102.18°), less the mount's 6° of 360°. Pixels are
  // measured only when all four samples are, so the edges of the cone lose up to one pixel
  // row (0.7°) at each boundary: a few per cent.
  const double cone =
      2 * kPi * (std::cos(5.0 * kPi / 180) - std::cos(102.18 * kPi / 180)) * (1 - 6.0 / 360);
  const double measured = map.solid_angle_sr(MapCategory::measured);
  CHECK(measured < cone);
  CHECK(measured > 0.97 * cone);
  CHECK(map.count(MapCategory::blind_spot) > 0);
  CHECK(map.count(MapCategory::mount) > 0);
  CHECK(map.count(MapCategory::outside_frame) == 0);  // the whole rim is in the frame
  // Every measured sample projects into the frame with the interpolation margin.
  for (std::size_t i = 0; i < map.category.size(); ++i)
    if (map.category[i] == 0)
      for (std::size_t k = 0; k < 4; ++k) {
        REQUIRE(map.sample_u_px[i * 4 + k] >= 2.0F);
        REQUIRE(map.sample_u_px[i * 4 + k] <= 1197.0F);
      }
  // At this resolution neighbouring samples are about one frame pixel apart near the rim.
  CHECK(map.max_sample_spacing_px > 0.3);
  CHECK(map.max_sample_spacing_px < 3.0);
}

TEST_CASE("a mirror cut by the frame edge is marked outside_frame, not extrapolated") {
  UnwarpMapOptions o;
  o.height = 128;
  auto i = ideal(520.0);  // the rim circle (r ≈ 650 px) no longer fits in 1000 rows
  const auto map =
      build_unwarp_map(i, rv::calib::mirror::nominal_orientation(MirrorRole::up), 1200, 1000, o);
  CHECK(map.count(MapCategory::outside_frame) > 0);
  double total = 0;
  for (std::size_t c = 0; c < kMapCategoryCount; ++c)
    total += map.solid_angle_sr(static_cast<MapCategory>(c));
  CHECK(std::abs(total - 4 * kPi) < 1e-6);
}

TEST_CASE("the ground mirror's map covers the lower hemisphere") {
  UnwarpMapOptions o;
  o.height = 128;
  const auto map = build_unwarp_map(
      ideal(), rv::calib::mirror::nominal_orientation(MirrorRole::down), 1200, 1000, o);
  std::size_t upper = 0, lower = 0;
  for (std::size_t y = 0; y < 128; ++y)
    for (std::size_t x = 0; x < 256; ++x)
      if (map.category[y * 256 + x] == 0)
        (map.grid.elevation_rad(y) > 0 ? upper : lower)++;
  CHECK(lower > 5 * upper);  // pixel counts: the rows above the horizon reach 12.2° only
  // Beyond the horizon by at most the rim's 12.2° (the rows straddling it count).
  for (std::size_t y = 0; y < 128; ++y)
    if (map.grid.elevation_rad(y) > 13.0 * kPi / 180)
      for (std::size_t x = 0; x < 256; ++x)
        REQUIRE(map.category[y * 256 + x] != 0);
}

TEST_CASE("the cache reads back the same map and rebuilds a damaged or foreign file") {
  rv::test::TempDir dir("unwarp-cache");
  UnwarpMapOptions o;
  o.height = 64;
  const auto orientation = rv::calib::mirror::nominal_orientation(MirrorRole::up);
  const CachedMap first = cached_unwarp_map(dir.path(), ideal(), orientation, 1200, 1000, o);
  CHECK_FALSE(first.from_cache);
  const CachedMap second = cached_unwarp_map(dir.path(), ideal(), orientation, 1200, 1000, o);
  CHECK(second.from_cache);
  CHECK(second.map.category == first.map.category);
  CHECK(second.map.sample_u_px == first.map.sample_u_px);
  CHECK(second.map.sample_v_px == first.map.sample_v_px);
  CHECK(second.map.incidence_rad == first.map.incidence_rad);
  // Another calibration gets another key.
  auto other = ideal();
  other.u0_px += 0.01;
  CHECK(unwarp_map_key(other, orientation, 1200, 1000, o) != first.map.key);
  // A truncated file is not trusted.
  const auto path = unwarp_map_cache_path(dir.path(), first.map.key);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 7);
  CHECK_FALSE(read_cached_unwarp_map(dir.path(), first.map.key).has_value());
  const CachedMap third = cached_unwarp_map(dir.path(), ideal(), orientation, 1200, 1000, o);
  CHECK_FALSE(third.from_cache);
  CHECK(third.map.category == first.map.category);
}

TEST_CASE("bad options are named") {
  const auto orientation = rv::calib::mirror::nominal_orientation(MirrorRole::up);
  UnwarpMapOptions o;
  o.supersample = 9;
  CHECK_THROWS_WITH_AS(build_unwarp_map(ideal(), orientation, 1200, 1000, o),
                       doctest::Contains("field 'supersample'"), rv::Error);
  o = {};
  o.blind_spot_deg = 120;
  CHECK_THROWS_WITH_AS(build_unwarp_map(ideal(), orientation, 1200, 1000, o),
                       doctest::Contains("field 'blind_spot_deg'"), rv::Error);
  o = {};
  o.frame_mask.assign(10, 0);
  CHECK_THROWS_WITH_AS(build_unwarp_map(ideal(), orientation, 1200, 1000, o),
                       doctest::Contains("field 'frame_mask'"), rv::Error);
  auto bad = ideal();
  bad.gamma1_px = -1;
  CHECK_THROWS_AS(build_unwarp_map(bad, orientation, 1200, 1000, {}), rv::Error);
}

TEST_CASE("the mirror reflectance's angle factor is 1 at normal incidence and falls slowly") {
  CHECK(fresnel_angle_factor(0.0) == doctest::Approx(1.0).epsilon(1e-15));
  // Aluminium loses under 1 % by 51° (the rim) and reflects less at grazing incidence until
  // the p-polarisation minimum (principal angle) near 80°.
  const double f51 = fresnel_angle_factor(51.0 * kPi / 180);
  CHECK(f51 < 1.0);
  CHECK(f51 > 0.99);
  CHECK(fresnel_angle_factor(80.0 * kPi / 180) < f51);
  CHECK(std::isfinite(fresnel_angle_factor(0.5 * kPi)));
  CHECK_THROWS_AS(fresnel_angle_factor(-0.1), rv::Error);
  CHECK(parse_mirror_reflectance("0.9:0.009", "--mirror-reflectance").r0_rel_sigma ==
        doctest::Approx(0.01));
  CHECK_THROWS_WITH_AS(parse_mirror_reflectance("1.2", "--mirror-reflectance"),
                       doctest::Contains("--mirror-reflectance"), rv::Error);
  CHECK_THROWS_AS(parse_mirror_reflectance("abc", "--mirror-reflectance"), rv::Error);
}

TEST_CASE("the rim's zenith angle from the mirror geometry, against the paraboloid's focus") {
  // Independently of 2 atan(a/p): the rim point (a, a²/2p) seen from the focus (0, p/2) of
  // z = r²/(2p), measured from the downward axis the camera looks along: 180° − atan2(a, z − p/2).
  const std::pair<double, double> geometries[] = {
      {25.0, 20.0}, {20.0, 20.0}, {10.0, 30.0}, {60.0, 15.0}};
  for (const auto& [a_mm, p_mm] : geometries) {
    const double z = a_mm * a_mm / (2 * p_mm);
    const double expected = 180.0 - std::atan2(a_mm, z - p_mm / 2) * 180.0 / std::numbers::pi;
    CHECK(rv::unwarp::rim_zenith_deg(a_mm, p_mm) == doctest::Approx(expected).epsilon(1e-12));
  }
  CHECK(rv::unwarp::rim_zenith_deg(20.0, 20.0) == doctest::Approx(90.0).epsilon(1e-14));
  CHECK_THROWS_AS(rv::unwarp::rim_zenith_deg(0.0, 20.0), rv::Error);
  CHECK_THROWS_AS(rv::unwarp::rim_zenith_deg(25.0, std::nan("")), rv::Error);
}
