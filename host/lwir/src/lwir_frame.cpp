#include "rv/lwir/lwir_frame.hpp"

#include <cmath>
#include <numbers>

#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"

namespace rv::lwir {
namespace {

double dot(const sphere::Direction& a, const sphere::Direction& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

}  // namespace

FrameProjection::FrameProjection(const LwirFrame& f) {
  const auto& g = f.geometry;
  const auto bad = [&](const char* field, const std::string& expected) {
    throw Error({.file = f.name, .field = field, .expected = expected}, "unusable LWIR frame");
  };
  if (g.width_px == 0 || g.height_px == 0)
    bad("width_px x height_px", "> 0 each");
  if (!(g.horizontal_fov_deg > 0.0 && g.horizontal_fov_deg <= 170.0))
    bad("horizontal_fov_deg", "in (0, 170]");
  if (f.radiance.size() != g.width_px * g.height_px)
    bad("radiance", "width_px x height_px values");
  const Pointing& p = f.pointing;
  if (!std::isfinite(p.azimuth_deg) || !std::isfinite(p.elevation_deg) ||
      !std::isfinite(p.roll_deg) || std::abs(p.elevation_deg) > 90.0)
    bad("pointing", "finite azimuth and roll, elevation in [-90, 90] deg");
  if (!std::isfinite(f.noise_sigma) || f.noise_sigma < 0.0)
    bad("noise_sigma", "finite, >= 0");
  width_ = static_cast<double>(g.width_px);
  height_ = static_cast<double>(g.height_px);
  cx_ = g.cx_px.value_or(0.5 * width_);
  cy_ = g.cy_px.value_or(0.5 * height_);
  focal_px_ = 0.5 * width_ / std::tan(0.5 * g.horizontal_fov_deg * kRadiansPerDegree);
  const double a = p.azimuth_deg * kRadiansPerDegree, e = p.elevation_deg * kRadiansPerDegree,
               r = p.roll_deg * kRadiansPerDegree;
  forward_ = {std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e)};
  // Unrolled: right is horizontal (defined by the azimuth even when looking straight up) and
  // up = right × forward, so that right × up = −forward (x right, y up, z backwards).
  const sphere::Direction right0 = {std::cos(a), -std::sin(a), 0.0};
  const sphere::Direction up0 = {right0[1] * forward_[2] - right0[2] * forward_[1],
                                 right0[2] * forward_[0] - right0[0] * forward_[2],
                                 right0[0] * forward_[1] - right0[1] * forward_[0]};
  // Roll clockwise as the imager sees it: the image turns clockwise, its axes anticlockwise.
  for (int k = 0; k < 3; ++k) {
    const auto i = static_cast<std::size_t>(k);
    right_[i] = std::cos(r) * right0[i] - std::sin(r) * up0[i];
    up_[i] = std::sin(r) * right0[i] + std::cos(r) * up0[i];
  }
}

std::optional<FramePixel> FrameProjection::project(const sphere::Direction& d) const noexcept {
  const double z = dot(d, forward_);
  if (!(z > 1e-9))
    return std::nullopt;
  const double u = cx_ + focal_px_ * dot(d, right_) / z;
  const double v = cy_ - focal_px_ * dot(d, up_) / z;
  if (!(u >= 0.0 && u < width_ && v >= 0.0 && v < height_))
    return std::nullopt;
  return FramePixel{u, v};
}

}  // namespace rv::lwir
