#include "rv/sim/scene_render.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <span>
#include <thread>

#include "rv/core/error.hpp"
#include "rv/core/parallel_for.hpp"
#include "rv/sim/aluminium_reflectance.hpp"
#include "rv/sim/cfa_layout.hpp"
#include "rv/sim/channel_conversion.hpp"
#include "rv/sim/pixel_sampling.hpp"

namespace rv::sim {
namespace {

constexpr std::size_t kMaxComponents = 64;

// Fresnel reflectance reaches 1 at grazing incidence and can exceed it by rounding there.
spectral::Spectrum clamped_to_unit(const spectral::Spectrum& s) {
  std::vector<double> values = s.values();
  for (double& v : values)
    v = std::clamp(v, 0.0, 1.0);
  return spectral::Spectrum(s.name(), s.wavelengths_nm(), std::move(values), s.unit(), s.source());
}

// Conversions K_ci(θ) at equally spaced incidence angles θ_j in [0, π/2].
class IncidenceConversionTable {
 public:
  template <class Field>
  IncidenceConversionTable(const SensorParams& sensor, const Field& world, std::size_t count,
                           const spectral::Spectrum* fixed_transmittance) {
    if (count < 2)
      throw Error({.field = "incidence_table_size", .expected = "at least 2"}, "");
    step_rad_ = (std::numbers::pi / 2.0) / static_cast<double>(count - 1);
    components_ = world.component_count();
    const auto& grid = world.wavelengths_nm();
    for (std::size_t j = 0; j < (fixed_transmittance != nullptr ? 1 : count); ++j) {
      const spectral::Spectrum transmittance =
          fixed_transmittance != nullptr
              ? *fixed_transmittance
              : clamped_to_unit(aluminium_reflectance_spectrum(static_cast<double>(j) * step_rad_,
                                                               grid.front(), grid.back(), 5.0));
      const ChannelConversion conversion =
          make_channel_conversion(sensor, world.component_spectra(), transmittance);
      for (int c = 0; c < kChannelCount; ++c) {
        for (std::size_t i = 0; i < components_; ++i) {
          k_.push_back(conversion.k_e_per_s(c, i));
        }
      }
    }
    angle_count_ = fixed_transmittance != nullptr ? 1 : count;
  }

  // Σ_i w_i K_ci(θ), linear in θ between table angles.
  double electrons_per_s(int channel, std::span<const float> weights, double incidence_rad) const {
    if (angle_count_ == 1)
      return dot(0, channel, weights);
    const double position =
        std::clamp(incidence_rad / step_rad_, 0.0, static_cast<double>(angle_count_ - 1));
    const auto j = std::min(static_cast<std::size_t>(position), angle_count_ - 2);
    const double t = position - static_cast<double>(j);
    return (1.0 - t) * dot(j, channel, weights) + t * dot(j + 1, channel, weights);
  }

