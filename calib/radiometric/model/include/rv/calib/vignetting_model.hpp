#pragma once
// Radial vignetting with a free centre: the relative illumination of the focal plane,
//   V(x, y) = 1 + k2 ρ² + k4 ρ⁴ + k6 ρ⁶,   ρ² = ((x − cx)² + (y − cy)²) / h²,
// h = half the frame diagonal (pixels), (cx, cy) the optical centre (pixels). An even
// polynomial in the radius is the vignetting model of Goldman & Chen, "Vignette and exposure
// calibration and compensation", ICCV 2005, §3 (eq. 4), and of Kang & Weiss, ECCV 2000; it
// absorbs the natural cos⁴ fall-off (cos⁴θ = (1 + tan²θ)⁻² = 1 − 2a ρ² + 3a² ρ⁴ − 4a³ ρ⁶ …,
// tanθ ∝ ρ) for the lenses we use. Gauge: V(centre) = 1 exactly, so the responsivity is
// that of the optical centre.
#include <array>

namespace rv::calib {

struct VignettingModel {
  double centre_x_px = 0.0;
  double centre_y_px = 0.0;
  double k2 = 0.0, k4 = 0.0, k6 = 0.0;
  double norm_radius_px = 1.0;  // h

  template <typename T>
  static T evaluate(T x, T y, T cx, T cy, T k2, T k4, T k6, double h) {
    const T dx = (x - cx) / h;
    const T dy = (y - cy) / h;
    const T r2 = dx * dx + dy * dy;
    return T(1.0) + r2 * (k2 + r2 * (k4 + r2 * k6));
  }
  // The mean of V over a block of photosites centred at (x, y) whose positions have variance
  // σ² in x and in y: the second-order Taylor term of the mean, ½ σ² ∇²V = 2 (σ²/h²)
  // (f′(s) + s f″(s)) with f(s) = 1 + k2 s + k4 s² + k6 s³, s = ρ², i.e.
  //   ⟨V⟩ = V(x, y) + 2 (σ²/h²)(k2 + 4 k4 s + 9 k6 s²)   (odd moments vanish on the grid;
  // the next term is O(σ⁴/h⁴), < 1e-5 for 16-photosite blocks on a 96 × 64 frame).
  template <typename T>
  static T block_mean(T x, T y, T cx, T cy, T k2, T k4, T k6, double h, double sigma2_px2) {
    const T dx = (x - cx) / h;
    const T dy = (y - cy) / h;
    const T s = dx * dx + dy * dy;
    const T v = T(1.0) + s * (k2 + s * (k4 + s * k6));
    return v + T(2.0 * sigma2_px2 / (h * h)) * (k2 + T(4.0) * k4 * s + T(9.0) * k6 * s * s);
  }
  double at(double x_px, double y_px) const {
    return evaluate(x_px, y_px, centre_x_px, centre_y_px, k2, k4, k6, norm_radius_px);
  }
  // ∂V/∂(cx, cy, k2, k4, k6) at (x, y): for propagating the fit's covariance.
  std::array<double, 5> gradient(double x_px, double y_px) const;
};

}  // namespace rv::calib
