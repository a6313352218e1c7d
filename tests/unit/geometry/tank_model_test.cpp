// The built-in tank: closed and outward at every subdivision, its volume against the one
// computed by hand from its primitive shapes, its size, materials and texture space, the
// triangle-count scaling, and the camouflage map.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "rv/core/error.hpp"
#include "rv/geometry/mesh_checks.hpp"
#include "rv/geometry/tank_model.hpp"

namespace rv::geometry {
namespace {

// Shoelace area of a polygon given as (a, b) pairs, in m².
double polygon_area(const std::vector<std::array<double, 2>>& p) {
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    s += a[0] * b[1] - b[0] * a[1];
  }
  return 0.5 * std::abs(s);
}

// The tank's volume from its dimensions as docs/formats/meshes.md lists them (not from the
// generator's code): prisms are profile area × length, the turret a frustum
// h/3 (A1 + A2 + sqrt(A1 A2)) with A2 = s² A1, octagons of circumradius r are 2√2 r².
double tank_volume_by_hand_m3() {
  const double hull =
      polygon_area(
          {{-3.30, 0.45}, {3.05, 0.45}, {3.75, 0.95}, {2.35, 1.55}, {-3.55, 1.55}, {-3.70, 1.05}}) *
      2.30;
  const double track =
      polygon_area(
          {{-3.05, 0.0}, {3.05, 0.0}, {3.60, 0.55}, {3.35, 0.95}, {-3.45, 0.95}, {-3.65, 0.55}}) *
      0.60;
  const double octagon_area_per_r2 = 2.0 * std::sqrt(2.0);
  const double wheel = octagon_area_per_r2 * 0.34 * 0.34 * 0.08;
  const double turret_base = 3.10 * 2.40 - 2.0 * 0.45 * 0.45;
  const double s = 0.75;
  const double turret = 0.85 / 3.0 * turret_base * (1.0 + s * s + s);
  const double barrel = octagon_area_per_r2 * 0.09 * 0.09 * 4.7;
  return hull + 2.0 * track + 12.0 * wheel + turret + barrel;
}

TEST_CASE(
    "the tank is closed and outward-wound, with the hand-computed volume, at every subdivision") {
  const double expected = tank_volume_by_hand_m3();
  // Plausibility: 29.9 m³ by hand; a real MBT's envelope (e.g. 7.9 m × 3.7 m × 2.4 m hull and
  // turret, about half-filled) is 25-40 m³.
  CHECK(expected > 25.0);
  CHECK(expected < 40.0);
  for (const std::size_t n : {1U, 2U, 5U}) {
    CAPTURE(n);
    const Mesh m = make_tank_model({.subdivisions = n});
    validate_mesh(m, "tank");
    const EdgeReport r = edge_report(m);
    CHECK(r.closed());
    CHECK(r.boundary_edges == 0);
    CHECK(r.misoriented_edges == 0);
    CHECK(r.nonmanifold_edges == 0);
    // Flat faces: subdivision does not change the shape, so the volume matches the one by
    // hand to float rounding of the vertices (~1e-7 relative per coordinate); 1e-5 relative.
    CHECK(signed_volume_m3(m) == doctest::Approx(expected).epsilon(1e-5));
    CHECK(m.triangle_count() == tank_triangle_count(n));
  }
}

TEST_CASE("tank size, materials and texture space") {
  const Mesh m = make_tank_model({.subdivisions = 2});
  std::array<float, 3> lo{1e9F, 1e9F, 1e9F}, hi{-1e9F, -1e9F, -1e9F};
  for (const auto& p : m.positions_m)
    for (std::size_t c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], p[c]);
      hi[c] = std::max(hi[c], p[c]);
    }
  // The documented extents (exact up to float rounding of the vertices, 1e-6 m).
  CHECK(lo[0] == doctest::Approx(-3.70).epsilon(1e-6));
  CHECK(hi[0] == doctest::Approx(5.60).epsilon(1e-6));  // gun muzzle
  CHECK(lo[1] == doctest::Approx(-1.80).epsilon(1e-6));
  CHECK(hi[1] == doctest::Approx(1.80).epsilon(1e-6));
  CHECK(lo[2] == doctest::Approx(0.0).epsilon(1e-6));
  CHECK(hi[2] == doctest::Approx(2.40).epsilon(1e-6));
  CHECK(m.materials == std::vector<std::string>{"hull", "track", "barrel"});
  // Every material is used; the tracks and wheels hold the most quads (12 wheels × 14).
  std::array<std::size_t, 3> per{};
  for (const std::uint32_t k : m.triangle_material)
    ++per[k];
  CHECK(per[0] == 24 * 8);   // hull 10 quads + turret 14, × 2 n² = 8 triangles each
  CHECK(per[1] == 188 * 8);  // 2 tracks × 10 + 12 wheels × 14
  CHECK(per[2] == 14 * 8);
  // Texture space: coordinate / 12.8 m + 0.5, so the whole vehicle lies inside one tile.
  REQUIRE(m.texcoords.size() == m.positions_m.size());
  for (const auto& uv : m.texcoords) {
    CHECK(uv[0] >= 0.0F);
    CHECK(uv[0] <= 1.0F);
    CHECK(uv[1] >= 0.0F);
    CHECK(uv[1] <= 1.0F);
  }
}

