#include "rv/calib/mirror/unified_model.hpp"

#include <string>

#include "rv/core/error.hpp"

namespace rv::calib::mirror {
namespace {

void check_finite(double value, const char* field) {
  if (!std::isfinite(value))
    throw Error({.field = field, .expected = "a finite number", .got = std::to_string(value)},
                "invalid unified-model intrinsics");
}

}  // namespace

void validate(const UnifiedIntrinsics& in) {
  check_finite(in.xi, "xi");
  check_finite(in.gamma1_px, "gamma1_px");
  check_finite(in.gamma2_px, "gamma2_px");
  check_finite(in.u0_px, "u0_px");
  check_finite(in.v0_px, "v0_px");
  check_finite(in.skew, "skew");
  check_finite(in.k1, "k1");
  check_finite(in.k2, "k2");
  check_finite(in.p1, "p1");
  check_finite(in.p2, "p2");
  if (in.xi < 0.0)
    throw Error({.field = "xi", .expected = ">= 0", .got = std::to_string(in.xi)},
                "invalid unified-model intrinsics");
  if (!(in.gamma1_px > 0.0) || !(in.gamma2_px > 0.0))
    throw Error({.field = "gamma1_px/gamma2_px",
                 .expected = "> 0",
                 .got = std::to_string(in.gamma1_px) + ", " + std::to_string(in.gamma2_px)},
                "invalid unified-model intrinsics");
}

double unified_min_z_s(double xi) {
  if (xi <= 0.0)
    return 0.0;
  return -std::fmin(xi, 1.0 / xi);
}

std::array<double, 2> distort(const UnifiedIntrinsics& in, double x, double y) {
  const double rho2 = x * x + y * y;
  const double radial = 1.0 + in.k1 * rho2 + in.k2 * rho2 * rho2;
  return {x * radial + 2.0 * in.p1 * x * y + in.p2 * (rho2 + 2.0 * x * x),
          y * radial + in.p1 * (rho2 + 2.0 * y * y) + 2.0 * in.p2 * x * y};
}

std::optional<std::array<double, 2>> undistort(const UnifiedIntrinsics& in, double xd, double yd) {
  if (!std::isfinite(xd) || !std::isfinite(yd))
    return std::nullopt;
  double x = xd, y = yd;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const auto [fx, fy] = distort(in, x, y);
    const double rx = fx - xd, ry = fy - yd;
    if (std::hypot(rx, ry) < 1e-12 * (1.0 + std::hypot(xd, yd))) {
      // Accept only a root on the lens's monotone branch: the radial map ρ ↦ ρ (1 + k1 ρ² + k2 ρ⁴)
      // must increase everywhere on [0, ρ] (its derivative 1 + 3 k1 ρ² + 5 k2 ρ⁴ > 0), else
      // the root lies beyond the fold of the distortion, where no real lens images.
      const double rho2_root = x * x + y * y;
      for (int k = 1; k <= 16; ++k) {
        const double s2 = rho2_root * (k / 16.0) * (k / 16.0);
        if (!(1.0 + 3.0 * in.k1 * s2 + 5.0 * in.k2 * s2 * s2 > 0.0))
          return std::nullopt;
      }
      if (x * xd + y * yd < 0.0)
        return std::nullopt;
      return std::array<double, 2>{x, y};
    }
    // Jacobian of the distortion map (derivatives of the expressions in distort()).
    const double rho2 = x * x + y * y;
    const double radial = 1.0 + in.k1 * rho2 + in.k2 * rho2 * rho2;
    const double dradial = 2.0 * in.k1 + 4.0 * in.k2 * rho2;  // d radial / d(ρ²) · 2
    const double j11 = radial + x * dradial * x + 2.0 * in.p1 * y + 6.0 * in.p2 * x;
    const double j12 = x * dradial * y + 2.0 * in.p1 * x + 2.0 * in.p2 * y;
    const double j21 = y * dradial * x + 2.0 * in.p1 * x + 2.0 * in.p2 * y;
    const double j22 = radial + y * dradial * y + 6.0 * in.p1 * y + 2.0 * in.p2 * x;
    const double det = j11 * j22 - j12 * j21;
    if (!(std::abs(det) > 1e-14))
      return std::nullopt;  // at or beyond the fold of the distortion
    x -= (j22 * rx - j12 * ry) / det;
    y -= (-j21 * rx + j11 * ry) / det;
    if (!std::isfinite(x) || !std::isfinite(y))
      return std::nullopt;
  }
  return std::nullopt;
}

std::optional<PixelUv> project(const UnifiedIntrinsics& in, const Direction3& point) {
  const double projection[4] = {in.gamma1_px, in.gamma2_px, in.u0_px, in.v0_px};
  const double distortion[4] = {in.k1, in.k2, in.p1, in.p2};
  const double p[3] = {point.x, point.y, point.z};
  double uv[2];
  if (!unified_project(&in.xi, projection, &in.skew, distortion, p, uv))
    return std::nullopt;
  if (!std::isfinite(uv[0]) || !std::isfinite(uv[1]))
    return std::nullopt;
  return PixelUv{uv[0], uv[1]};
}

std::optional<Direction3> lift(const UnifiedIntrinsics& in, PixelUv pixel) {
  if (!std::isfinite(pixel.u_px) || !std::isfinite(pixel.v_px))
    return std::nullopt;
  // Invert the affine part: v = γ2 y_d + v0, u = γ1 x_d + s y_d + u0.
  const double yd = (pixel.v_px - in.v0_px) / in.gamma2_px;
  const double xd = (pixel.u_px - in.u0_px - in.skew * yd) / in.gamma1_px;
  const auto m = undistort(in, xd, yd);
  if (!m)
    return std::nullopt;
  const double x = (*m)[0], y = (*m)[1];
  const double rho2 = x * x + y * y;
  const double discriminant = 1.0 + (1.0 - in.xi * in.xi) * rho2;  // Mei eq. 6
  if (discriminant < 0.0)
    return std::nullopt;
  const double eta = (in.xi + std::sqrt(discriminant)) / (rho2 + 1.0);
  Direction3 d{eta * x, eta * y, eta - in.xi};
  const double norm = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  if (!(norm > 0.0) || !std::isfinite(norm))
    return std::nullopt;
  d = {d.x / norm, d.y / norm, d.z / norm};
  if (!(d.z >= unified_min_z_s(in.xi) - 1e-12))
    return std::nullopt;
  return d;
}

}  // namespace rv::calib::mirror
