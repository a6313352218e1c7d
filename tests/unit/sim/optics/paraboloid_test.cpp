#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "rv/sim/parabolic_mirror.hpp"

using rv::Vec3;
using rv::sim::intersect_paraboloid;
using rv::sim::paraboloid_outward_normal;

namespace {
constexpr double kP = 0.020;  // focal parameter of rigs/sim.toml, metres

// Distance of a point from the surface, |x² + y² − 2pz| / |∇| (first order). A hit point
// o + t d carries the rounding of its coordinates, about 1e-16 of |o| + t, so tolerances
// below are a few units of that, in metres.
double surface_distance_m(const Vec3& q) {
  return std::abs(q.x * q.x + q.y * q.y - 2.0 * kP * q.z) /
         (2.0 * std::sqrt(q.x * q.x + q.y * q.y + kP * kP));
}
}  // namespace

TEST_CASE("rays parallel to the axis meet the paraboloid at the sag of their radius") {
  // The quadratic degenerates to the linear 2βt + c = 0 (a = 0).
  const Vec3 origin{0.01, 0.005, -1.0};
  const auto hit = intersect_paraboloid(kP, origin, {0.0, 0.0, 1.0});
  REQUIRE(hit.has_value());
  const double sag = (0.01 * 0.01 + 0.005 * 0.005) / (2.0 * kP);
  CHECK(hit->point_m.z == doctest::Approx(sag).epsilon(1e-15));
  CHECK(hit->distance_m == doctest::Approx(1.0 + sag).epsilon(1e-15));
  CHECK(hit->point_m.x == 0.01);
  // The central ray hits the apex at exactly the camera distance.
  const auto apex = intersect_paraboloid(kP, {0.0, 0.0, -0.7}, {0.0, 0.0, 1.0});
  REQUIRE(apex.has_value());
  CHECK(apex->distance_m == 0.7);
  CHECK(apex->point_m == Vec3{0.0, 0.0, 0.0});
  // Almost parallel: a = 1e-24 must give the linear limit, not 0/0.
  const Vec3 tilted = normalized(Vec3{1e-12, 0.0, 1.0});
  const auto near_parallel = intersect_paraboloid(kP, origin, tilted);
  REQUIRE(near_parallel.has_value());
  CHECK(near_parallel->point_m.z == doctest::Approx(sag).epsilon(1e-10));
  CHECK(surface_distance_m(near_parallel->point_m) < 1e-15);
}

TEST_CASE("the near root is exact where the textbook formula cancels") {
  // A camera 100 m away looking 1e-4 rad off axis: β² ≈ 4e-4 and a c ≈ 4e-8, so
  // (−β − √(β² − ac))/a would lose four digits. Compare with a long-double reference.
  const Vec3 origin{0.0, 0.0, -100.0};
  const Vec3 d = normalized(Vec3{1e-4, 0.0, 1.0});
  const auto hit = intersect_paraboloid(kP, origin, d);
  REQUIRE(hit.has_value());
  const long double a = static_cast<long double>(d.x) * d.x;
  const long double beta = -static_cast<long double>(kP) * d.z;
  const long double c = 2.0L * kP * 100.0L;
  const long double reference = c / (std::sqrt(beta * beta - a * c) - beta);
  CHECK(std::abs(static_cast<long double>(hit->distance_m) - reference) / reference < 1e-15L);
  CHECK(surface_distance_m(hit->point_m) < 1e-13);  // |o| = 100 m
}

TEST_CASE("every hit lies on the surface, from the first crossing") {
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    const double angle = 0.001 * i;  // 0 to 0.2 rad off the axis, some miss
    const double azimuth = 0.37 * i;
    const Vec3 origin{0.003 * std::cos(1.3 * i), 0.002, -0.7};
    const Vec3 d{std::sin(angle) * std::cos(azimuth), std::sin(angle) * std::sin(azimuth),
                 std::cos(angle)};
    const auto hit = intersect_paraboloid(kP, origin, d);
    if (!hit)
      continue;
    ++hits;
    CHECK(hit->distance_m > 0.0);
    CHECK(surface_distance_m(hit->point_m) < 1e-15);
    // First crossing: just before the hit the ray is still outside (on the convex side).
    const Vec3 before = origin + (hit->distance_m * (1.0 - 1e-9)) * d;
    CHECK(before.x * before.x + before.y * before.y - 2.0 * kP * before.z > 0.0);
  }
  CHECK(hits > 100);
  CHECK(hits < 200);
}

TEST_CASE("rays that point away or pass beyond the tangent miss") {
  CHECK_FALSE(intersect_paraboloid(kP, {0, 0, -0.7}, {0, 0, -1}).has_value());
  CHECK_FALSE(intersect_paraboloid(kP, {0, 0, -0.7}, {1, 0, 0}).has_value());
  // From (0, 0, −D) the tangent cone has tan θ = √(p / 2D) (tangency at r = √(2pD)).
  const double tan_tangent = std::sqrt(kP / (2.0 * 0.7));
  CHECK(intersect_paraboloid(kP, {0, 0, -0.7}, normalized(Vec3{0.999 * tan_tangent, 0, 1}))
            .has_value());
  CHECK_FALSE(intersect_paraboloid(kP, {0, 0, -0.7}, normalized(Vec3{1.001 * tan_tangent, 0, 1}))
                  .has_value());
}

TEST_CASE("the normal is perpendicular to the surface and reflects the horizon at r = p") {
  for (const double r : {0.0, 0.001, 0.02, 0.025, 0.2}) {
    const Vec3 point{r * 0.6, r * 0.8, r * r / (2.0 * kP)};
    const Vec3 n = paraboloid_outward_normal(kP, point);
    CHECK(norm(n) == doctest::Approx(1.0).epsilon(1e-15));
    CHECK(n.z < 0.0);  // out of the convex side, toward the camera
    // Tangents: along the meridian d/dr (0.6, 0.8, r/p) and along the parallel (−0.8, 0.6, 0).
    CHECK(std::abs(dot(n, Vec3{0.6, 0.8, r / kP})) < 1e-15);
    CHECK(std::abs(dot(n, Vec3{-0.8, 0.6, 0.0})) < 1e-15);
  }
  // A ray along the axis (a camera at infinity, Nayar 1997) is turned by 2 atan(r/p):
  // at r = p it leaves perpendicular to the axis, along the horizon.
  const Vec3 horizon = rv::reflect({0, 0, 1}, paraboloid_outward_normal(kP, {kP, 0, kP / 2}));
  CHECK(std::abs(horizon.x - 1.0) < 1e-15);
  CHECK(std::abs(horizon.z) < 1e-15);
  for (const double r : {0.001, 0.01, 0.025}) {
    const Vec3 w = rv::reflect({0, 0, 1}, paraboloid_outward_normal(kP, {r, 0, r * r / (2 * kP)}));
    CHECK(std::atan2(w.x, -w.z) == doctest::Approx(2.0 * std::atan(r / kP)).epsilon(1e-14));
  }
}
