#include "rv/sim/rotation.hpp"

#include <cmath>
#include <string>

#include "rv/core/error.hpp"

namespace rv::sim {
namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

Rotation Rotation::from_axis_angle(const Vec3& axis, double angle_rad) {
  if (!finite(axis) || !std::isfinite(angle_rad)) {
    throw Error(ErrorContext{.field = "axis_angle", .expected = "finite axis and angle"},
                "rotation from axis and angle is not finite");
  }
  const double length = norm(axis);
  if (!(length > 0.0)) {
    throw Error(ErrorContext{.field = "axis_angle", .expected = "a non-zero axis"},
                "rotation axis is zero");
  }
  const Vec3 k = axis / length;
  const double s = std::sin(angle_rad);
  const double c1 = 1.0 - std::cos(angle_rad);
  // R = I + s K + (1 − cos) K², written out (Murray, Li & Sastry 1994, eq. 2.14).
  Rotation r;
  r.m_ = {1.0 + c1 * (k.x * k.x - 1.0), -s * k.z + c1 * k.x * k.y,    s * k.y + c1 * k.x * k.z,
          s * k.z + c1 * k.x * k.y,     1.0 + c1 * (k.y * k.y - 1.0), -s * k.x + c1 * k.y * k.z,
          -s * k.y + c1 * k.x * k.z,    s * k.x + c1 * k.y * k.z,     1.0 + c1 * (k.z * k.z - 1.0)};
  return r;
}

Rotation Rotation::from_roll_pitch_yaw(double roll_rad, double pitch_rad, double yaw_rad) {
  if (!std::isfinite(roll_rad) || !std::isfinite(pitch_rad) || !std::isfinite(yaw_rad)) {
    throw Error(ErrorContext{.field = "roll_pitch_yaw", .expected = "finite angles"},
                "rotation from roll, pitch and yaw is not finite");
  }
  return from_axis_angle({0.0, 0.0, 1.0}, yaw_rad) * from_axis_angle({0.0, 1.0, 0.0}, pitch_rad) *
         from_axis_angle({1.0, 0.0, 0.0}, roll_rad);
}

Rotation Rotation::from_columns(const Vec3& x_image, const Vec3& y_image, const Vec3& z_image,
                                const char* what) {
  constexpr double kTolerance = 1e-9;
  const bool ok = finite(x_image) && finite(y_image) && finite(z_image) &&
                  std::abs(dot(x_image, x_image) - 1.0) <= kTolerance &&
                  std::abs(dot(y_image, y_image) - 1.0) <= kTolerance &&
                  std::abs(dot(z_image, z_image) - 1.0) <= kTolerance &&
                  std::abs(dot(x_image, y_image)) <= kTolerance &&
                  std::abs(dot(y_image, z_image)) <= kTolerance &&
                  std::abs(dot(z_image, x_image)) <= kTolerance &&
                  dot(cross(x_image, y_image), z_image) > 0.0;
  if (!ok) {
    throw Error(ErrorContext{.field = what,
                             .expected = "unit, orthogonal, right-handed columns (within 1e-9)"},
                "not a rotation");
  }
  Rotation r;
  r.m_ = {x_image.x, y_image.x, z_image.x, x_image.y, y_image.y,
          z_image.y, x_image.z, y_image.z, z_image.z};
  return r;
}

double Rotation::angle_rad() const {
  // 2 sin θ · axis = vee(R − Rᵀ), 1 + 2 cos θ = trace (Murray, Li & Sastry 1994, §2.2).
  const Vec3 twice_sin_axis{m_[7] - m_[5], m_[2] - m_[6], m_[3] - m_[1]};
  const double sin_angle = 0.5 * norm(twice_sin_axis);
  const double cos_angle = 0.5 * (m_[0] + m_[4] + m_[8] - 1.0);
  return std::atan2(sin_angle, cos_angle);
}

}  // namespace rv::sim
