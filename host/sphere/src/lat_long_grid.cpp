#include "rv/sphere/lat_long_grid.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "rv/core/error.hpp"

namespace rv::sphere {

namespace {
constexpr double kPi = std::numbers::pi;
}

LatLongGrid::LatLongGrid(std::size_t width, std::size_t height) : width_(width), height_(height) {
  if (height < 2 || width != 2 * height || height > (std::size_t{1} << 20))
    throw Error({.field = "width x height",
                 .expected = "width = 2 x height, height in [2, 2^20]",
                 .got = std::to_string(width) + " x " + std::to_string(height)},
                "bad latitude-longitude grid");
}

double LatLongGrid::azimuth_rad(std::size_t x) const noexcept {
  return 2.0 * kPi * (static_cast<double>(x) + 0.5) / static_cast<double>(width_);
}
double LatLongGrid::elevation_rad(std::size_t y) const noexcept {
  return 0.5 * kPi - kPi * (static_cast<double>(y) + 0.5) / static_cast<double>(height_);
}
double LatLongGrid::elevation_top_rad(std::size_t y) const noexcept {
  return 0.5 * kPi - kPi * static_cast<double>(y) / static_cast<double>(height_);
}
double LatLongGrid::elevation_bottom_rad(std::size_t y) const noexcept {
  return 0.5 * kPi - kPi * static_cast<double>(y + 1) / static_cast<double>(height_);
}

Direction LatLongGrid::direction(std::size_t x, std::size_t y) const noexcept {
  const double a = azimuth_rad(x), e = elevation_rad(y);
  return {std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e)};
}

PixelCoordinate LatLongGrid::coordinate_of(const Direction& d) const noexcept {
  const double horizontal = std::hypot(d[0], d[1]);
  const double norm = std::hypot(horizontal, d[2]);
  if (!(norm > 0.0))
    return {};
  double a = std::atan2(d[0], d[1]);  // from north towards east
  if (a < 0.0)
    a += 2.0 * kPi;
  const double e = std::atan2(d[2], horizontal);
  double x = a / (2.0 * kPi) * static_cast<double>(width_);
  if (x >= static_cast<double>(width_))
    x = 0.0;  // a = 2π after rounding
  const double y = (0.5 * kPi - e) / kPi * static_cast<double>(height_);
  return {x, y};
}

// sin a − sin b = 2 cos((a + b)/2) sin((a − b)/2): no cancellation for thin rows near the
// poles, where sin e_top ≈ sin e_bottom ≈ ±1.
double LatLongGrid::solid_angle_sr(std::size_t y) const noexcept {
  const double top = elevation_top_rad(y), bottom = elevation_bottom_rad(y);
  return 2.0 * kPi / static_cast<double>(width_) * 2.0 * std::cos(0.5 * (top + bottom)) *
         std::sin(0.5 * (top - bottom));
}

double LatLongGrid::horizontal_projected_solid_angle_sr(std::size_t y) const noexcept {
  const double top = elevation_top_rad(y);
  if (top <= 0.0)
    return 0.0;
  const double bottom = std::max(0.0, elevation_bottom_rad(y));
  // sin² a − sin² b = sin(a + b) sin(a − b)
  return kPi / static_cast<double>(width_) * std::sin(top + bottom) * std::sin(top - bottom);
}

}  // namespace rv::sphere
