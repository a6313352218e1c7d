#pragma once
// The full sphere of directions around the rig as a latitude–longitude grid in the world
// frame (DESIGN.md, "Formats": sky.exr). Conventions (docs/formats/sphere-map.md):
//   - world frame ENU: x east, y north, z up;
//   - column x: azimuth from true north, clockwise seen from above (east = 90°), pixel x
//     spans [360° x / W, 360° (x + 1) / W);
//   - row y: elevation from +90° (zenith, top edge of row 0) to −90° (nadir, bottom edge of
//     the last row), pixel y spans [90° − 180° (y + 1) / H, 90° − 180° y / H];
//   - W = 2 H, so pixels are square in angle at the horizon.
// Solid angles and cosine-weighted integrals over a pixel are exact (closed forms below),
// so sums over the grid are exact for radiance that is constant over each pixel.
#include <array>
#include <cstddef>

namespace rv::sphere {

using Direction = std::array<double, 3>;  // unit vector, ENU

struct PixelCoordinate {
  double x = 0;  // continuous column, [0, W): pixel x covers [x, x + 1)
  double y = 0;  // continuous row, [0, H]
};

class LatLongGrid {
 public:
  // rv::Error unless height >= 2 and width == 2 * height (and the pixel count fits).
  LatLongGrid(std::size_t width, std::size_t height);
  static LatLongGrid with_height(std::size_t height) { return {2 * height, height}; }

  std::size_t width() const noexcept { return width_; }
  std::size_t height() const noexcept { return height_; }
  std::size_t pixel_count() const noexcept { return width_ * height_; }

  // Azimuth and elevation of a pixel's centre, radians.
  double azimuth_rad(std::size_t x) const noexcept;
  double elevation_rad(std::size_t y) const noexcept;
  // Elevations of row y's top and bottom edges, radians.
  double elevation_top_rad(std::size_t y) const noexcept;
  double elevation_bottom_rad(std::size_t y) const noexcept;

  Direction direction(std::size_t x, std::size_t y) const noexcept;  // of the pixel centre
  // Where a direction falls (need not be normalised; the zero vector gives (0, 0)).
  PixelCoordinate coordinate_of(const Direction& d) const noexcept;

  // Exact solid angle of any pixel of row y: (2π / W) (sin e_top − sin e_bottom), sr.
  double solid_angle_sr(std::size_t y) const noexcept;
  // Exact ∫ sin(e) dΩ over a pixel of row y (the cosine of the zenith angle, for the
  // irradiance on a horizontal plane), for rows above the horizon; rows that straddle it
  // count only their part above: (π / W) (sin² e_top − sin² max(e_bottom, 0)).
  double horizontal_projected_solid_angle_sr(std::size_t y) const noexcept;

 private:
  std::size_t width_, height_;
};

}  // namespace rv::sphere
