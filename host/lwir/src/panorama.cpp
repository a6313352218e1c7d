#include "rv/lwir/panorama.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rv/core/error.hpp"
#include "rv/sphere/sphere_map.hpp"

namespace rv::lwir {
namespace {

constexpr double kPi = std::numbers::pi;

double bilinear(const LwirFrame& f, const FramePixel& p) {
  const auto w = f.geometry.width_px, h = f.geometry.height_px;
  const double x = std::clamp(p.u - 0.5, 0.0, static_cast<double>(w - 1));
  const double y = std::clamp(p.v - 0.5, 0.0, static_cast<double>(h - 1));
  const auto x0 = static_cast<std::size_t>(x), y0 = static_cast<std::size_t>(y);
  const std::size_t x1 = std::min(x0 + 1, w - 1), y1 = std::min(y0 + 1, h - 1);
  const double fx = x - static_cast<double>(x0), fy = y - static_cast<double>(y0);
  const auto at = [&](std::size_t i, std::size_t j) {
    return static_cast<double>(f.radiance[j * w + i]);
  };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x1, y0)) +
         fy * ((1 - fx) * at(x0, y1) + fx * at(x1, y1));
}

// 1 inside, ramping linearly to 0 over `fraction` of the half-size at each edge.
double feather(const LwirFrame& f, const FramePixel& p, double fraction) {
  const double w = static_cast<double>(f.geometry.width_px),
               h = static_cast<double>(f.geometry.height_px);
  const double rx = std::min(p.u, w - p.u) / (fraction * 0.5 * w);
  const double ry = std::min(p.v, h - p.v) / (fraction * 0.5 * h);
  return std::clamp(rx, 0.0, 1.0) * std::clamp(ry, 0.0, 1.0);
}

}  // namespace

PanoramaResult stitch_panorama(const std::vector<LwirFrame>& frames, const PanoramaOptions& o) {
  if (frames.empty())
    throw Error({.field = "frames", .expected = "at least one LWIR frame"}, "nothing to stitch");
  if (o.supersampling == 0 || o.supersampling > 16 ||
      !(o.feather_fraction > 0 && o.feather_fraction <= 1))
    throw Error(
        {.field = "options", .expected = "supersampling in [1, 16], feather fraction in (0, 1]"},
        "bad panorama options");
  std::vector<FrameProjection> projections;
  for (const auto& f : frames)
    projections.emplace_back(f);
  const sphere::LatLongGrid grid = sphere::LatLongGrid::with_height(o.height);
  PanoramaResult out;
  out.map = sphere::make_sphere_map(grid, {o.band});
  auto& value = out.map.plane(0);
  auto& sigma = out.map.extra_plane(std::string(sphere::kUncertaintyPrefix) + o.band.name);
  const std::size_t s = o.supersampling;
  std::vector<double> v(frames.size()), w(frames.size());
  for (std::size_t y = 0; y < grid.height(); ++y) {
    const double z_top = std::sin(grid.elevation_top_rad(y)),
                 z_bottom = std::sin(grid.elevation_bottom_rad(y));
    for (std::size_t x = 0; x < grid.width(); ++x) {
      double sum_w = 0, sum_wv = 0, sum_w2n2 = 0, sum_wv2 = 0;
      for (std::size_t j = 0; j < s; ++j)
        for (std::size_t i = 0; i < s; ++i) {
          // Equal-area sample: uniform in azimuth and in sin(elevation) over the pixel.
          const double az =
              2 * kPi *
              (static_cast<double>(x) + (static_cast<double>(i) + 0.5) / static_cast<double>(s)) /
              static_cast<double>(grid.width());
          const double z =
              z_top + (z_bottom - z_top) * (static_cast<double>(j) + 0.5) / static_cast<double>(s);
          const double c = std::sqrt(std::max(0.0, 1 - z * z));
          const sphere::Direction d = {c * std::sin(az), c * std::cos(az), z};
          for (std::size_t k = 0; k < frames.size(); ++k) {
            const auto p = projections[k].project(d);
            if (!p)
              continue;
            const double wk = feather(frames[k], *p, o.feather_fraction);
            if (wk <= 0)
              continue;
            const double vk = bilinear(frames[k], *p);
            sum_w += wk;
            sum_wv += wk * vk;
            sum_wv2 += wk * vk * vk;
            sum_w2n2 += wk * wk * frames[k].noise_sigma * frames[k].noise_sigma;
          }
        }
      if (sum_w <= 0)
        continue;
      const std::size_t idx = out.map.index(x, y);
      const double mean = sum_wv / sum_w;
      // Noise through the weights (samples of one frame are correlated: its noise does not
      // average down over the s² samples, so no 1/s² here), plus the spread between frames.
      const double spread2 = std::max(0.0, sum_wv2 / sum_w - mean * mean);
      const double noise2 = sum_w2n2 / (sum_w * sum_w) * static_cast<double>(s * s);
      value[idx] = static_cast<float>(mean);
      sigma[idx] = static_cast<float>(std::sqrt(noise2 + spread2));
      out.max_overlap_disagreement = std::max(out.max_overlap_disagreement, std::sqrt(spread2));
      sphere::set_pixel(out.map, idx, sphere::Provenance::measured);
      ++out.measured_pixels;
    }
  }
  if (o.fill_zenith) {
    std::vector<ClearSkySample> sky;
    for (std::size_t y = 0; y < grid.height(); ++y) {
      if (grid.elevation_bottom_rad(y) < 0)
        continue;
      for (std::size_t x = 0; x < grid.width(); ++x) {
        const std::size_t idx = out.map.index(x, y);
        if (sphere::provenance_at(out.map, idx) == sphere::Provenance::measured)
          sky.push_back({0.5 * kPi - grid.elevation_rad(y), static_cast<double>(value[idx]),
                         grid.solid_angle_sr(y)});
      }
    }
    const ClearSkyFit fit = fit_clear_sky(sky);
    for (std::size_t y = 0; y < grid.height(); ++y) {
      if (grid.elevation_rad(y) <= 0)
        continue;
      for (std::size_t x = 0; x < grid.width(); ++x) {
        const std::size_t idx = out.map.index(x, y);
        if (sphere::provenance_at(out.map, idx) != sphere::Provenance::invalid)
          continue;
        value[idx] = static_cast<float>(fit.radiance_at(0.5 * kPi - grid.elevation_rad(y)));
        sigma[idx] = static_cast<float>(fit.rms_residual);
        sphere::set_pixel(out.map, idx, sphere::Provenance::filled);
        ++out.filled_pixels;
      }
    }
    out.clear_sky = fit;
  }
  out.invalid_pixels = grid.pixel_count() - out.measured_pixels - out.filled_pixels;
  out.map.metadata()["lwir_panorama"] = {
      {"frames", frames.size()},
      {"supersampling", s},
      {"feather_fraction", o.feather_fraction},
      {"zenith_fill", o.fill_zenith ? "clear-sky angular model" : "none"}};
  if (out.clear_sky)
    out.map.metadata()["lwir_panorama"]["clear_sky"] = {
        {"l0", out.clear_sky->l0},
        {"l0_sigma", out.clear_sky->l0_sigma},
        {"zenith_emissivity", out.clear_sky->zenith_emissivity},
        {"zenith_emissivity_sigma", out.clear_sky->zenith_emissivity_sigma},
        {"rms_residual", out.clear_sky->rms_residual},
        {"samples", out.clear_sky->samples}};
  return out;
}

}  // namespace rv::lwir