 private:
  double dot(std::size_t angle, int channel, std::span<const float> weights) const {
    const double* k =
        &k_[(angle * kChannelCount + static_cast<std::size_t>(channel)) * components_];
    double sum = 0.0;
    for (std::size_t i = 0; i < components_; ++i)
      sum += k[i] * static_cast<double>(weights[i]);
    return sum;
  }
  std::vector<double> k_;
  std::size_t components_ = 0;
  std::size_t angle_count_ = 0;
  double step_rad_ = 0.0;
};

template <class Field>
void check_components(const Field& world) {
  if (world.component_count() > kMaxComponents) {
    throw Error({.field = "world components", .expected = "at most 64"},
                "the world has too many radiance components for the renderer");
  }
}

// Runs body(row_begin, row_end, stats) over row bands on `threads` threads and sums the stats.
template <class Body>
RenderStats run_rows(std::size_t height, unsigned threads, Body body) {
  const auto start = std::chrono::steady_clock::now();
  // One row at a time through the core's parallel-for (its stats per row: integer counts, so
  // the sums do not depend on the thread count either).
  std::vector<RenderStats> partial(height);
  parallel_for(height, std::max(1u, threads), [&](std::size_t y) { body(y, y + 1, partial[y]); });
  RenderStats total;
  for (const auto& p : partial) {
    total.rays += p.rays;
    total.rays_to_world += p.rays_to_world;
    total.rays_outside_rim += p.rays_outside_rim;
    total.rays_on_camera += p.rays_on_camera;
    total.rays_on_mount += p.rays_on_mount;
    total.rays_missed_mirror += p.rays_missed_mirror;
  }
  total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return total;
}

void check_finite(const ElectronRateImage& image, const char* view) {
  for (std::size_t i = 0; i < image.rate_e_per_s.size(); ++i) {
    if (!std::isfinite(image.rate_e_per_s[i]) || image.rate_e_per_s[i] < 0.0f) {
      throw Error(
          {.field = view,
           .expected = "finite, non-negative electron rates",
           .got = std::to_string(image.rate_e_per_s[i]) + " at pixel (" +
                  std::to_string(i % image.width) + ", " + std::to_string(i / image.width) + ")"},
          "the renderer produced an invalid value");
    }
  }
}

// The per-pixel loop both views share: n × n stratified samples per pixel, each turned into
// an electron rate for the pixel's CFA channel by `sample_rate(u, v, channel, weights, stats)`.
template <class Field, class SampleRate>
ElectronRateImage render_pixels(std::size_t width, std::size_t height, const Field& world,
                                const SensorParams& sensor, const RenderOptions& options,
                                const char* view_name, SampleRate sample_rate) {
  check_components(world);
  const StratifiedPixelSampler sampler(options.samples_per_axis, options.seed);
  ElectronRateImage image;
  image.width = width;
  image.height = height;
  image.rate_e_per_s.assign(width * height, 0.0f);
  const double weight = sampler.sample_weight();
  image.stats = run_rows(
      height, options.threads, [&](std::size_t row_begin, std::size_t row_end, RenderStats& stats) {
        std::array<float, kMaxComponents> w{};
        const std::span<float> weights(w.data(), world.component_count());
        for (std::size_t y = row_begin; y < row_end; ++y) {
          for (std::size_t x = 0; x < width; ++x) {
            const int channel = cfa_channel(sensor.cfa, static_cast<int>(x), static_cast<int>(y));
            double rate = 0.0;
            for (std::size_t s = 0; s < sampler.samples_per_pixel(); ++s) {
              const Pixel p = sampler.sample(x, y, s);
              ++stats.rays;
              rate += sample_rate(p, channel, weights, stats);
            }
            image.rate_e_per_s[y * width + x] = static_cast<float>(rate * weight);
          }
        }
      });
  check_finite(image, view_name);
  return image;
}

// Any radiance field with the World's component interface (World, ChessboardScene).
template <class Field>
ElectronRateImage render_mirror_field(const MirrorView& view, const Field& world,
                                      const SensorParams& sensor, const RenderOptions& options) {
  validate(view);
  const MirrorTracer tracer(view);
  const IncidenceConversionTable table(sensor, world, options.incidence_table_size, nullptr);
  return render_pixels(
      view.camera.width_px, view.camera.height_px, world, sensor, options, "mirror view",
      [&](const Pixel& p, int channel, std::span<float> weights, RenderStats& stats) {
        const TraceResult hit = tracer.trace(p.u_px, p.v_px);
        switch (hit.status) {
          case TraceStatus::sky_or_ground_ray:
            ++stats.rays_to_world;
            world.weights(hit.outgoing.origin_m, hit.outgoing.direction, weights);
            return table.electrons_per_s(channel, weights, hit.incidence_rad());
          case TraceStatus::outside_rim:
            ++stats.rays_outside_rim;
            break;
          case TraceStatus::occluded_by_camera:
            ++stats.rays_on_camera;
            break;
          case TraceStatus::occluded_by_mount:
            ++stats.rays_on_mount;
            break;
          case TraceStatus::missed_mirror:
            ++stats.rays_missed_mirror;
            break;
        }
        return 0.0;  // the black mount plate or camera body
      });
}

}  // namespace

ElectronRateImage render_mirror_view(const MirrorView& view, const World& world,
                                     const SensorParams& sensor, const RenderOptions& options) {
  return render_mirror_field(view, world, sensor, options);
}

ElectronRateImage render_mirror_view(const MirrorView& view, const ChessboardScene& scene,
                                     const SensorParams& sensor, const RenderOptions& options) {
  return render_mirror_field(view, scene, sensor, options);
}

namespace {

template <class Field>
ElectronRateImage render_camera_field(const PerspectiveCamera& camera, const Field& world,
                                      const SensorParams& sensor, const RenderOptions& options) {
  validate(camera);
  const spectral::Spectrum clear("clear",
                                 {world.wavelengths_nm().front(), world.wavelengths_nm().back()},
                                 {1.0, 1.0}, "1", "built-in");
  const IncidenceConversionTable table(sensor, world, 2, &clear);
  return render_pixels(
      camera.width_px, camera.height_px, world, sensor, options, "camera view",
      [&](const Pixel& p, int channel, std::span<float> weights, RenderStats& stats) {
        const Ray ray = pixel_ray(camera, p.u_px, p.v_px);
        ++stats.rays_to_world;
        world.weights(ray.origin_m, ray.direction, weights);
        return table.electrons_per_s(channel, weights, 0.0);
      });
}

}  // namespace

ElectronRateImage render_camera_view(const PerspectiveCamera& camera, const World& world,
                                     const SensorParams& sensor, const RenderOptions& options) {
  return render_camera_field(camera, world, sensor, options);
}

ElectronRateImage render_camera_view(const PerspectiveCamera& camera, const AtRangeScene& scene,
                                     const SensorParams& sensor, const RenderOptions& options) {
  return render_camera_field(camera, scene, sensor, options);
}

ElectronRateImage render_uniform_source(const spectral::Spectrum& radiance,
                                        const SensorParams& sensor, std::size_t width,
                                        std::size_t height) {
  const spectral::Spectrum clear("clear", {radiance.min_nm(), radiance.max_nm()}, {1.0, 1.0}, "1",
                                 "built-in");
  const std::vector<spectral::Spectrum> components{radiance};
  const ChannelConversion conversion = make_channel_conversion(sensor, components, clear);
  ElectronRateImage image;
  image.width = width;
  image.height = height;
  image.rate_e_per_s.resize(width * height);
  const std::array<float, 1> one{1.0f};
  std::array<float, kChannelCount> rate{};
  for (int c = 0; c < kChannelCount; ++c) {
    rate[static_cast<std::size_t>(c)] = static_cast<float>(conversion.electrons_per_s(c, one));
  }
  for (std::size_t y = 0; y < height; ++y) {
    for (std::size_t x = 0; x < width; ++x) {
      image.rate_e_per_s[y * width + x] = rate[static_cast<std::size_t>(
          cfa_channel(sensor.cfa, static_cast<int>(x), static_cast<int>(y)))];
    }
  }
  image.stats.rays = width * height;
  check_finite(image, "uniform source");
  return image;
}

}  // namespace rv::sim
