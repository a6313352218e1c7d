#include "rv/composite/terrain_shadow.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <thread>

#include "rv/core/error.hpp"
#include "rv/core/parallel_for.hpp"
#include "rv/render/exact_irradiance.hpp"
#include "rv/render/sampling.hpp"

namespace rv::composite {
namespace {
constexpr double kPi = std::numbers::pi;

// Concentric map of the unit square onto the unit disk (Shirley & Chiu 1997, "A low
// distortion map between disk and square", J. Graphics Tools 2(3)): area-preserving, so a
// stratified grid stays stratified on the disk.
std::pair<double, double> concentric_disk(double u1, double u2) {
  const double a = 2 * u1 - 1, b = 2 * u2 - 1;
  if (a == 0 && b == 0)
    return {0, 0};
  double r, phi;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = kPi / 4 * (b / a);
  } else {
    r = b;
    phi = kPi / 2 - kPi / 4 * (a / b);
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

std::size_t grid_side(std::size_t samples) {
  return std::max<std::size_t>(
      1, static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(samples)))));
}
}  // namespace

TerrainShadow::TerrainShadow(const geometry::RayScene& occluder,
                             const render::EnvironmentLight& sky,
                             const std::optional<render::SunDisk>& sun, std::size_t sky_samples,
                             std::size_t sun_samples)
    : occluder_(&occluder) {
  const std::size_t bands = sky.band_count();
  if (sky_samples == 0 || sun_samples == 0)
    throw Error("terrain shadow: at least one sky and one sun sample");
  // E_sky on the open, level terrain: exact over the map's pixels.
  unshadowed_.assign(bands, 0.0);
  render::ExactIrradiance exact(sky);
  exact.irradiance({0, 0, 1}, unshadowed_);
  sun_.assign(bands, 0.0);
  if (sun && sun->direction_enu.z > 0) {
    if (sun->radiance.size() != bands)
      throw Error("terrain shadow: the sun's bands are not the sky's");
    for (std::size_t b = 0; b < bands; ++b)
      sun_[b] = sun->radiance[b] * sun->solid_angle_sr() * sun->direction_enu.z;
    // Points on the disk: a stratified square mapped concentrically, tilted by the radius.
    const render::Frame frame = render::Frame::around(sun->direction_enu);
    const std::size_t n = grid_side(sun_samples);
    const double tan_r = std::tan(sun->angular_radius_rad);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        const auto [dx, dy] = concentric_disk((static_cast<double>(i) + 0.5) / double(n),
                                              (static_cast<double>(j) + 0.5) / double(n));
        sun_points_.push_back(normalized(frame.to_world({dx * tan_r, dy * tan_r, 1.0})));
      }
  }
  for (std::size_t b = 0; b < bands; ++b)
    unshadowed_[b] += sun_[b];
  // Sky directions: a jittered n × n grid of the map's importance sampling, fixed (seeded).
  const std::size_t n = grid_side(sky_samples);
  const double count = static_cast<double>(n * n);
  std::vector<double> value(bands);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      render::RandomStream random(i * n + j, 0, 0x5ad0u);
      const double u1 = (static_cast<double>(i) + random.uniform()) / double(n);
      const double u2 = (static_cast<double>(j) + random.uniform()) / double(n);
      const render::EnvironmentLight::Sample s = sky.sample(u1, u2);
      if (!(s.pdf_sr > 0) || !(s.direction.z > 0))
        continue;  // the ground half lights nothing here
      sky.radiance(s.direction, value);
      Direction d{s.direction, std::vector<double>(bands)};
      for (std::size_t b = 0; b < bands; ++b)
        d.weight[b] = value[b] * s.direction.z / (s.pdf_sr * count);
      sky_.push_back(std::move(d));
    }
  for (std::size_t b = 0; b < bands; ++b)
    if (!(unshadowed_[b] > 0) || !std::isfinite(unshadowed_[b]))
      throw Error(
          {.field = "band " + std::to_string(b), .expected = "a lit terrain (irradiance > 0)"},
          "terrain shadow: the field lights nothing from above");
}

