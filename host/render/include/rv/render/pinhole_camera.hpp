#pragma once
// The at-range observer as an ideal pinhole camera in the world frame (ENU, metres): image x
// to the right, y down, (0, 0) the top-left corner of the top-left pixel. The at-range
// camera's calibrated model (issue 11) reduces to this for rendering: its distortion is
// applied when the render is placed in the photograph.
#include <cstddef>
#include <optional>

#include "rv/core/vec3.hpp"

namespace rv::render {

struct PixelPoint {
  double x = 0, y = 0;
};

class PinholeCamera {
 public:
  // rv::Error for a zero-size image, a field of view outside (0°, 179°), or a view direction
  // parallel to `up`.
  PinholeCamera(const Vec3& position_m, const Vec3& look_at_m, const Vec3& up,
                double horizontal_fov_deg, std::size_t width_px, std::size_t height_px);
  // A camera of given intrinsics (issue 11: a window of the at-range camera on the eye's
  // grid): focal lengths in pixels along x and y, the principal point in this image's pixel
  // coordinates ((0, 0) the top-left corner), looking along `forward` with `up` upwards.
  struct Intrinsics {
    double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
  };
  PinholeCamera(const Vec3& position_m, const Vec3& forward, const Vec3& up,
                const Intrinsics& intrinsics, std::size_t width_px, std::size_t height_px);

  std::size_t width() const noexcept { return width_; }
  std::size_t height() const noexcept { return height_; }
  const Vec3& position_m() const noexcept { return position_; }
  const Vec3& forward() const noexcept { return forward_; }
  double focal_length_px() const noexcept { return focal_px_; }
  const Vec3& right() const noexcept { return right_; }
  const Vec3& down() const noexcept { return down_; }

  // Unit direction of the ray through image point (x, y).
  Vec3 ray_direction(double x, double y) const noexcept;
  // Where a world point lands; empty when it is behind the camera.
  std::optional<PixelPoint> project(const Vec3& point_m) const noexcept;

 private:
  Vec3 position_, forward_, right_, down_;
  void set_axes(const Vec3& forward, const Vec3& up);
  double focal_px_ = 0, focal_y_px_ = 0, cx_px_ = 0, cy_px_ = 0;
  std::size_t width_ = 0, height_ = 0;
};

}  // namespace rv::render
