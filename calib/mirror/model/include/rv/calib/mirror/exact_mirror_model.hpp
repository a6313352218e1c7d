#pragma once
// The exact model of a perspective camera looking into a convex paraboloidal mirror: the ray
// through the lens (pinhole with Brown radial distortion), its intersection with the mirror
// surface, and the law of reflection about the true surface normal. No single viewpoint is
// assumed: a perspective camera at a finite distance sees a paraboloid through a caustic, not
// a point (Swaminathan, Grossberg & Nayar, "Non-single viewpoint catadioptric cameras",
// IJCV 66(3), 2006), which is what the unified model (unified_model.hpp) approximates.
//
// Frames (written here independently of the virtual rig, whose optics are the truth this
// model is tested against; DESIGN.md, "Honest validation"):
//   camera frame C: origin at the perspective centre, x right, y down the image, z forward;
//   mirror frame M: origin at the apex, z along the mirror axis away from the camera, the
//     surface z = r²/(2p), r² = x² + y², p the focal parameter (twice the focal length f;
//     the focus at z = p/2; the convention z = r²/(4f) − f only moves the origin to the focus);
//   M → C: X_C = Rx(tilt_x) Ry(tilt_y) X_M + (decentre_x, decentre_y, camera_distance), i.e.
//     the nominal mirror is on the optical axis at camera_distance, apex towards the camera,
//     then displaced across the axis and turned about its apex.
// Pixels: OpenCV's convention (pixel centres at integers); x_d = x (1 + k1 r² + k2 r⁴)
// (Brown 1966, radial terms), u = f_u x_d + c_u, v = f_v y_d + c_v.
#include <optional>
#include <string>

#include "rv/calib/mirror/unified_model.hpp"

namespace rv::calib::mirror {

struct ExactMirrorModel {
  double fu_px = 0, fv_px = 0;   // lens focal length in pixels
  double cu_px = 0, cv_px = 0;   // principal point
  double k1 = 0, k2 = 0;         // radial distortion
  double focal_parameter_m = 0;  // p > 0
  double camera_distance_m = 0;  // perspective centre to the apex along the optical axis, > 0
  double decentre_x_m = 0, decentre_y_m = 0;
  double tilt_x_rad = 0, tilt_y_rad = 0;
  double rim_radius_m = 0;  // > 0: the mirror is the cap r ≤ rim; 0: unlimited
};

// rv::Error naming the field for non-finite values, f ≤ 0, p ≤ 0, distance ≤ 0, a negative
// rim, or a camera on or inside the paraboloid.
void validate(const ExactMirrorModel& model);

enum class ExactStatus {
  ok,
  missed_mirror,
  outside_rim,
  undistortion_failed,
  no_convergence,
  behind_camera
};
const char* to_string(ExactStatus status);

struct ExactRay {
  ExactStatus status = ExactStatus::missed_mirror;
  Direction3 mirror_point_m{};  // camera frame
  Direction3 direction{};       // reflected direction, unit, camera frame
  double hit_radius_m = 0;      // r of the mirror point in M
};

// Pixel → the reflected ray (the world it sees). Never NaN: a pixel that misses the mirror,
// lands beyond the rim or cannot be undistorted returns the status saying so.
ExactRay back_project(const ExactMirrorModel& model, PixelUv pixel);

struct ExactProjection {
  ExactStatus status = ExactStatus::no_convergence;
  PixelUv pixel{};
  int iterations = 0;
  double residual_rad = 0;  // angle between the reflected ray and the target at the end
};

struct ExactProjectionOptions {
  int max_iterations = 50;
  double tolerance_rad = 1e-12;
};

// World direction (at infinity, camera frame) → pixel. The mirror point (x, y) in M solves the
// reflection law: the camera ray to it, reflected about the normal there, points along the
// target. Newton's method on the two components of the reflected direction across the target,
// with a central-difference Jacobian and step halving (Dennis & Schnabel 1983, §6.3), seeded
// by the unified model with ξ = 1 (the exact solution for an orthographic camera:
// (x, y) = p (d_x, d_y) / (1 − d_z) in M, Nayar CVPR 1997). The answer is accepted when the
// residual is below tolerance_rad and the pixel traces back to the same mirror point.
ExactProjection project_direction(const ExactMirrorModel& model, Direction3 direction,
                                  const ExactProjectionOptions& options = {});
// A finite point (camera frame): the same with the target direction from the mirror point to it.
ExactProjection project_point(const ExactMirrorModel& model, Direction3 point_m,
                              const ExactProjectionOptions& options = {});

}  // namespace rv::calib::mirror
