#pragma once
// One frame of a thermal imager turned on a tripod (the LWIR panorama of issue 9): a
// radiometric float image of band radiance, the imager's pinhole geometry and where it
// pointed. Directions are in the world frame ENU (rv/sphere/lat_long_grid.hpp).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "rv/sphere/lat_long_grid.hpp"

namespace rv::lwir {

struct ImagerGeometry {
  std::size_t width_px = 0, height_px = 0;
  double horizontal_fov_deg = 0;  // full angle across the width; square pixels
  // Principal point, pixels; centre of the image when absent.
  std::optional<double> cx_px{}, cy_px{};
};

struct Pointing {
  double azimuth_deg = 0;    // of the optical axis, from true north, clockwise
  double elevation_deg = 0;  // of the optical axis above the horizon
  double roll_deg = 0;       // about the optical axis, clockwise as seen by the imager
};

struct LwirFrame {
  std::string name{};  // for messages and provenance
  ImagerGeometry geometry{};
  Pointing pointing{};
  std::vector<float> radiance{};  // row-major, width × height, band radiance
  double noise_sigma = 0;         // per-pixel standard uncertainty, same unit
};

// A frame's projection: the pixel a world direction lands on, if in front of the imager.
struct FramePixel {
  double u = 0, v = 0;  // continuous pixel coordinates, pixel (i, j) centred at (i + 0.5, j + 0.5)
};
class FrameProjection {
 public:
  // rv::Error naming the frame when the geometry is unusable (zero size, FOV outside
  // (0°, 170°], radiance of the wrong size, non-finite pointing or noise).
  explicit FrameProjection(const LwirFrame& frame);
  std::optional<FramePixel> project(const sphere::Direction& d) const noexcept;

 private:
  sphere::Direction forward_{}, right_{}, up_{};
  double focal_px_ = 0, cx_ = 0, cy_ = 0;
  double width_ = 0, height_ = 0;
};

}  // namespace rv::lwir
