// The image loop of both modes: camera rays through each pixel, per-pixel running sums
// (mean and variance of the pixel's samples), passes that double the sample count, and the
// error-against-time record after each pass. Rows are handed to threads through an atomic
// counter; every pixel sample draws from its own counter-based stream, so the image does not
// depend on the thread count.
//
// The error estimate (issue 21). A pixel's samples are stratified ((0, 2)-sequences), so the
// variance of its mean is well below s²/n, the independent-sample formula: that formula
// overstated the error measured against another seed 1.9–2.6×. The samples of a pixel are
// therefore dealt alternately into two halves, each its own independently scrambled
// stratified sequence, and the image's error is estimated from the difference of the two
// half-means: E[(m_A − m_B)² / 4] = Var((m_A + m_B) / 2) for independent, identically
// distributed halves, summed over the covered pixels (the "dual buffer" of Rousselle, Knaus &
// Zwicker 2012, "Adaptive rendering with non-local means filtering", §3; the replicate
// variance of randomised quasi-Monte Carlo, Owen 2013, §17.2). Each pixel's σ is its own
// s²/n scaled by the band's ratio of that estimate to Σ s²/n (the stratification gain), so
// the σ plane stays smooth and sums to the honest image error.
#include "rv/render/integrator.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "direct_lighting.hpp"
#include "rv/core/error.hpp"
#include "rv/core/parallel_for.hpp"
#include "rv/core/progress.hpp"

namespace rv::render {
namespace {
using Clock = std::chrono::steady_clock;

std::uint64_t mix_seed(std::uint64_t pixel, std::uint64_t seed, std::uint64_t stream) {
  RandomStream r(pixel, seed, stream + 0x5EED);
  return static_cast<std::uint64_t>(r.uniform() * 0x1.0p53);
}

void check_scene(const RenderScene& scene) {
  if (scene.mesh == nullptr || scene.rays == nullptr || !scene.coating_at)
    throw Error("render: the scene has no geometry or no coatings");
  if (scene.band_names.empty())
    throw Error("render: no band to render");
  for (const BandGroup& group : scene.groups) {
    if (group.sun && group.sun->radiance.size() != group.bands.size())
      throw Error("render: band group '" + group.name + "' has a sun without a radiance per band");
    if (group.environment != nullptr && group.environment->band_count() != group.bands.size())
      throw Error("render: band group '" + group.name +
                  "' has a field with another number of bands");
    for (const std::size_t b : group.bands)
      if (b >= scene.band_names.size())
        throw Error("render: band group '" + group.name + "' names no band");
  }
}

unsigned thread_count(const RenderSettings& settings) {
  return resolve_threads(settings.threads);
}

// Runs body(row) for every row on `threads` threads.
template <typename Body>
void parallel_rows(std::size_t rows, unsigned threads, ProgressReporter* progress,
                   std::size_t progress_base, Body&& body) {
  std::atomic<std::size_t> done{0};
  parallel_for(rows, threads, [&](std::size_t row) {
    body(row);
    const std::size_t finished = ++done;
    if (progress != nullptr && threads == 1)
      progress->update(progress_base + finished);
  });
  if (progress != nullptr)
    progress->update(progress_base + rows);
}

// Per-pixel running sums of the sample values (0 for samples that miss the vehicle), for the
// whole pixel and for its first half (samples 0, 2, 4, …; the second half is the rest).
struct Accumulator {
  Accumulator(std::size_t pixels, std::size_t band_count)
      : bands(band_count),
        sum(pixels * band_count, 0.0),
        sum_squares(pixels * band_count, 0.0),
        sum_a(pixels * band_count, 0.0),
        hits(pixels, 0),
        hits_a(pixels, 0),
        samples(pixels, 0),
        samples_a(pixels, 0) {}
  std::size_t bands;
  std::vector<double> sum, sum_squares, sum_a;
  std::vector<std::size_t> hits, hits_a, samples, samples_a;

