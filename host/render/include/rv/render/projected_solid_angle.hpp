#pragma once
// The projected solid angle of one latitude–longitude pixel on a facet,
//   Π = ∫_pixel max(0, n·d) dΩ,
// exactly: the reference quadrature's weights (the seed's equation 2 with pixel-constant
// radiance is Σ f_r L Π). For a pixel wholly above the facet's horizon the integral has a
// closed form; for a pixel the horizon cuts, the azimuth integral at fixed elevation is
// still closed-form (the positive part of a sinusoid) and the elevation integral is done by
// adaptive Gauss–Kronrod to 1e-13.
#include <cstddef>
#include <vector>

#include "rv/core/vec3.hpp"
#include "rv/sphere/lat_long_grid.hpp"

namespace rv::render {

class ProjectedSolidAngles {
 public:
  explicit ProjectedSolidAngles(const sphere::LatLongGrid& grid);

  const sphere::LatLongGrid& grid() const noexcept { return grid_; }
  // Π of pixel (x, y) for a unit normal n in the map's frame (ENU).
  double of_pixel(std::size_t x, std::size_t y, const Vec3& n) const;
  // The same with an 8-point Gauss–Legendre rule in elevation for a pixel the horizon cuts
  // instead of the adaptive rule: the integrand is smooth but for jumps in its derivatives
  // where the horizon enters or leaves the pixel, so the error falls fast with the pixel's
  // size (~1e-5 of a 2.8° pixel's Π); many times faster; for sums over whole maps.
  double of_pixel_fixed_rule(std::size_t x, std::size_t y, const Vec3& n) const;
  // Unit direction of the pixel centre (the midpoint in azimuth and in sin(elevation)).
  const Vec3& centre(std::size_t pixel) const noexcept { return centres_[pixel]; }
  // True when the facet's horizon may cross the pixel (it is then integrated numerically).
  bool straddles(std::size_t pixel, const Vec3& n) const noexcept;
  // The pixel's unclipped integral ∫∫ d cos e de da as a vector: Π = n · terms for a pixel
  // wholly above the horizon (so sums of terms over many pixels give their Π at once).
  Vec3 linear_terms(std::size_t x, std::size_t y) const noexcept;

 private:
  double closed_form(std::size_t x, std::size_t y, const Vec3& n) const noexcept;
  double clipped(std::size_t x, std::size_t y, const Vec3& n) const;

  sphere::LatLongGrid grid_;
  std::vector<Vec3> centres_;
  // Per row: the sine of the largest angle from a pixel's centre to its corners (slightly
  // enlarged), so the straddle test needs no asin.
  std::vector<double> sin_circumradius_;
  std::vector<double> cos2_integral_;   // per row: ∫ cos² e de over the row
  std::vector<double> half_sin2_step_;  // per row: (sin² e_top − sin² e_bottom) / 2
};

// ∫_{a0}^{a1} max(0, P sin a + Q cos a + C) da, exactly (a1 − a0 ≤ 2π).
double positive_sinusoid_integral(double p, double q, double c, double a0, double a1) noexcept;

}  // namespace rv::render
