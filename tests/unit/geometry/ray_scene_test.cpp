// Embree ray queries: distances, barycentrics and normals against hand-computed values,
// misses, the [t_near, t_far] interval, degenerate triangles, invalid rays, and the built-in
// tank seen from outside (every first hit on an outward face).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "rv/core/error.hpp"
#include "rv/geometry/ray_scene.hpp"
#include "rv/geometry/tank_model.hpp"

namespace rv::geometry {
namespace {

// Triangle A in the plane x = 1.7 m: p0 (1.7, 0, 0), p1 (1.7, 1, 0), p2 (1.7, 0, 1), so that
// (p1 − p0) × (p2 − p0) = +x, u = y and v = z on it. Triangle B, larger, in the plane x = 3.
Mesh two_planes() {
  Mesh m;
  m.positions_m = {{1.7F, 0, 0}, {1.7F, 1, 0}, {1.7F, 0, 1}, {3, -5, -5}, {3, 5, -5}, {3, 0, 5}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}};
  m.triangle_material = {0, 0};
  m.materials = {"a"};
  return m;
}

TEST_CASE("closest hit: t, barycentrics, triangle and normal of a known triangle") {
  const Mesh m = two_planes();
  const RayScene scene(m);
  const Vec3 origin{-0.4, 0.1, 0.05};
  const Vec3 d = normalized(Vec3{1.0, 0.1, 0.2});
  const RayHit h = scene.intersect(origin, d, 0.0, INFINITY);
  REQUIRE(h.hit);
  CHECK(h.triangle == 0);
  // The plane is x = 1.7f exactly (float 1.7 = 1.70000004768...). t from the plane in double;
  // the requirement is 1e-6 m, the double solve is good to ~1e-15 m here.
  const double x_plane = static_cast<double>(1.7F);
  const double t = (x_plane - origin.x) / d.x;
  CHECK(std::abs(h.t - t) < 1e-6);
  // u = y and v = z of the hit point; Embree computes them in float (relative ~1e-7 of the
  // ~2 m ray), hence 1e-6.
  CHECK(std::abs(static_cast<double>(h.u) - (origin.y + t * d.y)) < 1e-6);
  CHECK(std::abs(static_cast<double>(h.v) - (origin.z + t * d.z)) < 1e-6);
  CHECK(h.geometric_normal == Vec3{1, 0, 0});

  // From behind: the same triangle, the same winding-defined normal.
  const RayHit back = scene.intersect({2.5, 0.2, 0.3}, {-1, 0, 0}, 0.0, INFINITY);
  REQUIRE(back.hit);
  CHECK(back.triangle == 0);
  CHECK(std::abs(back.t - (2.5 - x_plane)) < 1e-6);
  CHECK(back.geometric_normal == Vec3{1, 0, 0});

  // Past A (t_near beyond it) the ray reaches B at x = 3; its normal is
  // (p4 − p3) × (p5 − p3) = (0, 10, 0) × (0, 5, 10) = (100, 0, 0), i.e. +x.
  const RayHit far = scene.intersect(origin, d, t + 0.01, INFINITY);
  REQUIRE(far.hit);
  CHECK(far.triangle == 1);
  CHECK(std::abs(far.t - (3.0 - origin.x) / d.x) < 1e-6);
  CHECK(far.geometric_normal == Vec3{1, 0, 0});
}

TEST_CASE("misses, and t_far / t_near bound both queries") {
  const Mesh m = two_planes();
  const RayScene scene(m);
  CHECK_FALSE(scene.intersect({0, 0.2, 0.2}, {-1, 0, 0}, 0.0, INFINITY).hit);  // pointing away
  CHECK_FALSE(scene.intersect({0, 0, 8}, {1, 0, 0}, 0.0, INFINITY).hit);       // above both
  CHECK_FALSE(scene.occluded({0, 0, 8}, {1, 0, 0}, 0.0, INFINITY));
  // A at t = 1.7 m from x = 0: t_far 1.69 stops short of it, 1.71 reaches it.
  const Vec3 o{0, 0.2, 0.2}, d{1, 0, 0};
  CHECK_FALSE(scene.intersect(o, d, 0.0, 1.69).hit);
  CHECK_FALSE(scene.occluded(o, d, 0.0, 1.69));
  CHECK(scene.occluded(o, d, 0.0, 1.71));
  CHECK(scene.intersect(o, d, 0.0, 1.71).triangle == 0);
  // t_near past both planes: nothing.
  CHECK_FALSE(scene.occluded(o, d, 3.01, INFINITY));
  CHECK_FALSE(scene.intersect(o, d, 3.01, 100.0).hit);
}

TEST_CASE("degenerate triangles are counted and never hit") {
  Mesh m = two_planes();
  // In front of the ray: a triangle with a repeated vertex and one with collinear vertices,
  // both in the plane x = 1 across the ray's path.
  m.positions_m.push_back({1, -1, -1});
  m.positions_m.push_back({1, 1, 1});
  m.positions_m.push_back({1, 0, 0});
  m.triangles.push_back({6, 7, 7});
  m.triangles.push_back({6, 7, 8});
  m.triangle_material.resize(m.triangles.size(), 0);
  const RayScene scene(m);
  CHECK(scene.degenerate_triangle_count() == 2);
  // Through the degenerate pair (x = 1) onto A (inside y + z < 1) or, outside A, onto B;
  // points well inside the triangles, away from edges.
  for (const Vec3 o :
       {Vec3{0, 0.2, 0.2}, Vec3{0, 0.1, 0.6}, Vec3{0, 0.6, 0.6}, Vec3{0, -0.5, -0.5}}) {
    const RayHit h = scene.intersect(o, {1, 0, 0}, 0.0, INFINITY);
    CAPTURE(o.y);
    CAPTURE(o.z);
    REQUIRE(h.hit);
    const bool on_a = o.y > 0 && o.z > 0 && o.y + o.z < 1.0;
    CHECK(h.triangle == (on_a ? 0U : 1U));
    CHECK(std::abs(h.t - (on_a ? static_cast<double>(1.7F) : 3.0)) < 1e-6);
  }
  // Bounds cover every vertex, degenerate ones included.
  CHECK(scene.bounds_m().lower_m == Vec3{1, -5, -5});
  CHECK(scene.bounds_m().upper_m == Vec3{3, 5, 5});

  Mesh all_flat;
  all_flat.positions_m = {{0, 0, 0}, {1, 1, 1}};
  all_flat.triangles = {{0, 1, 1}};
  all_flat.triangle_material = {0};
  all_flat.materials = {"a"};
  CHECK_THROWS_AS(RayScene{all_flat}, rv::Error);
}

TEST_CASE("invalid rays and meshes are errors") {
  const Mesh m = two_planes();
  const RayScene scene(m);
  CHECK_THROWS_AS((void)scene.intersect({0, 0, 0}, {1, 1, 0}, 0.0, 1.0), rv::Error);   // not unit
  CHECK_THROWS_AS((void)scene.occluded({NAN, 0, 0}, {1, 0, 0}, 0.0, 1.0), rv::Error);  // NaN origin
  CHECK_THROWS_AS((void)scene.occluded({0, 0, 0}, {1, 0, 0}, 2.0, 1.0),
                  rv::Error);  // t_far < t_near
  Mesh bad = two_planes();
  bad.positions_m[0][1] = NAN;
  CHECK_THROWS_AS(RayScene{bad}, rv::Error);
}

TEST_CASE("the tank from outside: every first hit is on an outward face, every occlusion agrees") {
  const Mesh tank = make_tank_model({.subdivisions = 3});
  const RayScene scene(tank);
  const Bounds b = scene.bounds_m();
  const Vec3 centre = (b.lower_m + b.upper_m) * 0.5;
  std::mt19937_64 rng(4);
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const double z = 2.0 * uniform() - 1.0, phi = 6.283185307179586 * uniform();
    const Vec3 o =
        centre +
        Vec3{std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z} * 12.0;
    const Vec3 target{b.lower_m.x + uniform() * (b.upper_m.x - b.lower_m.x),
                      b.lower_m.y + uniform() * (b.upper_m.y - b.lower_m.y),
                      b.lower_m.z + uniform() * (b.upper_m.z - b.lower_m.z)};
    const Vec3 d = normalized(target - o);
    const RayHit h = scene.intersect(o, d, 0.0, INFINITY);
    CHECK(h.hit == scene.occluded(o, d, 0.0, INFINITY));
    if (!h.hit)
      continue;
    ++hits;
    CHECK(dot(h.geometric_normal, d) < 0.0);
    CHECK(std::abs(norm(h.geometric_normal) - 1.0) < 1e-12);
    // The hit point lies in the box (1e-5 m: float vertices and the float ray).
    const Vec3 p = o + d * h.t;
    CHECK(p.x > b.lower_m.x - 1e-5);
    CHECK(p.x < b.upper_m.x + 1e-5);
    CHECK(p.z > b.lower_m.z - 1e-5);
  }
  // Targets uniform in the bounding box: the tank fills about half of it (hull, tracks and
  // turret; not the box corners around the gun), so well over a third of the rays hit.
  CHECK(hits > 700);
}

}  // namespace
}  // namespace rv::geometry
