#include "rv/sim/mirror_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "rv/core/error.hpp"
#include "rv/sim/radial_distortion.hpp"

namespace rv::sim {
namespace {

constexpr double kUnbounded = std::numeric_limits<double>::max();

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

[[noreturn]] void bad_field(const std::string& field, const char* expected, double got,
                            const char* what) {
  throw Error(ErrorContext{.field = field, .expected = expected, .got = std::to_string(got)}, what);
}

// The camera centre in the mirror frame, and c = x² + y² − 2 p z (> 0 on the convex side).
Vec3 camera_in_mirror_frame(const MirrorView& view) {
  return mirror_to_rig(view.mirror)
      .apply_inverse(view.camera.position_m - view.mirror.apex_position_m);
}
double convex_side_measure(double focal_parameter_m, const Vec3& point_m) {
  return point_m.x * point_m.x + point_m.y * point_m.y - 2.0 * focal_parameter_m * point_m.z;
}

void validate_occluder_sizes(const MirrorView& view) {
  const auto check = [](double value, const char* field) {
    if (!(std::isfinite(value) && value >= 0.0)) {
      bad_field(field, "a finite value >= 0", value, "invalid camera occluder");
    }
  };
  check(view.occluder_radius_m, "occluder_radius_m");
  check(view.occluder_front_m, "occluder_front_m");
  check(view.occluder_back_m, "occluder_back_m");
  if (view.occluder_radius_m > 0.0 && !(view.occluder_front_m + view.occluder_back_m > 0.0)) {
    bad_field("occluder_back_m", "occluder_front_m + occluder_back_m > 0 for a body of radius > 0",
              view.occluder_back_m, "invalid camera occluder");
  }
}

const PerspectiveCamera& validated(const PerspectiveCamera& camera) {
  validate(camera);
  return camera;
}

}  // namespace

const char* to_string(TraceStatus status) {
  switch (status) {
    case TraceStatus::sky_or_ground_ray:
      return "sky_or_ground_ray";
    case TraceStatus::outside_rim:
      return "outside_rim";
    case TraceStatus::occluded_by_camera:
      return "occluded_by_camera";
    case TraceStatus::occluded_by_mount:
      return "occluded_by_mount";
    case TraceStatus::missed_mirror:
      return "missed_mirror";
  }
  return "unknown";
}

void validate(const MirrorView& view) {
  validate(view.camera);
  validate(view.mirror);
  validate_occluder_sizes(view);
  if (view.mount_arm)
    validate(*view.mount_arm, "mount_arm");
  const Vec3 camera_m = camera_in_mirror_frame(view);
  const double c = convex_side_measure(view.mirror.focal_parameter_m, camera_m);
  if (!(std::isfinite(c) && c > 0.0)) {
    throw Error(ErrorContext{.field = "camera.position_m",
                             .expected = "a camera centre on the convex side of the mirror",
                             .got = "a centre on or inside the paraboloid"},
                "camera inside the mirror");
  }
}

MirrorTracer::MirrorTracer(const MirrorView& view)
    : camera_(validated(view.camera)),
      camera_to_mirror_(mirror_to_rig(view.mirror).inverse() * view.camera.orientation),
      mirror_to_rig_(mirror_to_rig(view.mirror)),
      apex_m_(view.mirror.apex_position_m),
      camera_in_mirror_m_(camera_in_mirror_frame(view)),
      focal_parameter_m_(view.mirror.focal_parameter_m),
      rim_radius2_m2_(view.mirror.rim_radius_m * view.mirror.rim_radius_m),
      principal_u_px_(principal_point(view.camera).u_px),
      principal_v_px_(principal_point(view.camera).v_px),
      normalised_per_px_(view.camera.pixel_pitch_m / view.camera.focal_length_m),
      undistorter_(
          view.camera.k1 != 0.0 || view.camera.k2 != 0.0
              ? std::optional<RadialUndistorter>(std::in_place, view.camera.k1, view.camera.k2)
              : std::nullopt) {
  // The geometry checks of validate(view) (the camera's ran first, above); the reflectance
  // is not needed to trace.
  if (!(std::isfinite(view.mirror.focal_parameter_m) && view.mirror.focal_parameter_m > 0.0)) {
    bad_field("mirror.focal_parameter_m", "a finite value > 0", view.mirror.focal_parameter_m,
              "invalid parabolic mirror");
  }
  if (!(std::isfinite(view.mirror.rim_radius_m) && view.mirror.rim_radius_m > 0.0)) {
    bad_field("mirror.rim_radius_m", "a finite value > 0", view.mirror.rim_radius_m,
              "invalid parabolic mirror");
  }
  if (!finite(apex_m_)) {
    throw Error(ErrorContext{.field = "mirror.apex_position_m", .expected = "finite coordinates"},
                "invalid parabolic mirror");
  }
  validate_occluder_sizes(view);
  const double c = convex_side_measure(focal_parameter_m_, camera_in_mirror_m_);
  if (!(std::isfinite(c) && c > 0.0)) {
    throw Error(ErrorContext{.field = "camera.position_m",
                             .expected = "a camera centre on the convex side of the mirror",
                             .got = "a centre on or inside the paraboloid"},
                "camera inside the mirror");
  }
  if (view.occluder_radius_m > 0.0) {
    const Vec3 axis = view.camera.orientation.column(2);
    body_.emplace(CylinderOccluder{view.camera.position_m - view.occluder_back_m * axis,
                                   view.camera.position_m + view.occluder_front_m * axis,
                                   view.occluder_radius_m});
  }
  if (view.mount_arm) {
    validate(*view.mount_arm, "mount_arm");
    arm_.emplace(*view.mount_arm);
  }
}

TraceResult MirrorTracer::trace(double u_px, double v_px) const {
  if (!std::isfinite(u_px) || !std::isfinite(v_px)) {
    throw Error(ErrorContext{.field = "u_px, v_px", .expected = "finite pixel coordinates"},
                "trace of a non-finite sensor position");
  }
  // camera_frame_direction() with the per-view constants hoisted out. The direction is kept
  // unnormalised, (x, y, 1), through the intersection and the reflection (neither needs a
  // unit vector), so that its square root runs beside them rather than before them.
  const NormalizedPoint distorted{(u_px - principal_u_px_) * normalised_per_px_,
                                  (v_px - principal_v_px_) * normalised_per_px_};
  const NormalizedPoint undistorted = undistorter_ ? (*undistorter_)(distorted) : distorted;
  const Vec3 direction_camera{undistorted.x, undistorted.y, 1.0};
  const double inverse_length = 1.0 / norm(direction_camera);

  const Vec3 direction_rig = camera_.orientation.apply(direction_camera);  // unnormalised
  TraceResult result;
  result.camera_ray = {camera_.position_m, direction_rig * inverse_length};

  const Vec3 d = camera_to_mirror_.apply(direction_camera);
  const std::optional<ParaboloidHit> hit =
      intersect_paraboloid(focal_parameter_m_, camera_in_mirror_m_, d);
  const double hit_radius2 =
      hit ? hit->point_m.x * hit->point_m.x + hit->point_m.y * hit->point_m.y : 0.0;
  const bool on_mirror = hit && hit_radius2 <= rim_radius2_m2_;

  // The arm seen directly, between the camera and the mirror (or anywhere, past the rim).
  // Distances along the unnormalised direction, like hit->distance_m.
  if (arm_ && arm_->entry_distance(camera_.position_m, direction_rig,
                                   on_mirror ? hit->distance_m : kUnbounded)) {
    result.status = TraceStatus::occluded_by_mount;
    result.outgoing = result.camera_ray;
    return result;
  }
  if (!hit) {
    result.status = TraceStatus::missed_mirror;
    result.outgoing = result.camera_ray;
    return result;
  }

  // Gradient m = (x, y, −p) of x² + y² − 2pz, pointing out of the convex side
  // (paraboloid_outward_normal() is m/|m|). Law of reflection about it:
  // w = d − 2 (d·m) m / (m·m), the same as rv::reflect(d, m/|m|) with one division.
  const Vec3 m{hit->point_m.x, hit->point_m.y, -focal_parameter_m_};
  const double m_dot_m = dot(m, m);
  const double d_dot_m = dot(d, m);
  const double inverse_m_length = 1.0 / std::sqrt(m_dot_m);
  const Vec3 hit_point_m = apex_m_ + mirror_to_rig_.apply(hit->point_m);
  result.hit_point_m = hit_point_m;
  result.normal = mirror_to_rig_.apply(m) * inverse_m_length;
  result.hit_radius_m = std::sqrt(hit_radius2);
  result.cos_incidence = -d_dot_m * inverse_m_length * inverse_length;
  if (!on_mirror) {
    result.status = TraceStatus::outside_rim;
    result.outgoing = result.camera_ray;
  } else {
    const Vec3 w = d - (2.0 * d_dot_m / m_dot_m) * m;  // |w| = |d|
    const Vec3 out_direction = mirror_to_rig_.apply(w) * inverse_length;
    result.outgoing = {hit_point_m, out_direction};
    result.status = TraceStatus::sky_or_ground_ray;
    const std::optional<double> body_t =
        body_ ? body_->entry_distance(hit_point_m, out_direction, kUnbounded) : std::nullopt;
    const std::optional<double> arm_t =
        arm_ ? arm_->entry_distance(hit_point_m, out_direction, kUnbounded) : std::nullopt;
    if (body_t && (!arm_t || *body_t <= *arm_t)) {
      result.status = TraceStatus::occluded_by_camera;
    } else if (arm_t) {
      result.status = TraceStatus::occluded_by_mount;
    }
  }
  const double check = result.hit_point_m.x + result.hit_point_m.y + result.hit_point_m.z +
                       result.outgoing.direction.x + result.outgoing.direction.y +
                       result.outgoing.direction.z + result.cos_incidence;
  if (!std::isfinite(check)) {
    throw Error(ErrorContext{.field = "mirror view", .expected = "finite geometry"},
                "mirror trace produced a non-finite value");
  }
  return result;
}

TraceResult trace_mirror_pixel(const MirrorView& view, double u_px, double v_px) {
  return MirrorTracer(view).trace(u_px, v_px);
}

MirrorView make_mirror_view(const MirrorAssemblySpec& spec) {
  if (!(std::isfinite(spec.camera_distance_m) && spec.camera_distance_m > 0.0)) {
    bad_field("camera_distance_m", "a finite value > 0", spec.camera_distance_m,
              "invalid mirror assembly");
  }
  const MirrorMisalignment& m = spec.misalignment;
  for (const double value : {m.decentre_x_m, m.decentre_y_m, m.tilt_x_rad, m.tilt_y_rad}) {
    if (!std::isfinite(value)) {
      bad_field("misalignment", "finite decentre and tilt", value, "invalid mirror assembly");
    }
  }
  if (!finite(spec.apex_position_m)) {
    throw Error(ErrorContext{.field = "apex_position_m", .expected = "finite coordinates"},
                "invalid mirror assembly");
  }
  const Rotation nominal = nominal_mirror_to_rig(spec.facing_up);
  MirrorView view;
  view.camera = spec.camera;
  view.camera.position_m =
      spec.apex_position_m + nominal.apply({0.0, 0.0, -spec.camera_distance_m});
  view.camera.orientation = nominal;
  view.mirror.focal_parameter_m = spec.focal_parameter_m;
  view.mirror.rim_radius_m = spec.rim_radius_m;
  view.mirror.facing_up = spec.facing_up;
  view.mirror.apex_position_m =
      spec.apex_position_m + nominal.apply({m.decentre_x_m, m.decentre_y_m, 0.0});
  const Rotation tilt = Rotation::from_axis_angle({1.0, 0.0, 0.0}, m.tilt_x_rad) *
                        Rotation::from_axis_angle({0.0, 1.0, 0.0}, m.tilt_y_rad);
  // mirror → rig = orientation · nominal = nominal · tilt.
  view.mirror.orientation = nominal * tilt * nominal.inverse();
  view.occluder_radius_m = spec.occluder_radius_m;
  view.occluder_front_m = spec.occluder_front_m;
  view.occluder_back_m = spec.occluder_back_m;
  view.mount_arm = spec.mount_arm;
  validate(view);
  return view;
}

double focal_length_to_fit_rim_m(double rim_radius_m, double focal_parameter_m,
                                 double camera_distance_m, double pixel_pitch_m,
                                 std::size_t width_px, std::size_t height_px, double rim_fraction) {
  for (const double value :
       {rim_radius_m, focal_parameter_m, camera_distance_m, pixel_pitch_m, rim_fraction}) {
    if (!(std::isfinite(value) && value > 0.0)) {
      bad_field("focal_length_to_fit_rim_m", "finite values > 0", value, "invalid argument");
    }
  }
  if (width_px == 0 || height_px == 0) {
    bad_field("width_px, height_px", "at least 1", 0.0, "invalid argument");
  }
  // Nominal rim image radius ρ = (f/pitch) · R / (D + R²/(2p)) (pinhole projection of the rim
  // circle, which lies at depth D + sag).
  const double half_side_px = 0.5 * static_cast<double>(std::min(width_px, height_px));
  const double depth_m = camera_distance_m + paraboloid_sag_m(focal_parameter_m, rim_radius_m);
  return rim_fraction * half_side_px * pixel_pitch_m * depth_m / rim_radius_m;
}

}  // namespace rv::sim