  void add(std::size_t pixel, std::span<const double> value, bool hit, bool first_half) {
    ++samples[pixel];
    if (first_half)
      ++samples_a[pixel];
    if (!hit)
      return;
    ++hits[pixel];
    if (first_half)
      ++hits_a[pixel];
    for (std::size_t b = 0; b < bands; ++b) {
      sum[pixel * bands + b] += value[b];
      sum_squares[pixel * bands + b] += value[b] * value[b];
      if (first_half)
        sum_a[pixel * bands + b] += value[b];
    }
  }
  double mean(std::size_t pixel, std::size_t band) const {
    return samples[pixel] > 0 ? sum[pixel * bands + band] / static_cast<double>(samples[pixel])
                              : 0.0;
  }
  double coverage(std::size_t pixel) const {
    return samples[pixel] > 0
               ? static_cast<double>(hits[pixel]) / static_cast<double>(samples[pixel])
               : 0.0;
  }
  // An edge pixel: some of its samples missed the vehicle (its noise is mostly coverage noise).
  bool edge(std::size_t pixel) const { return hits[pixel] > 0 && hits[pixel] < samples[pixel]; }
  // Variances of the pixel means as if its samples were independent: s² / n of the value, of
  // the hit indicator h (a miss's value is 0), and their covariance (Σ v h = Σ v).
  double independent_variance_of_mean(std::size_t pixel, std::size_t band) const {
    const double n = static_cast<double>(samples[pixel]);
    if (n < 2)
      return 0.0;
    const double m = sum[pixel * bands + band] / n;
    const double s2 = std::max(0.0, (sum_squares[pixel * bands + band] - n * m * m) / (n - 1.0));
    return s2 / n;
  }
  double independent_coverage_variance(std::size_t pixel) const {
    const double n = static_cast<double>(samples[pixel]);
    if (n < 2)
      return 0.0;
    const double a = coverage(pixel);
    return a * (1.0 - a) / (n - 1.0);
  }
  double independent_covariance(std::size_t pixel, std::size_t band) const {
    const double n = static_cast<double>(samples[pixel]);
    if (n < 2)
      return 0.0;
    return mean(pixel, band) * (1.0 - coverage(pixel)) / (n - 1.0);
  }
  // (m_A − m_B)² / 4 (and the same of the coverage), or empty while a half has no sample or
  // the halves differ in size.
  std::optional<double> half_difference_variance(std::size_t pixel, std::size_t band) const {
    const std::size_t na = samples_a[pixel], nb = samples[pixel] - samples_a[pixel];
    if (na == 0 || na != nb)
      return std::nullopt;
    const double a = sum_a[pixel * bands + band], all = sum[pixel * bands + band];
    const double d = a / static_cast<double>(na) - (all - a) / static_cast<double>(nb);
    return 0.25 * d * d;
  }
  std::optional<double> half_difference_coverage_variance(std::size_t pixel) const {
    const std::size_t na = samples_a[pixel], nb = samples[pixel] - samples_a[pixel];
    if (na == 0 || na != nb)
      return std::nullopt;
    const double d = static_cast<double>(hits_a[pixel]) / static_cast<double>(na) -
                     static_cast<double>(hits[pixel] - hits_a[pixel]) / static_cast<double>(nb);
    return 0.25 * d * d;
  }
};

// The stratification gain of one class of pixels: Σ (m_A − m_B)²/4 over Σ s²/n, or `fallback`
// with fewer than kMinGainPixels pixels in the class (too few for the ratio to mean much).
constexpr std::size_t kMinGainPixels = 32;
struct GainSum {
  double halves = 0, independent = 0;
  std::size_t pixels = 0;
  double gain(double fallback) const {
    return pixels >= kMinGainPixels && independent > 0 ? halves / independent : fallback;
  }
};

// Per band: the image's relative RMS error from the two halves, sqrt(Σ (m_A − m_B)²/4 / Σ μ²)
// over covered pixels, and the stratification gains Σ (m_A − m_B)²/4 / Σ s²/n — over all
// covered pixels, over the interior ones (every sample hit) and over the edge ones — and the
// coverage's over the edge pixels. Without two equal halves (one sample per pixel) the error
// is unknown (NaN) and the gains 1.
struct ErrorEstimate {
  std::vector<double> relative_error, independent_relative_error, gain, interior_gain, edge_gain;
  double coverage_gain = 1.0;
};
ErrorEstimate estimate_errors(const Accumulator& acc) {
  const std::vector<double> zeros(acc.bands, 0.0), ones(acc.bands, 1.0);
  ErrorEstimate e{zeros, zeros, ones, ones, ones};
  bool known = true;
  for (std::size_t b = 0; b < acc.bands; ++b) {
    double signal = 0;
    GainSum all, interior, edge;
    for (std::size_t p = 0; p < acc.samples.size(); ++p) {
      if (acc.hits[p] == 0)
        continue;
      const double m = acc.mean(p, b);
      signal += m * m;
      const double independent = acc.independent_variance_of_mean(p, b);
      const auto h = acc.half_difference_variance(p, b);
      if (!h) {
        known = false;
        continue;
      }
      GainSum& part = acc.edge(p) ? edge : interior;
      for (GainSum* g : {&all, &part}) {
        g->halves += *h;
        g->independent += independent;
        ++g->pixels;
      }
    }
    e.relative_error[b] = !known       ? std::numeric_limits<double>::quiet_NaN()
                          : signal > 0 ? std::sqrt(all.halves / signal)
                                       : 0.0;
    double independent_sum = 0;
    for (std::size_t p = 0; p < acc.samples.size(); ++p)
      if (acc.hits[p] > 0)
        independent_sum += acc.independent_variance_of_mean(p, b);
    e.independent_relative_error[b] = signal > 0 ? std::sqrt(independent_sum / signal) : 0.0;
    if (!known)
      continue;
    e.gain[b] = all.independent > 0 ? all.halves / all.independent : 1.0;
    e.interior_gain[b] = interior.gain(e.gain[b]);
    e.edge_gain[b] = edge.gain(e.gain[b]);
  }
  if (known) {
    GainSum coverage;
    for (std::size_t p = 0; p < acc.samples.size(); ++p)
      if (acc.edge(p))
        if (const auto h = acc.half_difference_coverage_variance(p)) {
          coverage.halves += *h;
          coverage.independent += acc.independent_coverage_variance(p);
          ++coverage.pixels;
        }
    e.coverage_gain = coverage.gain(1.0);
  }
  return e;
}

// The image: per band the pixel means, negative ones (the control variate subtracts the light
// the vehicle blocks, and a noisy estimate can exceed the exact term) clamped to zero and
// counted. With an error estimate, the standard errors: σ = sqrt(g · s²/n) per pixel with g
// the band's gain for the pixel's class (interior or edge), "sigma.coverage" the same of the
// coverage, and "covariance.<band>" the covariance of the band's mean with the coverage
// (√(g_band g_coverage) × its independent-sample value) — what the compositor needs to carry
// the render's noise through (1 − α) B + τ V (error_budget.hpp).
image::RadianceImage make_image(const RenderScene& scene, const PinholeCamera& camera,
                                const Accumulator& acc, const ErrorEstimate* estimate,
                                std::size_t& clamped) {
  std::vector<image::BandInfo> bands;
  for (std::size_t b = 0; b < scene.band_names.size(); ++b)
    bands.push_back({.name = scene.band_names[b],
                     .unit = b < scene.band_units.size()
                                 ? scene.band_units[b]
                                 : std::string(image::kSpectralRadianceUnit)});
  image::RadianceImage image(camera.width(), camera.height(), bands);
  std::vector<float> coverage(image.pixel_count()), coverage_sigma(image.pixel_count());
  for (std::size_t p = 0; p < image.pixel_count(); ++p) {
    coverage[p] = static_cast<float>(acc.coverage(p));
    if (estimate != nullptr)
      coverage_sigma[p] = static_cast<float>(
          std::sqrt(estimate->coverage_gain * acc.independent_coverage_variance(p)));
  }
  clamped = 0;
  for (std::size_t b = 0; b < bands.size(); ++b) {
    auto& plane = image.plane(b);
    std::vector<float> sigma(image.pixel_count()), covariance(image.pixel_count());
    for (std::size_t p = 0; p < image.pixel_count(); ++p) {
      const double mean = acc.mean(p, b);
      if (mean < 0.0)
        ++clamped;
      plane[p] = static_cast<float>(std::max(0.0, mean));
      if (estimate == nullptr)
        continue;
      const double g = acc.edge(p) ? estimate->edge_gain[b] : estimate->interior_gain[b];
      sigma[p] = static_cast<float>(std::sqrt(g * acc.independent_variance_of_mean(p, b)));
      covariance[p] = static_cast<float>(std::sqrt(g * estimate->coverage_gain) *
                                         acc.independent_covariance(p, b));
    }
    if (estimate != nullptr) {
      image.set_extra_plane("sigma." + bands[b].name, std::move(sigma));
      image.set_extra_plane("covariance." + bands[b].name, std::move(covariance));
    }
  }
  image.set_extra_plane("coverage", std::move(coverage));
  if (estimate != nullptr)
    image.set_extra_plane("sigma.coverage", std::move(coverage_sigma));
  return image;
}

// Whether a ray from `origin` along `d` can meet the box at all (slab test, Kay & Kajiya
// 1986): camera rays that cannot are misses without a BVH query — most of a frame's pixels
// see only the background.
bool meets_box(const Vec3& origin, const Vec3& d, const geometry::Bounds& box) noexcept {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  const double o[3] = {origin.x, origin.y, origin.z}, v[3] = {d.x, d.y, d.z};
  const double lo[3] = {box.lower_m.x, box.lower_m.y, box.lower_m.z},
               hi[3] = {box.upper_m.x, box.upper_m.y, box.upper_m.z};
  for (int a = 0; a < 3; ++a) {
    if (v[a] == 0.0) {
      if (o[a] < lo[a] || o[a] > hi[a])
        return false;
      continue;
    }
    double ta = (lo[a] - o[a]) / v[a], tb = (hi[a] - o[a]) / v[a];
    if (ta > tb)
      std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1)
      return false;
  }
  return true;
}

RenderResult render_sampled(const RenderScene& scene, const PinholeCamera& camera,
                            const RenderSettings& settings) {
  const std::size_t width = camera.width(), height = camera.height(),
                    bands = scene.band_names.size();
  Accumulator acc(width * height, bands);
  const unsigned threads = thread_count(settings);
  const auto start = Clock::now();
  RenderResult result;
  std::atomic<std::size_t> rays{0};
  std::size_t done_spp = 0;
  const std::optional<detail::LambertianControlVariate> cv =
      settings.control_variate
          ? std::optional<detail::LambertianControlVariate>(std::in_place, scene, &camera, threads)
          : std::nullopt;
  const detail::LambertianControlVariate* cv_ptr = cv ? &*cv : nullptr;
  if (cv) {
    const auto& st = cv->stats();
    result.control_variate = ControlVariateReport{.triangles = st.triangles,
                                                  .distinct_normals = st.distinct_normals,
                                                  .table_entries = st.table_entries,
                                                  .covered_weight = st.covered_weight,
                                                  .below_pixel_threshold = st.below_pixel_threshold,
                                                  .setup_s = st.setup_s};
  }
  // The vehicle's box, a little enlarged so that rounding never loses a grazing hit.
  geometry::Bounds box = scene.rays->bounds_m();
  const Vec3 margin = (box.upper_m - box.lower_m) * 1e-6 + Vec3{1e-6, 1e-6, 1e-6};
  box.lower_m = box.lower_m - margin;
  box.upper_m = box.upper_m + margin;
  result.setup_s = std::chrono::duration<double>(Clock::now() - start).count();
  const auto sampling_start = Clock::now();
  std::optional<ProgressReporter> progress;
  if (settings.progress)
    progress.emplace("render", settings.max_spp * height);
  ErrorEstimate estimate;
  while (done_spp < settings.max_spp) {
    // Passes of 2, 4, 8, … samples (even: both halves of a pixel always hold as many). With a
    // target error, a pass that would overshoot it is cut to the samples the last estimate
    // says are needed, n (e / target)² with 5 % to spare (the error falls at least as 1/√n),
    // so a render does not spend up to twice the samples its target asks for.
    std::size_t target = std::min(settings.max_spp, std::max<std::size_t>(2, 2 * done_spp));
    if (settings.target_error && done_spp >= 4 && !result.convergence.empty()) {
      const auto& e = result.convergence.back().relative_error;
      const double worst = *std::max_element(e.begin(), e.end());
      if (std::isfinite(worst) && worst > *settings.target_error) {
        const double ratio = worst / *settings.target_error;
        const auto needed = static_cast<std::size_t>(
            std::ceil(1.05 * static_cast<double>(done_spp) * ratio * ratio));
        target = std::min(target, std::max(done_spp + 2, needed + (needed % 2)));
      }
    }
    parallel_rows(
        height, threads, progress ? &*progress : nullptr, done_spp * height, [&](std::size_t y) {
          detail::Scratch scratch(bands);
          std::vector<double> value(bands);
          std::size_t local_rays = 0;
          for (std::size_t x = 0; x < width; ++x) {
            const std::size_t pixel = y * width + x;
            // Each half's own scrambled sequence for the jitter (fixed across passes).
            const std::uint64_t jitter_seed[2] = {mix_seed(pixel, settings.seed, 0),
                                                  mix_seed(pixel, settings.seed, 1)};
            for (std::size_t s = done_spp; s < target; ++s) {
              const std::uint32_t half = static_cast<std::uint32_t>(s & 1u);
              const auto index = static_cast<std::uint32_t>(s >> 1u);
              RandomStream random(pixel, s, settings.seed);
              const Point2 jitter = stratified_point(index, jitter_seed[half]);
              const Vec3 d = camera.ray_direction(static_cast<double>(x) + jitter.x,
                                                  static_cast<double>(y) + jitter.y);
              if (!meets_box(camera.position_m(), d, box)) {
                acc.add(pixel, value, false, half == 0);
                continue;
              }
              const detail::StratifiedIndex strata{pixel, settings.seed, index, half};
              const bool hit =
                  detail::estimate_camera_ray(scene, camera.position_m(), d, random, scratch, value,
                                              local_rays, cv_ptr, &strata);
              acc.add(pixel, value, hit, half == 0);
            }
          }
          rays += local_rays;
        });
    if (progress)
      progress->update(target * height);
    done_spp = target;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    estimate = estimate_errors(acc);
    result.convergence.push_back(
        {done_spp, elapsed, estimate.relative_error, estimate.independent_relative_error});
    const auto& errors = estimate.relative_error;
    if (settings.target_error && done_spp >= 4 &&
        std::all_of(errors.begin(), errors.end(),
                    [&](double e) { return e <= *settings.target_error; })) {
      result.stop_reason = "target error reached";
      break;
    }
    if (settings.time_limit_s && elapsed >= *settings.time_limit_s) {
      result.stop_reason = "time limit reached";
      break;
    }
  }
  if (result.stop_reason.empty())
    result.stop_reason = "sample count reached";
  if (progress)
    progress->finish();
  result.spp = done_spp;
  result.sampling_s = std::chrono::duration<double>(Clock::now() - sampling_start).count();
  result.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  result.rays_traced = rays;
  result.stratification_gain = estimate.gain;
  result.image = make_image(scene, camera, acc, &estimate, result.negative_means_clamped);
  return result;
}

RenderResult render_reference(const RenderScene& scene, const PinholeCamera& camera,
                              const RenderSettings& settings) {
  const std::size_t width = camera.width(), height = camera.height(),
                    bands = scene.band_names.size();
  const std::size_t g = std::max<std::size_t>(1, settings.reference_pixel_grid);
  const ReferenceQuadrature quadrature(scene, settings);
  Accumulator acc(width * height, bands);
  const auto start = Clock::now();
  std::atomic<std::size_t> rays{0};
  std::optional<ProgressReporter> progress;
  if (settings.progress)
    progress.emplace("reference", height);
  parallel_rows(
      height, thread_count(settings), progress ? &*progress : nullptr, 0, [&](std::size_t y) {
        std::size_t local_rays = 0;
        const std::vector<double> zero(bands, 0.0);
        for (std::size_t x = 0; x < width; ++x)
          for (std::size_t i = 0; i < g; ++i)
            for (std::size_t j = 0; j < g; ++j) {
              const double sx =
                  static_cast<double>(x) + (static_cast<double>(i) + 0.5) / static_cast<double>(g);
              const double sy =
                  static_cast<double>(y) + (static_cast<double>(j) + 0.5) / static_cast<double>(g);
              const auto value = quadrature.radiance(camera.position_m(),
                                                     camera.ray_direction(sx, sy), local_rays);
              acc.add(y * width + x,
                      value ? std::span<const double>(*value) : std::span<const double>(zero),
                      value.has_value(), false);
            }
        rays += local_rays;
      });
  if (progress)
    progress->finish();
  RenderResult result;
  result.spp = g * g;
  result.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  result.sampling_s = result.elapsed_s;
  result.convergence.push_back({result.spp, result.elapsed_s, std::vector<double>(bands, 0.0),
                                std::vector<double>(bands, 0.0)});
  result.stop_reason = "deterministic quadrature";
  result.rays_traced = rays;
  result.image = make_image(scene, camera, acc, nullptr, result.negative_means_clamped);
  return result;
}
}  // namespace

