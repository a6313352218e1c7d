#pragma once
// A convex paraboloidal front-surface mirror and the exact ray–paraboloid intersection.
//
// Mirror frame: origin at the apex (vertex); z along the mirror axis pointing from the apex
// INTO the mirror (away from the side it reflects to and from the camera); x, y across. The
// surface is z = r²/(2p), r² = x² + y², p the focal parameter (semi-latus rectum = twice the
// focal length, rigs/sim.toml and docs/formats/rig-config.md), so the camera on the axis
// sits at z = −camera_distance and sees the convex side; the horizon (90° from the axis)
// reflects near r = p (exactly at r = p for a camera at infinity, Nayar, CVPR 1997, §3).
//
// Orientation in the rig (east-north-up) frame: mirror → rig = orientation · nominal, with
//   facing_up = true  (the sky mirror): convex side up, the camera above it looking down;
//                     nominal = rotation by π about east: x_M = east, y_M = south, z_M = down;
//   facing_up = false (the ground mirror): convex side down, the camera below looking up;
//                     nominal = identity: x_M = east, y_M = north, z_M = up.
// `orientation` is the small tilt of a real mounting (identity when nominal). The blind spot
// (the camera seeing itself) is therefore around the zenith for the sky mirror and around
// the nadir for the ground mirror, as in the reference rig.
#include <cmath>
#include <optional>

#include "rv/core/vec3.hpp"
#include "rv/sim/aluminium_reflectance.hpp"
#include "rv/sim/rotation.hpp"
#include "rv/spectral/spectrum.hpp"

namespace rv::sim {

struct ParabolicMirror {
  double focal_parameter_m = 0.0;  // p > 0
  double rim_radius_m = 0.0;       // > 0: the mirror is the cap r ≤ rim_radius_m
  bool facing_up = true;
  Vec3 apex_position_m{};  // rig frame
  Rotation orientation{};  // tilt applied after the nominal frame (see above)
  // Spectral reflectance at normal incidence (bare aluminium, aluminium_reflectance.hpp).
  // The angle dependence is aluminium_reflectance(λ, incidence).
  spectral::Spectrum reflectance = aluminium_reflectance_spectrum();
};

// rv::Error naming the field ("mirror.focal_parameter_m", …) for non-finite or
// non-positive geometry and for a reflectance outside [0, 1].
void validate(const ParabolicMirror& mirror);

Rotation nominal_mirror_to_rig(bool facing_up);
Rotation mirror_to_rig(const ParabolicMirror& mirror);

// Sag of the surface at radius r: r²/(2p).
constexpr double paraboloid_sag_m(double focal_parameter_m, double radius_m) {
  return radius_m * radius_m / (2.0 * focal_parameter_m);
}

// The first intersection (distance t > 0 along the ray, point o + t d) of a ray with the
// whole paraboloid x² + y² = 2 p z, both in the mirror frame, for an origin on the convex
// side: c = o_x² + o_y² − 2 p o_z > 0 (checked by the callers once per view).
//
// With β = o_x d_x + o_y d_y − p d_z and a = d_x² + d_y², the ray parameter solves
// a t² + 2 β t + c = 0. Because c > 0 both roots have the sign of −β, so the ray reaches the
// surface only when β < 0; the nearer root is written as t = c / (−β + √(β² − a c))
// (the cancellation-free form of the quadratic formula, Numerical Recipes 3rd ed. §5.6,
// eq. 5.6.4–5.6.5), which stays exact as a → 0 (rays parallel to the axis, where the
// equation degenerates to the linear 2 β t + c = 0 and t = −c/(2β)).
struct ParaboloidHit {
  double distance_m = 0.0;
  Vec3 point_m{};
};
inline std::optional<ParaboloidHit> intersect_paraboloid(double focal_parameter_m,
                                                         const Vec3& origin_m,
                                                         const Vec3& direction) {
  const double a = direction.x * direction.x + direction.y * direction.y;
  const double beta =
      origin_m.x * direction.x + origin_m.y * direction.y - focal_parameter_m * direction.z;
  const double c =
      origin_m.x * origin_m.x + origin_m.y * origin_m.y - 2.0 * focal_parameter_m * origin_m.z;
  if (!(beta < 0.0))
    return std::nullopt;
  const double discriminant = beta * beta - a * c;
  if (discriminant < 0.0)
    return std::nullopt;
  const double t = c / (std::sqrt(discriminant) - beta);
  return ParaboloidHit{t, origin_m + t * direction};
}

// Unit normal at a surface point, pointing out of the convex side (toward the camera):
// the gradient of x² + y² − 2 p z is (2x, 2y, −2p), so n = (x, y, −p)/√(x² + y² + p²).
inline Vec3 paraboloid_outward_normal(double focal_parameter_m, const Vec3& point_m) {
  const double inverse_length = 1.0 / std::sqrt(point_m.x * point_m.x + point_m.y * point_m.y +
                                                focal_parameter_m * focal_parameter_m);
  return Vec3{point_m.x, point_m.y, -focal_parameter_m} * inverse_length;
}

}  // namespace rv::sim
