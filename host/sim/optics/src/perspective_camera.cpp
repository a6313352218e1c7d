#include "rv/sim/perspective_camera.hpp"

#include <cmath>
#include <string>

#include "rv/core/error.hpp"
#include "rv/sim/radial_distortion.hpp"

namespace rv::sim {
namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

[[noreturn]] void bad_field(const char* field, const char* expected, double got) {
  throw Error(ErrorContext{.field = std::string("camera.") + field,
                           .expected = expected,
                           .got = std::to_string(got)},
              "invalid perspective camera");
}

}  // namespace

void validate(const PerspectiveCamera& camera) {
  if (!(std::isfinite(camera.focal_length_m) && camera.focal_length_m > 0.0)) {
    bad_field("focal_length_m", "a finite value > 0", camera.focal_length_m);
  }
  if (!(std::isfinite(camera.pixel_pitch_m) && camera.pixel_pitch_m > 0.0)) {
    bad_field("pixel_pitch_m", "a finite value > 0", camera.pixel_pitch_m);
  }
  if (camera.width_px == 0)
    bad_field("width_px", "at least 1", 0.0);
  if (camera.height_px == 0)
    bad_field("height_px", "at least 1", 0.0);
  if (!std::isfinite(camera.principal_point_offset_x_px)) {
    bad_field("principal_point_offset_x_px", "a finite value", camera.principal_point_offset_x_px);
  }
  if (!std::isfinite(camera.principal_point_offset_y_px)) {
    bad_field("principal_point_offset_y_px", "a finite value", camera.principal_point_offset_y_px);
  }
  if (!std::isfinite(camera.k1))
    bad_field("k1", "a finite value", camera.k1);
  if (!std::isfinite(camera.k2))
    bad_field("k2", "a finite value", camera.k2);
  if (!finite(camera.position_m)) {
    throw Error(ErrorContext{.field = "camera.position_m", .expected = "finite coordinates"},
                "invalid perspective camera");
  }
}

Pixel principal_point(const PerspectiveCamera& camera) {
  return {0.5 * static_cast<double>(camera.width_px) + camera.principal_point_offset_x_px,
          0.5 * static_cast<double>(camera.height_px) + camera.principal_point_offset_y_px};
}

double focal_length_px(const PerspectiveCamera& camera) {
  return camera.focal_length_m / camera.pixel_pitch_m;
}

Vec3 camera_frame_direction(const PerspectiveCamera& camera, double u_px, double v_px) {
  const Pixel centre = principal_point(camera);
  const double scale = camera.pixel_pitch_m / camera.focal_length_m;
  const NormalizedPoint distorted{(u_px - centre.u_px) * scale, (v_px - centre.v_px) * scale};
  if (camera.k1 == 0.0 && camera.k2 == 0.0)
    return {distorted.x, distorted.y, 1.0};
  const NormalizedPoint p = undistort_normalized(camera.k1, camera.k2, distorted);
  return {p.x, p.y, 1.0};
}

Ray pixel_ray(const PerspectiveCamera& camera, double u_px, double v_px) {
  validate(camera);
  if (!std::isfinite(u_px) || !std::isfinite(v_px)) {
    throw Error(ErrorContext{.field = "u_px, v_px", .expected = "finite pixel coordinates"},
                "pixel ray of a non-finite position");
  }
  const Vec3 direction_camera = camera_frame_direction(camera, u_px, v_px);
  return {camera.position_m, normalized(camera.orientation.apply(direction_camera))};
}

std::optional<Pixel> project(const PerspectiveCamera& camera, Vec3 point_rig_m) {
  validate(camera);
  if (!finite(point_rig_m)) {
    throw Error(ErrorContext{.field = "point_rig_m", .expected = "finite coordinates"},
                "projection of a non-finite point");
  }
  const Vec3 p = camera.orientation.apply_inverse(point_rig_m - camera.position_m);
  if (!(p.z > 0.0))
    return std::nullopt;
  const NormalizedPoint undistorted{p.x / p.z, p.y / p.z};
  if (const std::optional<double> fold = distortion_fold_radius(camera.k1, camera.k2)) {
    if (std::hypot(undistorted.x, undistorted.y) >= *fold)
      return std::nullopt;
  }
  const NormalizedPoint d = distort_normalized(camera.k1, camera.k2, undistorted);
  const Pixel centre = principal_point(camera);
  const double f_px = focal_length_px(camera);
  const Pixel result{centre.u_px + f_px * d.x, centre.v_px + f_px * d.y};
  if (!std::isfinite(result.u_px) || !std::isfinite(result.v_px))
    return std::nullopt;
  return result;
}

bool inside_sensor(const PerspectiveCamera& camera, Pixel pixel) {
  return pixel.u_px >= 0.0 && pixel.v_px >= 0.0 &&
         pixel.u_px < static_cast<double>(camera.width_px) &&
         pixel.v_px < static_cast<double>(camera.height_px);
}

}  // namespace rv::sim