RenderResult render(const RenderScene& scene, const PinholeCamera& camera,
                    const RenderSettings& settings) {
  check_scene(scene);
  if (settings.max_spp == 0)
    throw Error(ErrorContext{.field = "spp", .expected = ">= 1", .got = "0"}, "bad sample count");
  return settings.mode == RenderMode::reference ? render_reference(scene, camera, settings)
                                                : render_sampled(scene, camera, settings);
}

std::optional<RayEstimate> sampled_radiance(const RenderScene& scene, const Vec3& origin,
                                            const Vec3& direction, std::size_t samples,
                                            std::uint64_t seed, bool control_variate) {
  check_scene(scene);
  const std::size_t bands = scene.band_names.size();
  detail::Scratch scratch(bands);
  std::vector<double> value(bands), sum(bands, 0.0), sum_squares(bands, 0.0);
  std::size_t rays = 0;
  const std::optional<detail::LambertianControlVariate> cv =
      control_variate
          ? std::optional<detail::LambertianControlVariate>(std::in_place, scene, nullptr, 1u)
          : std::nullopt;
  for (std::size_t s = 0; s < samples; ++s) {
    RandomStream random(seed, s, 1);
    if (!detail::estimate_camera_ray(scene, origin, direction, random, scratch, value, rays,
                                     cv ? &*cv : nullptr))
      return std::nullopt;
    for (std::size_t b = 0; b < bands; ++b) {
      sum[b] += value[b];
      sum_squares[b] += value[b] * value[b];
    }
  }
  RayEstimate estimate;
  const double n = static_cast<double>(samples);
  for (std::size_t b = 0; b < bands; ++b) {
    const double m = sum[b] / n;
    estimate.mean.push_back(m);
    const double s2 = samples > 1 ? std::max(0.0, (sum_squares[b] - n * m * m) / (n - 1.0)) : 0.0;
    estimate.standard_error.push_back(std::sqrt(s2 / n));
  }
  return estimate;
}

}  // namespace rv::render
