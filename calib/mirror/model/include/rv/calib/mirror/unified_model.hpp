#pragma once
// The unified (central catadioptric) projection model: Geyer & Daniilidis, "A unifying theory
// for central panoramic systems", ECCV 2000, with the distortion and generalised focal
// lengths of Mei & Rives, "Single view point omnidirectional camera calibration from planar
// grids", ICRA 2007, §II (the parameterisation cv::omnidir uses, so the two fits compare
// one to one).
//
// Camera frame: x right, y down the image, z along the mirror axis away from the camera
// (OpenCV convention). Pixel coordinates: OpenCV's, pixel centres at integer positions.
// A point X ≠ 0 (Mei eq. 1–5):
//   X_s = X / ‖X‖ = (x_s, y_s, z_s)                       on the unit sphere
//   m_u = (x_s / (z_s + ξ), y_s / (z_s + ξ))              projection from (0, 0, −ξ)
//   m_d = m_u (1 + k1 ρ² + k2 ρ⁴) + tangential(p1, p2),    ρ² = ‖m_u‖²  (Brown 1971)
//   u = γ1 x_d + s y_d + u0,   v = γ2 y_d + v0
// ξ = 1 is the exact model of an orthographic camera looking into a paraboloid; a perspective
// camera at a finite distance is only approximated (exact_mirror_model.hpp quantifies how
// well). Valid domain: the direction must lie in front of the projection centre's sheet,
// z_s > −min(ξ, 1/ξ) (for ξ > 1 two directions would share a pixel beyond that, Mei §II-A);
// projecting outside returns nullopt, never NaN.
#include <array>
#include <cmath>
#include <optional>
#include <type_traits>

namespace rv::calib::mirror {

struct UnifiedIntrinsics {
  double xi = 1.0;       // ξ, mirror parameter (1 for a paraboloid)
  double gamma1_px = 0;  // generalised focal length along u
  double gamma2_px = 0;  // generalised focal length along v
  double u0_px = 0;      // principal point
  double v0_px = 0;
  double skew = 0;        // s, pixels per unit of y_d added to u
  double k1 = 0, k2 = 0;  // radial distortion
  double p1 = 0, p2 = 0;  // tangential distortion
};

// rv::Error naming the field for a non-finite value, γ ≤ 0 or ξ < 0.
void validate(const UnifiedIntrinsics& intrinsics);

// The smallest z_s (of X/‖X‖) still in the valid domain, −min(ξ, 1/ξ) (ξ = 0: 0).
double unified_min_z_s(double xi);

// Mei eq. 1–5 on any scalar type (double or ceres::Jet). Returns false (and leaves uv alone)
// when X is outside the valid domain or at the origin. Parameter layout for the fit:
// xi[1]; projection[4] = γ1, γ2, u0, v0; skew[1]; distortion[4] = k1, k2, p1, p2.
template <class T>
bool unified_project(const T* xi, const T* projection, const T* skew, const T* distortion,
                     const T* point, T* uv) {
  using std::sqrt;
  const T norm2 = point[0] * point[0] + point[1] * point[1] + point[2] * point[2];
  if (!(norm2 > T(0)))
    return false;
  const T norm = sqrt(norm2);
  const T zs = point[2] / norm;
  const double xi_value = [&] {
    if constexpr (std::is_same_v<T, double>)
      return xi[0];
    else
      return xi[0].a;
  }();
  if (!(zs > T(unified_min_z_s(xi_value))))
    return false;
  const T denominator = point[2] + xi[0] * norm;  // ‖X‖ (z_s + ξ)
  if (!(denominator > T(0)))
    return false;
  const T x = point[0] / denominator, y = point[1] / denominator;
  const T rho2 = x * x + y * y;
  const T radial = T(1) + distortion[0] * rho2 + distortion[1] * rho2 * rho2;
  const T xd = x * radial + T(2) * distortion[2] * x * y + distortion[3] * (rho2 + T(2) * x * x);
  const T yd = y * radial + distortion[2] * (rho2 + T(2) * y * y) + T(2) * distortion[3] * x * y;
  uv[0] = projection[0] * xd + skew[0] * yd + projection[2];
  uv[1] = projection[1] * yd + projection[3];
  return true;
}

struct PixelUv {
  double u_px = 0, v_px = 0;
};
struct Direction3 {
  double x = 0, y = 0, z = 0;  // unit vector, camera frame
};

// The pixel of a point or direction in the camera frame; nullopt outside the valid domain.
std::optional<PixelUv> project(const UnifiedIntrinsics& intrinsics, const Direction3& point);

// The analytic inverse (lifting, Mei eq. 6): undistort (Newton on the 2×2 distortion map,
// converged to 1e-12 in normalised units or nullopt), then
//   X_s = (η x, η y, η − ξ),  η = (ξ + √(1 + (1 − ξ²) ρ²)) / (ρ² + 1),
// nullopt where 1 + (1 − ξ²) ρ² < 0 (beyond the image of the valid cone for ξ > 1) or where
// the lifted direction falls outside the valid domain. Returns a unit vector.
std::optional<Direction3> lift(const UnifiedIntrinsics& intrinsics, PixelUv pixel);

// The distortion applied to normalised coordinates (m_u → m_d), and its inverse by Newton
// (nullopt when it does not converge within 50 iterations, or when the root lies beyond the
// fold of the radial distortion, where 1 + 3 k1 ρ² + 5 k2 ρ⁴ ≤ 0 somewhere on [0, ρ]).
std::array<double, 2> distort(const UnifiedIntrinsics& intrinsics, double x, double y);
std::optional<std::array<double, 2>> undistort(const UnifiedIntrinsics& intrinsics, double xd,
                                               double yd);

}  // namespace rv::calib::mirror
