#include "rv/render/projected_solid_angle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rv/brdf/quadrature.hpp"

namespace rv::render {
namespace {
constexpr double kPi = std::numbers::pi;

Vec3 direction(double elevation_rad, double azimuth_rad) {
  // The map's convention (docs/formats/sphere-map.md): azimuth clockwise from north.
  const double c = std::cos(elevation_rad);
  return {c * std::sin(azimuth_rad), c * std::cos(azimuth_rad), std::sin(elevation_rad)};
}

// Antiderivative of P sin a + Q cos a + C.
double antiderivative(double p, double q, double c, double a) {
  return -p * std::cos(a) + q * std::sin(a) + c * a;
}
}  // namespace

double positive_sinusoid_integral(double p, double q, double c, double a0, double a1) noexcept {
  const double r = std::hypot(p, q);
  const auto whole = [&](double lo, double hi) {
    return antiderivative(p, q, c, hi) - antiderivative(p, q, c, lo);
  };
  if (r <= 1e-300 || c >= r)
    return c >= 0.0 ? whole(a0, a1) : 0.0;
  if (c <= -r)
    return 0.0;
  // P sin a + Q cos a = r sin(a + ψ); positive part where sin(a + ψ) > −c / r, i.e.
  // a + ψ in (s, π − s) (mod 2π) with s = asin(−c / r).
  const double psi = std::atan2(q, p);
  const double s = std::asin(std::clamp(-c / r, -1.0, 1.0));
  const double start = s - psi;
  const double length = kPi - 2.0 * s;
  double total = 0.0;
  // The positive interval repeats every 2π; collect its copies that overlap [a0, a1].
  const double k0 = std::floor((a0 - start - length) / (2.0 * kPi));
  for (double k = k0; k <= k0 + 3.0; k += 1.0) {
    const double lo = std::max(a0, start + 2.0 * kPi * k);
    const double hi = std::min(a1, start + 2.0 * kPi * k + length);
    if (hi > lo)
      total += whole(lo, hi);
  }
  return std::max(0.0, total);
}

ProjectedSolidAngles::ProjectedSolidAngles(const sphere::LatLongGrid& grid) : grid_(grid) {
  const std::size_t w = grid.width(), h = grid.height();
  centres_.resize(grid.pixel_count());
  sin_circumradius_.resize(h);
  cos2_integral_.resize(h);
  half_sin2_step_.resize(h);
  const double pixel_azimuth = 2.0 * kPi / static_cast<double>(w);
  for (std::size_t y = 0; y < h; ++y) {
    const double top = grid.elevation_top_rad(y), bottom = grid.elevation_bottom_rad(y);
    const double mid = std::asin(0.5 * (std::sin(top) + std::sin(bottom)));
    // ∫ cos² e de = e/2 + sin(2e)/4.
    cos2_integral_[y] = (top - bottom) / 2.0 + (std::sin(2.0 * top) - std::sin(2.0 * bottom)) / 4.0;
    half_sin2_step_[y] =
        0.5 * (std::sin(top) * std::sin(top) - std::sin(bottom) * std::sin(bottom));
    const Vec3 c = direction(mid, 0.5 * pixel_azimuth);
    double radius = 0.0;
    for (const double e : {top, bottom})
      for (const double a : {0.0, pixel_azimuth, 0.5 * pixel_azimuth})
        radius = std::max(radius, std::acos(std::clamp(dot(c, direction(e, a)), -1.0, 1.0)));
    // Rows touching a pole: the pixel is a triangle whose far corners lie on the pole.
    sin_circumradius_[y] = std::sin(std::min(radius * 1.0001 + 1e-12, kPi / 2));
    for (std::size_t x = 0; x < w; ++x)
      centres_[y * w + x] = direction(mid, (static_cast<double>(x) + 0.5) * pixel_azimuth);
  }
}

bool ProjectedSolidAngles::straddles(std::size_t pixel, const Vec3& n) const noexcept {
  // The horizon is the great circle n·d = 0; the angular distance of the centre from it is
  // |asin(n·c)|. A pixel lies within its circumradius of its centre.
  // |asin(n·c)| <= r  ⇔  |n·c| <= sin r (r <= π/2).
  return std::abs(dot(n, centres_[pixel])) <= sin_circumradius_[pixel / grid_.width()];
}

double ProjectedSolidAngles::closed_form(std::size_t x, std::size_t y,
                                         const Vec3& n) const noexcept {
  // ∫∫ (n·d) cos e de da with d = (cos e sin a, cos e cos a, sin e):
  //   n_x ∫cos²e de (cos a0 − cos a1) + n_y ∫cos²e de (sin a1 − sin a0) + n_z (Δ sin²e / 2) Δa.
  const double w = static_cast<double>(grid_.width());
  const double a0 = 2.0 * kPi * static_cast<double>(x) / w,
               a1 = 2.0 * kPi * static_cast<double>(x + 1) / w;
  return n.x * cos2_integral_[y] * (std::cos(a0) - std::cos(a1)) +
         n.y * cos2_integral_[y] * (std::sin(a1) - std::sin(a0)) +
         n.z * half_sin2_step_[y] * (a1 - a0);
}

Vec3 ProjectedSolidAngles::linear_terms(std::size_t x, std::size_t y) const noexcept {
  const double w = static_cast<double>(grid_.width());
  const double a0 = 2.0 * kPi * static_cast<double>(x) / w,
               a1 = 2.0 * kPi * static_cast<double>(x + 1) / w;
  return {cos2_integral_[y] * (std::cos(a0) - std::cos(a1)),
          cos2_integral_[y] * (std::sin(a1) - std::sin(a0)), half_sin2_step_[y] * (a1 - a0)};
}

double ProjectedSolidAngles::clipped(std::size_t x, std::size_t y, const Vec3& n) const {
  const double w = static_cast<double>(grid_.width());
  const double a0 = 2.0 * kPi * static_cast<double>(x) / w,
               a1 = 2.0 * kPi * static_cast<double>(x + 1) / w;
  const auto row = [&](double e) {
    const double c = std::cos(e);
    return c * positive_sinusoid_integral(n.x * c, n.y * c, n.z * std::sin(e), a0, a1);
  };
  brdf::AdaptiveOptions options;
  options.absolute_tolerance = 1e-15;
  options.relative_tolerance = 1e-12;
  return brdf::integrate_adaptive(row, grid_.elevation_bottom_rad(y), grid_.elevation_top_rad(y),
                                  options);
}

double ProjectedSolidAngles::of_pixel_fixed_rule(std::size_t x, std::size_t y,
                                                 const Vec3& n) const {
  const std::size_t pixel = y * grid_.width() + x;
  if (!straddles(pixel, n))
    return dot(n, centres_[pixel]) > 0.0 ? std::max(0.0, closed_form(x, y, n)) : 0.0;
  // 8-point Gauss–Legendre nodes and weights on [−1, 1] (Abramowitz & Stegun, Table 25.4).
  static constexpr double kNodes[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                       0.9602898564975363};
  static constexpr double kWeights[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                         0.1012285362903763};
  const double w = static_cast<double>(grid_.width());
  const double a0 = 2.0 * kPi * static_cast<double>(x) / w,
               a1 = 2.0 * kPi * static_cast<double>(x + 1) / w;
  const double lo = grid_.elevation_bottom_rad(y), hi = grid_.elevation_top_rad(y);
  const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  double total = 0.0;
  for (int i = 0; i < 4; ++i)
    for (const double sign : {-1.0, 1.0}) {
      const double e = mid + sign * half * kNodes[i];
      const double c = std::cos(e);
      total +=
          kWeights[i] * c * positive_sinusoid_integral(n.x * c, n.y * c, n.z * std::sin(e), a0, a1);
    }
  return std::max(0.0, total * half);
}

double ProjectedSolidAngles::of_pixel(std::size_t x, std::size_t y, const Vec3& n) const {
  const std::size_t pixel = y * grid_.width() + x;
  if (straddles(pixel, n))
    return clipped(x, y, n);
  return dot(n, centres_[pixel]) > 0.0 ? std::max(0.0, closed_form(x, y, n)) : 0.0;
}

}  // namespace rv::render
