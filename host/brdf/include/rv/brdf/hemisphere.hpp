#pragma once
// Directions in the local shading frame (z along the normal, see brdf.hpp) and the one
// sampling routine every model shares: cosine-weighted hemisphere sampling.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "rv/core/vec3.hpp"

namespace rv::brdf {

inline double cos_theta(const Vec3& w) {
  return w.z;
}
// sin²θ of a unit vector, clamped at 0 against rounding.
inline double sin2_theta(const Vec3& w) {
  return std::max(0.0, 1.0 - w.z * w.z);
}
// tan²θ = sin²θ / cos²θ; +inf at the horizon.
inline double tan2_theta(const Vec3& w) {
  return w.z == 0.0 ? HUGE_VAL : sin2_theta(w) / (w.z * w.z);
}

// A unit vector from polar angle θ (cos θ given) and azimuth φ.
inline Vec3 direction_from_angles(double cos_th, double phi_rad) {
  const double sin_th = std::sqrt(std::max(0.0, 1.0 - cos_th * cos_th));
  return {sin_th * std::cos(phi_rad), sin_th * std::sin(phi_rad), cos_th};
}

// Cosine-weighted sampling, p(ω) = cos θ / π: a uniform point on the unit disk (polar map)
// lifted onto the hemisphere (Malley's method; Pharr, Jakob & Humphreys, Physically Based
// Rendering, 4th ed., §A.5.3). The inverse-CDF polar map is used: r = √u1, φ = 2π u2.
inline Vec3 sample_cosine_hemisphere(double u1, double u2) {
  const double r = std::sqrt(u1);
  const double phi = 2.0 * std::numbers::pi * u2;
  return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1.0 - u1))};
}
inline double cosine_hemisphere_pdf(const Vec3& w) {
  return w.z > 0.0 ? w.z * std::numbers::inv_pi : 0.0;
}

// The half vector h of a reflection and wo·h. wo·h is computed as |wi + wo|/2 (since
// wo·(wi + wo) = 1 + wi·wo = |wi + wo|²/2), which is never negative, unlike the rounded dot
// product for nearly opposite grazing directions. Empty when wi = −wo (no half vector).
struct HalfVector {
  Vec3 h{};
  double wo_dot_h = 0;
};
inline std::optional<HalfVector> half_vector(const Vec3& wi, const Vec3& wo) {
  const Vec3 sum = wi + wo;
  const double length = norm(sum);
  if (length == 0.0)
    return std::nullopt;
  return HalfVector{sum / length, 0.5 * length};
}

}  // namespace rv::brdf
