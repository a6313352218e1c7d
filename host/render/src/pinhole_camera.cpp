#include "rv/render/pinhole_camera.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "rv/core/error.hpp"

namespace rv::render {

PinholeCamera::PinholeCamera(const Vec3& position_m, const Vec3& look_at_m, const Vec3& up,
                             double horizontal_fov_deg, std::size_t width_px, std::size_t height_px)
    : position_(position_m), width_(width_px), height_(height_px) {
  if (width_px == 0 || height_px == 0)
    throw Error("camera: the image must have pixels");
  if (!(horizontal_fov_deg > 0.0 && horizontal_fov_deg < 179.0))
    throw Error(ErrorContext{.field = "camera.fov_deg",
                             .expected = "a field of view in (0, 179) degrees",
                             .got = std::to_string(horizontal_fov_deg)},
                "bad field of view");
  const Vec3 view = look_at_m - position_m;
  if (!(norm(view) > 0.0))
    throw Error("camera: the camera sits on the point it looks at");
  set_axes(view, up);
  focal_px_ = 0.5 * static_cast<double>(width_) /
              std::tan(0.5 * horizontal_fov_deg * std::numbers::pi / 180.0);
  focal_y_px_ = focal_px_;
  cx_px_ = 0.5 * static_cast<double>(width_);
  cy_px_ = 0.5 * static_cast<double>(height_);
}

PinholeCamera::PinholeCamera(const Vec3& position_m, const Vec3& forward, const Vec3& up,
                             const Intrinsics& k, std::size_t width_px, std::size_t height_px)
    : position_(position_m), width_(width_px), height_(height_px) {
  if (width_px == 0 || height_px == 0)
    throw Error("camera: the image must have pixels");
  if (!(k.fx_px > 0 && k.fy_px > 0 && std::isfinite(k.fx_px) && std::isfinite(k.fy_px) &&
        std::isfinite(k.cx_px) && std::isfinite(k.cy_px)))
    throw Error(
        ErrorContext{.field = "camera intrinsics",
                     .expected = "finite focal lengths > 0 px and a finite principal point"},
        "bad camera intrinsics");
  if (!(norm(forward) > 0.0))
    throw Error("camera: no view direction");
  set_axes(forward, up);
  focal_px_ = k.fx_px;
  focal_y_px_ = k.fy_px;
  cx_px_ = k.cx_px;
  cy_px_ = k.cy_px;
}

void PinholeCamera::set_axes(const Vec3& forward, const Vec3& up) {
  forward_ = normalized(forward);
  const Vec3 right = cross(forward_, up);
  if (!(norm(right) > 1e-9))
    throw Error("camera: the view direction is parallel to 'up'");
  right_ = normalized(right);
  down_ = cross(forward_, right_);  // right-handed: forward × right points down
}

Vec3 PinholeCamera::ray_direction(double x, double y) const noexcept {
  return normalized(forward_ + right_ * ((x - cx_px_) / focal_px_) +
                    down_ * ((y - cy_px_) / focal_y_px_));
}

std::optional<PixelPoint> PinholeCamera::project(const Vec3& point_m) const noexcept {
  const Vec3 v = point_m - position_;
  const double depth = dot(v, forward_);
  if (!(depth > 0.0))
    return std::nullopt;
  return PixelPoint{cx_px_ + focal_px_ * dot(v, right_) / depth,
                    cy_px_ + focal_y_px_ * dot(v, down_) / depth};
}

}  // namespace rv::render