void TerrainShadow::ratio(const Vec3& p, std::span<double> out, double& sun_visible) const {
  std::vector<double> blocked(out.size(), 0.0);
  constexpr double kFar = 1e7;
  const Vec3 origin = p + Vec3{0, 0, 1e-4};
  for (const Direction& d : sky_)
    if (occluder_->occluded(origin, d.d, 0.0, kFar))
      for (std::size_t b = 0; b < out.size(); ++b)
        blocked[b] += d.weight[b];
  std::size_t visible = 0;
  for (const Vec3& s : sun_points_)
    if (!occluder_->occluded(origin, s, 0.0, kFar))
      ++visible;
  sun_visible = sun_points_.empty() ? 1.0 : double(visible) / double(sun_points_.size());
  for (std::size_t b = 0; b < out.size(); ++b) {
    blocked[b] += sun_[b] * (1.0 - sun_visible);
    out[b] = std::clamp(1.0 - blocked[b] / unshadowed_[b], 0.0, 1.0);
  }
}

std::vector<double> TerrainShadow::sky_estimate_sigma() const {
  std::vector<double> sigma(unshadowed_.size(), 0.0);
  for (std::size_t b = 0; b < sigma.size(); ++b) {
    double sum = 0, sum2 = 0;
    for (const Direction& d : sky_) {
      sum += d.weight[b];
      sum2 += d.weight[b] * d.weight[b];
    }
    const double k = static_cast<double>(std::max<std::size_t>(1, sky_.size()));
    // Var of the mean-form estimate: (Σw² − (Σw)²/K) over a sample of K weights.
    sigma[b] = std::sqrt(std::max(0.0, sum2 - sum * sum / k)) / unshadowed_[b];
  }
  return sigma;
}

ShadowField shadow_field(const TerrainShadow& shadow, const render::PinholeCamera& camera,
                         double terrain_z_m, std::size_t x0, std::size_t y0, std::size_t width,
                         std::size_t height, unsigned threads, std::size_t rows_per_pixel) {
  const std::size_t rays = std::max<std::size_t>(1, rows_per_pixel);
  ShadowField f{.x0 = x0, .y0 = y0, .width = width, .height = height};
  const std::size_t bands = shadow.band_count();
  f.ratio.assign(bands, std::vector<float>(width * height, 1.0f));
  f.sun_visible.assign(width * height, 1.0f);
  const auto work_row = [&](std::size_t y) {
    std::vector<double> r(bands), sum(bands);
    for (std::size_t x = 0; x < width; ++x) {
      std::fill(sum.begin(), sum.end(), 0.0);
      double sun_sum = 0;
      for (std::size_t k = 0; k < rays; ++k) {
        const double sy = static_cast<double>(y0 + y) +
                          (static_cast<double>(k) + 0.5) / static_cast<double>(rays);
        const Vec3 d = camera.ray_direction(static_cast<double>(x0 + x) + 0.5, sy);
        const Vec3 o = camera.position_m();
        double sun_visible = 1;
        if (d.z < 0 && o.z > terrain_z_m) {
          shadow.ratio(o + d * ((terrain_z_m - o.z) / d.z), r, sun_visible);
        } else {
          std::fill(r.begin(), r.end(), 1.0);  // above the horizon: no terrain
        }
        for (std::size_t b = 0; b < bands; ++b)
          sum[b] += r[b];
        sun_sum += sun_visible;
      }
      for (std::size_t b = 0; b < bands; ++b)
        f.ratio[b][y * width + x] = static_cast<float>(sum[b] / double(rays));
      f.sun_visible[y * width + x] = static_cast<float>(sun_sum / double(rays));
    }
  };
  parallel_for(height, threads, work_row);  // 0: the CPUs the job was given
  f.minimum.assign(bands, 1.0);
  f.umbra_mean.assign(bands, 0.0);
  for (std::size_t i = 0; i < width * height; ++i) {
    const bool umbra = f.sun_visible[i] == 0.0f;
    if (umbra)
      ++f.umbra_points;
    for (std::size_t b = 0; b < bands; ++b) {
      f.minimum[b] = std::min(f.minimum[b], double(f.ratio[b][i]));
      if (umbra)
        f.umbra_mean[b] += double(f.ratio[b][i]);
    }
  }
  for (auto& m : f.umbra_mean)
    m = f.umbra_points > 0 ? m / double(f.umbra_points) : 1.0;
  return f;
}

}  // namespace rv::composite
