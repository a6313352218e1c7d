#pragma once
// A 3×3 rotation matrix for the virtual rig's optics: camera → rig and mirror → rig frames.
// It can only be made by the factories below, so it is always a proper rotation
// (orthonormal, determinant +1, to rounding); apply() and the products are inline because
// they sit in the per-ray hot path.
#include <array>

#include "rv/core/vec3.hpp"

namespace rv::sim {

class Rotation {
 public:
  // The identity.
  constexpr Rotation() = default;

  // Rodrigues' formula, R = I + sin θ K + (1 − cos θ) K², K the cross-product matrix of the
  // unit axis (Murray, Li & Sastry, "A Mathematical Introduction to Robotic Manipulation",
  // 1994, §2.2, eq. 2.14). The axis need not be unit; rv::Error when it is zero or anything
  // is non-finite. A right-handed rotation by angle_rad about the axis.
  static Rotation from_axis_angle(const Vec3& axis, double angle_rad);

  // R = Rz(yaw) · Ry(pitch) · Rx(roll): roll about x first, then pitch about y, then yaw
  // about z, all about the fixed frame's axes (the aerospace z-y-x sequence,
  // Diebel, "Representing Attitude", 2006, §5.6). rv::Error on non-finite angles.
  static Rotation from_roll_pitch_yaw(double roll_rad, double pitch_rad, double yaw_rad);

  // The rotation whose columns are the images of x, y and z. The columns must be unit,
  // mutually orthogonal and right-handed within 1e-9; rv::Error otherwise (naming `what`).
  static Rotation from_columns(const Vec3& x_image, const Vec3& y_image, const Vec3& z_image,
                               const char* what = "rotation");

  // R v.
  constexpr Vec3 apply(const Vec3& v) const {
    return {m_[0] * v.x + m_[1] * v.y + m_[2] * v.z, m_[3] * v.x + m_[4] * v.y + m_[5] * v.z,
            m_[6] * v.x + m_[7] * v.y + m_[8] * v.z};
  }
  // Rᵀ v = R⁻¹ v.
  constexpr Vec3 apply_inverse(const Vec3& v) const {
    return {m_[0] * v.x + m_[3] * v.y + m_[6] * v.z, m_[1] * v.x + m_[4] * v.y + m_[7] * v.z,
            m_[2] * v.x + m_[5] * v.y + m_[8] * v.z};
  }
  constexpr Vec3 operator*(const Vec3& v) const { return apply(v); }

  // (A · B) v = A (B v).
  constexpr Rotation operator*(const Rotation& b) const {
    Rotation r;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        r.m_[index(i, j)] = m_[index(i, 0)] * b.m_[index(0, j)] +
                            m_[index(i, 1)] * b.m_[index(1, j)] +
                            m_[index(i, 2)] * b.m_[index(2, j)];
      }
    }
    return r;
  }
  constexpr Rotation inverse() const {
    Rotation r;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        r.m_[index(i, j)] = m_[index(j, i)];
    }
    return r;
  }

  // Element (row, col), both 0..2; column j is the image of basis vector j.
  constexpr double element(int row, int col) const { return m_[index(row, col)]; }
  constexpr Vec3 column(int col) const {
    return {m_[index(0, col)], m_[index(1, col)], m_[index(2, col)]};
  }
  // The rotation angle in [0, π] (from the trace, with atan2 for accuracy near 0 and π).
  double angle_rad() const;

 private:
  static constexpr std::size_t index(int row, int col) {
    return static_cast<std::size_t>(row * 3 + col);
  }
  std::array<double, 9> m_{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
};

}  // namespace rv::sim
