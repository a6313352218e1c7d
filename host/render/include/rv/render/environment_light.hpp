#pragma once
// The measured radiance field as a light: the bundle's sphere map (sky.exr) with the sun disk
// taken out of it and handed to a separate analytic emitter (issue 10). Radiance is constant
// over each map pixel, as the map means it (docs/formats/sphere-map.md), so quadratures over
// the map are exact for it. Sampling picks a pixel in proportion to its band-normalised
// radiance times its solid angle and a direction uniformly in solid angle inside it.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rv/core/vec3.hpp"
#include "rv/image/radiance_image.hpp"
#include "rv/sphere/lat_long_grid.hpp"

namespace rv::render {

// The sun as a uniform disk of the bundle's mean disk radiance per band.
struct SunDisk {
  Vec3 direction_enu{0, 0, 1};
  double angular_radius_rad = 0;
  std::vector<double> radiance{};  // per band, the disk's mean band-averaged spectral radiance

  double one_minus_cos_radius() const noexcept;  // 1 − cos r, exact for tiny r
  double solid_angle_sr() const noexcept;        // 2π (1 − cos r)
  bool contains(const Vec3& direction) const noexcept;
};

class EnvironmentLight {
 public:
  // `map` must hold every name in `bands`; its invalid pixels count as zero radiance (the
  // number is kept, and the render plan reports it).
  EnvironmentLight(const image::RadianceImage& map, const std::vector<std::string>& bands);
  // A uniform field of the given radiance per band (the furnace), on a grid of `height` rows.
  static EnvironmentLight uniform(std::size_t height, const std::vector<double>& radiance);

  std::size_t band_count() const noexcept { return band_count_; }
  const sphere::LatLongGrid& grid() const noexcept { return grid_; }
  std::size_t invalid_pixels() const noexcept { return invalid_pixels_; }

  // Radiance of the pixel a direction falls in, per band (out.size() == band_count()).
  void radiance(const Vec3& direction, std::span<double> out) const;
  const float* pixel_radiance(std::size_t pixel) const noexcept {
    return radiance_.data() + pixel * band_count_;
  }
  std::size_t pixel_of(const Vec3& direction) const noexcept;

  struct Sample {
    Vec3 direction{};
    double pdf_sr = 0;  // 0 when the field is black everywhere
  };
  Sample sample(double u1, double u2) const noexcept;
  double pdf_sr(const Vec3& direction) const noexcept;

  // The same field on a coarser grid (height must divide this grid's), each coarse pixel the
  // solid-angle-weighted mean of the fine pixels it holds: the reference quadrature's map.
  EnvironmentLight coarsened(std::size_t height) const;
  // The field as a plain map (one plane per band, no provenance): what a render used, for
  // other renderers (the Blender benchmark) and for inspection.
  image::RadianceImage to_image(const std::vector<image::BandInfo>& bands) const;

 private:
  EnvironmentLight(sphere::LatLongGrid grid, std::size_t bands, std::vector<float> radiance);
  void build_distribution();
  void build_guides();

  sphere::LatLongGrid grid_;
  std::size_t band_count_ = 0;
  std::vector<float> radiance_;     // pixel-major: radiance_[pixel * bands + band]
  std::vector<double> row_cdf_;     // H + 1 entries
  std::vector<double> column_cdf_;  // H (W + 1) entries
  std::vector<double> pixel_probability_;
  // Guide tables (Chen & Asau 1974, "On generating random variates from an empirical
  // distribution", AIIE Trans. 6(2)): the first row (column) whose CDF interval holds
  // u ≥ k / n, so a sample starts its search next to its answer instead of bisecting.
  std::vector<std::uint32_t> row_guide_;     // H + 1 entries
  std::vector<std::uint16_t> column_guide_;  // H × (W + 1) entries
  std::size_t invalid_pixels_ = 0;
};

// What taking the sun out of a map did, per band: the irradiance (at normal incidence,
// ∫ L dΩ) removed from the pixels under the disk, and the disk's own L_sun Ω_sun.
struct SunRemoval {
  std::vector<double> removed_normal_irradiance{};
  std::vector<double> disk_normal_irradiance{};
  std::size_t pixels_touched = 0;
  std::size_t pixels_clamped = 0;  // where the disk's share exceeded the pixel (set to 0)
};

// Subtracts, from each map pixel the disk overlaps, the disk radiance times the fraction of
// the pixel it covers (k × k equal-area subsamples, k from 16 up to 512 so that a cell is at
// most 1/32 of the disk's radius), clamping at zero, so the map keeps
// the sky around the sun (the aureole) and the disk is rendered analytically instead.
SunRemoval remove_sun_disk(image::RadianceImage& map, const std::vector<std::string>& bands,
                           const SunDisk& sun);

}  // namespace rv::render
