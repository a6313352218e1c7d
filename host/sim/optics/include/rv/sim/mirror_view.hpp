#pragma once
// One mirror assembly of the virtual rig: a perspective camera looking into a convex
// paraboloidal mirror, with the camera body and an optional mount arm in the way. Pixels
// are traced exactly: camera ray → ray–paraboloid intersection → reflection about the true
// surface normal → occlusion test. No projection model (unified/Mei or other) is involved:
// this is the truth the pipeline's mirror calibration is tested against (DESIGN.md, "Honest
// validation"; issue 8).
#include <cmath>
#include <cstddef>
#include <optional>

#include "rv/core/vec3.hpp"
#include "rv/sim/occluder.hpp"
#include "rv/sim/parabolic_mirror.hpp"
#include "rv/sim/perspective_camera.hpp"
#include "rv/sim/radial_distortion.hpp"
#include "rv/sim/ray.hpp"
#include "rv/sim/rotation.hpp"

namespace rv::sim {

struct MirrorView {
  PerspectiveCamera camera{};
  ParabolicMirror mirror{};
  // The camera body and lens: a solid cylinder of this radius about the optical axis,
  // reaching occluder_front_m in front of the perspective centre (toward the mirror) and
  // occluder_back_m behind it. A radius of 0 means no body (nothing blocks the reflection).
  double occluder_radius_m = 0.0;
  double occluder_front_m = 0.0;
  double occluder_back_m = 0.2;
  // A mount arm (rig frame). It is tested against the camera ray before the mirror (the
  // arm seen directly) and against the reflected ray (the arm seen in the mirror).
  std::optional<CylinderOccluder> mount_arm{};
};

// rv::Error naming the field for any non-finite or inconsistent value: the camera and
// mirror fields (validate() of each), a negative or non-finite occluder size, the camera
// centre on or inside the paraboloid ("camera inside the mirror"), or a mount arm that is
// not a cylinder.
void validate(const MirrorView& view);

enum class TraceStatus {
  sky_or_ground_ray,   // reflected off the mirror into the world: `outgoing` is that ray
  outside_rim,         // met the paraboloid beyond the rim: the pixel sees past the mirror
  occluded_by_camera,  // the reflected ray hits the camera body: the pixel sees the camera
  occluded_by_mount,   // the camera ray or the reflected ray hits the mount arm
  missed_mirror,       // the camera ray never meets the paraboloid
};

const char* to_string(TraceStatus status);

struct TraceResult {
  TraceStatus status = TraceStatus::missed_mirror;
  // The camera ray of the pixel (origin at the perspective centre, rig frame).
  Ray camera_ray{};
  // sky_or_ground_ray, occluded_*: the reflected ray, from the mirror point; outside_rim and
  // missed_mirror: the camera ray again (nothing reflected it).
  Ray outgoing{};
  // On the mirror surface (outside_rim: on its continuation beyond the rim); zero for
  // missed_mirror and for a mount arm hit before the mirror. Rig frame.
  Vec3 hit_point_m{};
  Vec3 normal{};               // unit, pointing out of the convex side
  double hit_radius_m = 0.0;   // r of the hit point in the mirror frame
  double cos_incidence = 0.0;  // cosine of the angle between −(camera ray) and the normal
  // Angle of incidence in [0, π/2] (for aluminium_reflectance).
  double incidence_rad() const { return std::acos(std::fmin(1.0, std::fmax(0.0, cos_incidence))); }
};

// A MirrorView validated once and prepared for fast tracing: trace() allocates nothing and
// costs one distortion inverse (when k1 or k2 ≠ 0), one quadratic, one reflection and the
// occluder tests. Use it in loops; trace_mirror_pixel() is the one-call form.
class MirrorTracer {
 public:
  explicit MirrorTracer(const MirrorView& view);

  // Traces sensor position (u, v) (any finite position, on the sensor or not). rv::Error for
  // non-finite (u, v), where the lens distortion cannot be inverted, or if a non-finite
  // number would come out.
  TraceResult trace(double u_px, double v_px) const;

  const PerspectiveCamera& camera() const { return camera_; }

 private:
  PerspectiveCamera camera_;
  Rotation camera_to_mirror_;
  Rotation mirror_to_rig_;
  Vec3 apex_m_;
  Vec3 camera_in_mirror_m_;
  double focal_parameter_m_;
  double rim_radius2_m2_;
  double principal_u_px_;
  double principal_v_px_;
  double normalised_per_px_;  // pitch / f
  std::optional<RadialUndistorter> undistorter_;
  std::optional<PreparedCylinder> body_;
  std::optional<PreparedCylinder> arm_;
};

// Validates the view, then traces one position: MirrorTracer(view).trace(u_px, v_px).
TraceResult trace_mirror_pixel(const MirrorView& view, double u_px, double v_px);

// Misalignment of the mirror relative to its camera, in the nominal mirror frame (x_M, y_M
// as in parabolic_mirror.hpp, which coincide with the camera's x and y in the nominal
// assembly): the apex is displaced across the axis by (decentre_x_m, decentre_y_m) and the
// mirror is turned about its apex by tilt_x_rad about x_M, then tilt_y_rad about y_M
// (mirror → rig = nominal · Rx(tilt_x) · Ry(tilt_y)). The camera keeps its nominal pose.
struct MirrorMisalignment {
  double decentre_x_m = 0.0;
  double decentre_y_m = 0.0;
  double tilt_x_rad = 0.0;
  double tilt_y_rad = 0.0;
};

struct MirrorAssemblySpec {
  PerspectiveCamera camera{};  // intrinsics; position_m and orientation are set by the builder
  double focal_parameter_m = 0.0;
  double rim_radius_m = 0.0;
  double camera_distance_m = 0.0;  // perspective centre to the nominal apex, on the axis
  bool facing_up = true;
  Vec3 apex_position_m{};  // nominal apex in the rig frame
  double occluder_radius_m = 0.0;
  double occluder_front_m = 0.0;
  double occluder_back_m = 0.2;
  std::optional<CylinderOccluder> mount_arm{};
  MirrorMisalignment misalignment{};
};

// The nominal assembly: the camera on the mirror axis at camera_distance_m from the apex on
// the convex side, looking along the axis at the apex, camera frame = nominal mirror frame
// (sky mirror: image right = east, image down = south; ground mirror: right = east, down =
// north), then the misalignment applied to the mirror. Validates the result; rv::Error for
// camera_distance_m ≤ 0 or non-finite misalignment.
MirrorView make_mirror_view(const MirrorAssemblySpec& spec);

// The focal length that images the rim circle of a nominal assembly with a radius of
// rim_fraction × (the shorter sensor half-side): f = fraction · (min(w, h)/2) · pitch ·
// (distance + rim sag) / rim radius. rv::Error for non-positive or non-finite input.
double focal_length_to_fit_rim_m(double rim_radius_m, double focal_parameter_m,
                                 double camera_distance_m, double pixel_pitch_m,
                                 std::size_t width_px, std::size_t height_px, double rim_fraction);

}  // namespace rv::sim
