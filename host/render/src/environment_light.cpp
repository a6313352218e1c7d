#include "rv/render/environment_light.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rv/core/error.hpp"
#include "rv/render/sampling.hpp"

namespace rv::render {
namespace {
constexpr double kPi = std::numbers::pi;

sphere::Direction to_array(const Vec3& v) {
  return {v.x, v.y, v.z};
}

// Index of the interval of a CDF (size n + 1, cdf[0] = 0, cdf[n] = 1) that holds u.
std::size_t find_interval(const double* cdf, std::size_t n, double u) {
  const double* it = std::upper_bound(cdf, cdf + n + 1, u);
  const auto i = static_cast<std::size_t>(it - cdf);
  return std::min(n - 1, i == 0 ? 0 : i - 1);
}
// The interval holding u, starting from the guide's entry for floor(u n) (its interval
// cannot lie before that entry) and walking forwards; the same answer as find_interval.
template <typename Index>
std::size_t guided_interval(const double* cdf, std::size_t n, double u, const Index* guide) {
  const auto k = std::min(n, static_cast<std::size_t>(u * static_cast<double>(n)));
  std::size_t i = guide[k];
  while (i + 1 < n && cdf[i + 1] <= u)
    ++i;
  return i;
}
}  // namespace

double SunDisk::one_minus_cos_radius() const noexcept {
  return one_minus_cos(angular_radius_rad);
}
double SunDisk::solid_angle_sr() const noexcept {
  return 2.0 * kPi * one_minus_cos_radius();
}
bool SunDisk::contains(const Vec3& direction) const noexcept {
  // 1 − cos of the angle to the centre, from the chord length: |d − c|² / 2.
  const Vec3 chord = direction - direction_enu;
  return 0.5 * dot(chord, chord) < one_minus_cos_radius();
}

EnvironmentLight::EnvironmentLight(sphere::LatLongGrid grid, std::size_t bands,
                                   std::vector<float> radiance)
    : grid_(grid), band_count_(bands), radiance_(std::move(radiance)) {
  build_distribution();
}

EnvironmentLight::EnvironmentLight(const image::RadianceImage& map,
                                   const std::vector<std::string>& bands)
    : grid_(map.width(), map.height()), band_count_(bands.size()) {
  if (bands.empty())
    throw Error("environment light: no band requested");
  radiance_.assign(map.pixel_count() * band_count_, 0.0f);
  for (std::size_t b = 0; b < band_count_; ++b) {
    const auto& plane = map.plane(bands[b]);  // rv::Error naming the missing band
    for (std::size_t p = 0; p < map.pixel_count(); ++p) {
      if (map.is_invalid(p) || !std::isfinite(plane[p]))
        continue;
      radiance_[p * band_count_ + b] = std::max(0.0f, plane[p]);
    }
  }
  for (std::size_t p = 0; p < map.pixel_count(); ++p)
    invalid_pixels_ += map.is_invalid(p) ? 1u : 0u;
  build_distribution();
}

EnvironmentLight EnvironmentLight::uniform(std::size_t height,
                                           const std::vector<double>& radiance) {
  const auto grid = sphere::LatLongGrid::with_height(height);
  std::vector<float> values(grid.pixel_count() * radiance.size());
  for (std::size_t p = 0; p < grid.pixel_count(); ++p)
    for (std::size_t b = 0; b < radiance.size(); ++b)
      values[p * radiance.size() + b] = static_cast<float>(radiance[b]);
  return EnvironmentLight(grid, radiance.size(), std::move(values));
}

void EnvironmentLight::build_distribution() {
  const std::size_t w = grid_.width(), h = grid_.height(), n = grid_.pixel_count();
  // Each band normalised by its mean over the sphere, so a band in other units (LWIR) or a
  // dim band weighs as much as the others in choosing where to sample.
  std::vector<double> band_scale(band_count_, 0.0);
  for (std::size_t p = 0; p < n; ++p) {
    const double omega = grid_.solid_angle_sr(p / w);
    for (std::size_t b = 0; b < band_count_; ++b)
      band_scale[b] += static_cast<double>(radiance_[p * band_count_ + b]) * omega;
  }
  for (double& s : band_scale)
    s = s > 0.0 ? 1.0 / s : 0.0;
  pixel_probability_.assign(n, 0.0);
  double total = 0;
  for (std::size_t p = 0; p < n; ++p) {
    double weight = 0;
    for (std::size_t b = 0; b < band_count_; ++b)
      weight += static_cast<double>(radiance_[p * band_count_ + b]) * band_scale[b];
    pixel_probability_[p] = weight * grid_.solid_angle_sr(p / w);
    total += pixel_probability_[p];
  }
  row_cdf_.assign(h + 1, 0.0);
  column_cdf_.assign(h * (w + 1), 0.0);
  if (!(total > 0.0))
    return;  // a black field: sample() returns pdf 0
  for (double& q : pixel_probability_)
    q /= total;
  for (std::size_t y = 0; y < h; ++y) {
    double* column = column_cdf_.data() + y * (w + 1);
    for (std::size_t x = 0; x < w; ++x)
      column[x + 1] = column[x] + pixel_probability_[y * w + x];
    const double row_total = column[w];
    row_cdf_[y + 1] = row_cdf_[y] + row_total;
    for (std::size_t x = 1; x <= w; ++x)
      column[x] = row_total > 0 ? column[x] / row_total : 0.0;
    if (row_total > 0)
      column[w] = 1.0;
  }
  for (std::size_t y = 1; y <= h; ++y)
    row_cdf_[y] /= row_cdf_[h];
  row_cdf_[h] = 1.0;
  build_guides();
}

namespace {
// guide[k] = the interval i of `cdf` (n intervals) holding u = k / m: cdf[i] <= k/m < cdf[i+1].
template <typename Index>
void fill_guide(const double* cdf, std::size_t n, std::size_t m, Index* guide) {
  std::size_t i = 0;
  for (std::size_t k = 0; k <= m; ++k) {
    const double u = static_cast<double>(k) / static_cast<double>(m);
    while (i + 1 < n && cdf[i + 1] <= u)
      ++i;
    guide[k] = static_cast<Index>(i);
  }
}
}  // namespace

void EnvironmentLight::build_guides() {
  const std::size_t w = grid_.width(), h = grid_.height();
  row_guide_.assign(h + 1, 0);
  fill_guide(row_cdf_.data(), h, h, row_guide_.data());
  if (w <= 65535) {
    column_guide_.assign(h * (w + 1), 0);
    for (std::size_t y = 0; y < h; ++y)
      fill_guide(column_cdf_.data() + y * (w + 1), w, w, column_guide_.data() + y * (w + 1));
  }
}

std::size_t EnvironmentLight::pixel_of(const Vec3& direction) const noexcept {
  const auto c = grid_.coordinate_of(to_array(direction));
  const auto x = std::min(grid_.width() - 1, static_cast<std::size_t>(std::max(0.0, c.x)));
  const auto y = std::min(grid_.height() - 1, static_cast<std::size_t>(std::max(0.0, c.y)));
  return y * grid_.width() + x;
}

void EnvironmentLight::radiance(const Vec3& direction, std::span<double> out) const {
  const float* value = pixel_radiance(pixel_of(direction));
  for (std::size_t b = 0; b < band_count_; ++b)
    out[b] = static_cast<double>(value[b]);
}

EnvironmentLight::Sample EnvironmentLight::sample(double u1, double u2) const noexcept {
  if (!(row_cdf_.back() > 0.0) || pixel_probability_.empty())
    return {};
  const std::size_t w = grid_.width(), h = grid_.height();
  const std::size_t y = guided_interval(row_cdf_.data(), h, u1, row_guide_.data());
  const double* column = column_cdf_.data() + y * (w + 1);
  const std::size_t x = column_guide_.empty()
                            ? find_interval(column, w, u2)
                            : guided_interval(column, w, u2, column_guide_.data() + y * (w + 1));
  // Reuse the uniforms' remainders inside the chosen pixel (stratification survives).
  const double row_width = row_cdf_[y + 1] - row_cdf_[y];
  const double v1 = row_width > 0 ? std::clamp((u1 - row_cdf_[y]) / row_width, 0.0, 1.0) : 0.5;
  const double column_width = column[x + 1] - column[x];
  const double v2 = column_width > 0 ? std::clamp((u2 - column[x]) / column_width, 0.0, 1.0) : 0.5;
  const double azimuth = 2.0 * kPi * (static_cast<double>(x) + v2) / static_cast<double>(w);
  const double sin_top = std::sin(grid_.elevation_top_rad(y));
  const double sin_bottom = std::sin(grid_.elevation_bottom_rad(y));
  const double sin_e = sin_top + v1 * (sin_bottom - sin_top);  // uniform in solid angle
  const double cos_e = std::sqrt(std::max(0.0, 1.0 - sin_e * sin_e));
  const std::size_t pixel = y * w + x;
  const double pdf = pixel_probability_[pixel] / grid_.solid_angle_sr(y);
  return {{cos_e * std::sin(azimuth), cos_e * std::cos(azimuth), sin_e}, pdf};
}

double EnvironmentLight::pdf_sr(const Vec3& direction) const noexcept {
  if (pixel_probability_.empty() || !(row_cdf_.back() > 0.0))
    return 0.0;
  const std::size_t pixel = pixel_of(direction);
  return pixel_probability_[pixel] / grid_.solid_angle_sr(pixel / grid_.width());
}

EnvironmentLight EnvironmentLight::coarsened(std::size_t height) const {
  if (height == 0 || grid_.height() % height != 0)
    throw Error("reference quadrature: a map of " + std::to_string(height) +
                " rows does not divide the bundle's " + std::to_string(grid_.height()));
  const std::size_t k = grid_.height() / height;
  const auto coarse = sphere::LatLongGrid::with_height(height);
  std::vector<double> sum(coarse.pixel_count() * band_count_, 0.0);
  for (std::size_t y = 0; y < grid_.height(); ++y) {
    const double omega = grid_.solid_angle_sr(y);
    for (std::size_t x = 0; x < grid_.width(); ++x) {
      const std::size_t c = (y / k) * coarse.width() + x / k;
      for (std::size_t b = 0; b < band_count_; ++b)
        sum[c * band_count_ + b] +=
            omega * static_cast<double>(pixel_radiance(y * grid_.width() + x)[b]);
    }
  }
  std::vector<float> values(sum.size());
  for (std::size_t c = 0; c < coarse.pixel_count(); ++c)
    for (std::size_t b = 0; b < band_count_; ++b)
      values[c * band_count_ + b] =
          static_cast<float>(sum[c * band_count_ + b] / coarse.solid_angle_sr(c / coarse.width()));
  EnvironmentLight result(coarse, band_count_, std::move(values));
  result.invalid_pixels_ = invalid_pixels_;
  return result;
}

image::RadianceImage EnvironmentLight::to_image(const std::vector<image::BandInfo>& bands) const {
  if (bands.size() != band_count_)
    throw Error("environment light: " + std::to_string(band_count_) + " bands, not " +
                std::to_string(bands.size()));
  image::RadianceImage map(grid_.width(), grid_.height(), bands);
  for (std::size_t b = 0; b < band_count_; ++b) {
    auto& plane = map.plane(b);
    for (std::size_t p = 0; p < grid_.pixel_count(); ++p)
      plane[p] = radiance_[p * band_count_ + b];
  }
  return map;
}

SunRemoval remove_sun_disk(image::RadianceImage& map, const std::vector<std::string>& bands,
                           const SunDisk& sun) {
  const sphere::LatLongGrid grid(map.width(), map.height());
  SunRemoval result;
  result.removed_normal_irradiance.assign(bands.size(), 0.0);
  result.disk_normal_irradiance.assign(bands.size(), 0.0);
  for (std::size_t b = 0; b < bands.size(); ++b)
    result.disk_normal_irradiance[b] = sun.radiance.at(b) * sun.solid_angle_sr();
  std::vector<std::vector<float>*> planes;
  for (const auto& name : bands)
    planes.push_back(&map.plane(name));
  // Pixels within the disk radius plus a pixel's diagonal of the centre.
  const double pixel_rad = kPi / static_cast<double>(grid.height());
  const double reach = sun.angular_radius_rad + 1.5 * pixel_rad;
  const double sun_elevation = std::asin(std::clamp(sun.direction_enu.z, -1.0, 1.0));
  // Subsamples per pixel side: enough for cells of at most 1/32 of the disk radius (so the
  // disk's area is found to a fraction of a percent even on a coarse map), at least 16.
  const int kSub = static_cast<int>(std::clamp(
      std::ceil(32.0 * pixel_rad / std::max(sun.angular_radius_rad, 1e-9)), 16.0, 512.0));
  for (std::size_t y = 0; y < grid.height(); ++y) {
    if (grid.elevation_bottom_rad(y) > sun_elevation + reach ||
        grid.elevation_top_rad(y) < sun_elevation - reach)
      continue;
    const double sin_top = std::sin(grid.elevation_top_rad(y));
    const double sin_bottom = std::sin(grid.elevation_bottom_rad(y));
    for (std::size_t x = 0; x < grid.width(); ++x) {
      const auto centre = grid.direction(x, y);
      const Vec3 c{centre[0], centre[1], centre[2]};
      if (std::acos(std::clamp(dot(c, sun.direction_enu), -1.0, 1.0)) > reach + pixel_rad)
        continue;
      int inside = 0;
      for (int i = 0; i < kSub; ++i) {
        const double sin_e = sin_top + (i + 0.5) / kSub * (sin_bottom - sin_top);
        const double cos_e = std::sqrt(std::max(0.0, 1.0 - sin_e * sin_e));
        for (int j = 0; j < kSub; ++j) {
          const double a = 2.0 * kPi * (static_cast<double>(x) + (j + 0.5) / kSub) /
                           static_cast<double>(grid.width());
          if (sun.contains({cos_e * std::sin(a), cos_e * std::cos(a), sin_e}))
            ++inside;
        }
      }
      if (inside == 0)
        continue;
      const double fraction = inside / (double(kSub) * double(kSub));
      const std::size_t p = y * grid.width() + x;
      ++result.pixels_touched;
      bool clamped = false;
      for (std::size_t b = 0; b < bands.size(); ++b) {
        const double before = static_cast<double>((*planes[b])[p]);
        const double after = std::max(0.0, before - fraction * sun.radiance[b]);
        clamped = clamped || before - fraction * sun.radiance[b] < 0.0;
        result.removed_normal_irradiance[b] += (before - after) * grid.solid_angle_sr(y);
        (*planes[b])[p] = static_cast<float>(after);
      }
      result.pixels_clamped += clamped ? 1u : 0u;
    }
  }
  return result;
}

}  // namespace rv::render