TEST_CASE(
    "triangle count grows as subdivisions squared, and tank_subdivisions_for picks the smallest") {
  CHECK(tank_triangle_count(1) == 452);
  CHECK(tank_triangle_count(10) == 45200);
  CHECK(make_tank_model({.subdivisions = 3}).triangle_count() == 9 * 452);
  for (const std::size_t want : {1U, 452U, 453U, 10'000U, 1'000'000U, 10'000'000U}) {
    const std::size_t n = tank_subdivisions_for(want);
    CAPTURE(want);
    CHECK(tank_triangle_count(n) >= want);
    if (n > 1)
      CHECK(tank_triangle_count(n - 1) < want);
  }
  CHECK(tank_subdivisions_for(1'000'000) == 48);
  CHECK_THROWS_AS(make_tank_model({.subdivisions = 0}), rv::Error);
}

TEST_CASE("camouflage map: three colours in the designed proportions, reproducible from the seed") {
  const CoatingMap a = make_camouflage_map(256, 7);
  CHECK(a.width() == 256);
  CHECK(a.height() == 256);
  const std::vector<double> f = a.index_fractions();
  // Thresholds at g's 70th percentile and f's median: 30 % colour 2, the other 70 % split
  // about evenly (f and g independent); ±10 % allows for their correlation in one sample.
  CHECK(f[2] == doctest::Approx(0.30).epsilon(0.01));
  CHECK(f[0] > 0.25);
  CHECK(f[1] > 0.25);
  CHECK(f[0] + f[1] + f[2] == doctest::Approx(1.0));
  const CoatingMap same = make_camouflage_map(256, 7);
  const CoatingMap other = make_camouflage_map(256, 8);
  int equal_same = 0, equal_other = 0, neighbours_equal = 0;
  for (std::size_t y = 0; y < 256; ++y)
    for (std::size_t x = 0; x < 256; ++x) {
      const float s = (static_cast<float>(x) + 0.5F) / 256.0F,
                  t = (static_cast<float>(y) + 0.5F) / 256.0F;
      equal_same += a.index_at(s, t) == same.index_at(s, t);
      equal_other += a.index_at(s, t) == other.index_at(s, t);
      neighbours_equal += a.index_at(s, t) == a.index_at(s + 1.0F / 256.0F, t);
    }
  CHECK(equal_same == 256 * 256);
  CHECK(equal_other < 256 * 200);  // another seed, another pattern (chance agreement ~1/3)
  // Smooth blobs, not noise: blobs of ~10-40 texels across change colour at a few % of steps.
  CHECK(neighbours_equal > 256 * 256 * 9 / 10);
}

}  // namespace
}  // namespace rv::geometry
