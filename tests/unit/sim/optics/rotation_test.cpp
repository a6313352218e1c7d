#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "rv/core/error.hpp"
#include "rv/sim/rotation.hpp"

using rv::Vec3;
using rv::sim::Rotation;

namespace {
constexpr double kPi = std::numbers::pi;
void check_vec(const Vec3& a, const Vec3& b, double tolerance) {
  CHECK(std::abs(a.x - b.x) <= tolerance);
  CHECK(std::abs(a.y - b.y) <= tolerance);
  CHECK(std::abs(a.z - b.z) <= tolerance);
}
}  // namespace

TEST_CASE("axis-angle rotations turn vectors right-handedly") {
  // A quarter turn about up takes east to north (the ENU frame is right-handed).
  check_vec(Rotation::from_axis_angle({0, 0, 2}, kPi / 2).apply({1, 0, 0}), {0, 1, 0}, 4e-16);
  check_vec(Rotation::from_axis_angle({1, 0, 0}, kPi / 2).apply({0, 1, 0}), {0, 0, 1}, 4e-16);
  // A third of a turn about (1,1,1) cycles the axes.
  check_vec(Rotation::from_axis_angle({1, 1, 1}, 2 * kPi / 3).apply({1, 0, 0}), {0, 1, 0}, 1e-15);
}

TEST_CASE("rotations stay orthonormal and invert by transposition") {
  const Rotation r = Rotation::from_axis_angle({0.3, -1.2, 0.7}, 2.1) *
                     Rotation::from_roll_pitch_yaw(0.1, -0.4, 2.9);
  const Rotation identity = r * r.inverse();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      CHECK(std::abs(identity.element(i, j) - (i == j ? 1.0 : 0.0)) <= 1e-15);
  }
  CHECK(dot(cross(r.column(0), r.column(1)), r.column(2)) == doctest::Approx(1.0).epsilon(1e-15));
  const Vec3 v{0.2, -3.0, 7.5};
  check_vec(r.apply_inverse(r.apply(v)), v, 1e-14);
}

TEST_CASE("roll-pitch-yaw is Rz(yaw) Ry(pitch) Rx(roll)") {
  const Rotation rpy = Rotation::from_roll_pitch_yaw(0.3, -0.2, 1.1);
  const Rotation product = Rotation::from_axis_angle({0, 0, 1}, 1.1) *
                           Rotation::from_axis_angle({0, 1, 0}, -0.2) *
                           Rotation::from_axis_angle({1, 0, 0}, 0.3);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      CHECK(rpy.element(i, j) == product.element(i, j));
  }
  // Pure yaw of 90°: the body's x (forward) points north.
  check_vec(Rotation::from_roll_pitch_yaw(0, 0, kPi / 2).apply({1, 0, 0}), {0, 1, 0}, 4e-16);
}

TEST_CASE("the rotation angle is accurate at both ends") {
  CHECK(Rotation::from_axis_angle({1, 2, 3}, 1e-9).angle_rad() ==
        doctest::Approx(1e-9).epsilon(1e-9));
  CHECK(Rotation::from_axis_angle({1, 2, 3}, 0.7).angle_rad() ==
        doctest::Approx(0.7).epsilon(1e-14));
  CHECK(Rotation::from_axis_angle({1, 2, 3}, kPi - 1e-7).angle_rad() ==
        doctest::Approx(kPi - 1e-7).epsilon(1e-14));
  CHECK(Rotation{}.angle_rad() == 0.0);
}

TEST_CASE("unusable rotation input is an error naming it") {
  CHECK_THROWS_WITH_AS(Rotation::from_axis_angle({0, 0, 0}, 1.0), doctest::Contains("axis is zero"),
                       rv::Error);
  CHECK_THROWS_AS(Rotation::from_axis_angle({0, 0, 1}, std::numeric_limits<double>::quiet_NaN()),
                  rv::Error);
  CHECK_THROWS_AS(Rotation::from_roll_pitch_yaw(0, std::numeric_limits<double>::infinity(), 0),
                  rv::Error);
  CHECK_THROWS_WITH_AS(Rotation::from_columns({1, 0, 0}, {0, 1, 0}, {0, 0, -1}, "camera frame"),
                       doctest::Contains("camera frame"), rv::Error);  // left-handed
  CHECK_THROWS_AS(Rotation::from_columns({1, 0, 0}, {0, 1.001, 0}, {0, 0, 1}), rv::Error);
}
