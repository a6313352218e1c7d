#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "rv/core/error.hpp"
#include "rv/sim/occluder.hpp"

using rv::Vec3;
using rv::sim::CylinderOccluder;
using rv::sim::PreparedCylinder;

namespace {
constexpr double kFar = 1e30;
// A body 0.2 m long along z from z = 0 to 0.2, radius 0.05.
const CylinderOccluder kBody{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.2}, 0.05};

// Brute force: march the ray in small steps and test the solid's inequalities.
bool marched_hit(const CylinderOccluder& c, const Vec3& o, const Vec3& d) {
  const Vec3 axis = normalized(c.end_b_m - c.end_a_m);
  const double length = norm(c.end_b_m - c.end_a_m);
  for (int i = 0; i <= 200000; ++i) {
    const Vec3 q = o + (1e-5 * i) * d - c.end_a_m;
    const double along = dot(q, axis);
    const Vec3 across = q - along * axis;
    if (along >= 0.0 && along <= length && dot(across, across) <= c.radius_m * c.radius_m) {
      return true;
    }
  }
  return false;
}
}  // namespace

TEST_CASE("rays along the axis meet the cap at the expected distance") {
  const PreparedCylinder body(kBody);
  const auto t = body.entry_distance({0.01, 0.0, 1.0}, {0.0, 0.0, -1.0}, kFar);
  REQUIRE(t.has_value());
  CHECK(*t == doctest::Approx(0.8).epsilon(1e-15));
  // Parallel to the axis (no perpendicular motion): inside or outside the radius.
  CHECK(body.entry_distance({0.0499, 0.0, 1.0}, {0.0, 0.0, -1.0}, kFar).has_value());
  CHECK_FALSE(body.entry_distance({0.0501, 0.0, 1.0}, {0.0, 0.0, -1.0}, kFar).has_value());
  // Going away, or stopping short of it.
  CHECK_FALSE(body.entry_distance({0.0, 0.0, 1.0}, {0.0, 0.0, 1.0}, kFar).has_value());
  CHECK_FALSE(body.entry_distance({0.0, 0.0, 1.0}, {0.0, 0.0, -1.0}, 0.79).has_value());
}

TEST_CASE("rays across the axis meet the side between the caps only") {
  const PreparedCylinder body(kBody);
  // Parallel to the caps (no axial motion).
  const auto t = body.entry_distance({-1.0, 0.0, 0.1}, {1.0, 0.0, 0.0}, kFar);
  REQUIRE(t.has_value());
  CHECK(*t == doctest::Approx(0.95).epsilon(1e-15));
  CHECK_FALSE(body.entry_distance({-1.0, 0.0, 0.2001}, {1.0, 0.0, 0.0}, kFar).has_value());
  CHECK_FALSE(body.entry_distance({-1.0, 0.0, -0.0001}, {1.0, 0.0, 0.0}, kFar).has_value());
  CHECK_FALSE(body.entry_distance({-1.0, 0.0501, 0.1}, {1.0, 0.0, 0.0}, kFar).has_value());
}

TEST_CASE("oblique rays agree with a brute-force march") {
  const CylinderOccluder arm{{0.1, -0.2, 0.3}, {0.6, 0.2, 0.5}, 0.03};
  const PreparedCylinder prepared(arm);
  int hits = 0;
  for (int i = 0; i < 40; ++i) {
    const Vec3 origin{0.35 + 0.4 * std::cos(0.7 * i), 0.4 * std::sin(1.1 * i), -0.2};
    const Vec3 target{0.35 + 0.05 * std::sin(1.9 * i), 0.08 * std::cos(0.3 * i), 0.4};
    const Vec3 d = normalized(target - origin);
    const bool expected = marched_hit(arm, origin, d);
    CHECK(prepared.entry_distance(origin, d, kFar).has_value() == expected);
    hits += expected ? 1 : 0;
  }
  CHECK(hits > 5);
  CHECK(hits < 35);
}

TEST_CASE("an unusable cylinder is an error naming it") {
  CHECK_THROWS_WITH_AS(PreparedCylinder(CylinderOccluder{{0, 0, 0}, {0, 0, 0}, 0.1}),
                       doctest::Contains("end_b_m"), rv::Error);
  CHECK_THROWS_WITH_AS(PreparedCylinder(CylinderOccluder{{0, 0, 0}, {0, 0, 1}, 0.0}),
                       doctest::Contains("radius_m"), rv::Error);
  CHECK_THROWS_AS(PreparedCylinder(CylinderOccluder{
                      {0, std::numeric_limits<double>::quiet_NaN(), 0}, {0, 0, 1}, 0.1}),
                  rv::Error);
}
