#pragma once
// The outgoing radiance of every visible vehicle point (issue 10; the seed's equation 1):
//   L_o(wo) = L_e(wo) + ∫_Ω f_r(wi, wo) L_i(wi) V(wi) cos θi dωi + (the same over the sun disk)
// with L_i the measured field (sun taken out), V the vehicle's own occlusion, L_e the
// thermal emission. Two modes:
//   sampled    Monte Carlo with multiple importance sampling (Veach & Guibas 1995, balance
//              heuristic) of the map, the sun disk and the BRDF; optionally one bounce of
//              interreflection; runs until a sample count, a time or an estimated error.
//   reference  the seed's equation 2 as a deterministic quadrature: every pixel of a
//              (coarsened) map with its exact projected solid angle on the facet, the sun
//              on a fine polar grid, one occlusion ray per term; exact for pixel-constant
//              radiance and a BRDF constant over each map pixel.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rv/image/radiance_image.hpp"
#include "rv/render/pinhole_camera.hpp"
#include "rv/render/render_scene.hpp"

namespace rv::render {

enum class RenderMode { sampled, reference };

// The samples per pixel allowed when a time or a target error decides when to stop.
inline constexpr std::size_t kLiftedSampleCap = std::size_t{1} << 16;

struct RenderSettings {
  RenderMode mode = RenderMode::sampled;
  std::size_t max_spp = 64;               // samples per pixel at most
  std::optional<double> time_limit_s{};   // stop after the pass that crosses it
  std::optional<double> target_error{};   // stop when every band's estimate is at most this
                                          // (from 4 spp: two in each stratified half)
  std::size_t reference_map_height = 64;  // rows of the reference quadrature's map
  std::size_t reference_sun_rings = 32;   // polar grid on the disk: rings × 4 rings sectors
  std::size_t reference_pixel_grid = 1;   // reference mode: g × g camera rays per pixel
  unsigned threads = 0;                   // 0: the machine's
  std::uint64_t seed = 0;                 // independent images for different seeds
  // Lambertian coatings: the exact unoccluded map term plus an estimate of the blocked light
  // only (a control variate; off gives the plain MIS estimator, for comparison).
  bool control_variate = true;
  bool progress = false;  // a progress line on a terminal
};

// One point of the error-against-time record: after `spp` samples per pixel.
struct ConvergenceSample {
  std::size_t spp = 0;
  double elapsed_s = 0;  // since the render began, its setup included
  // Per band: the estimated relative RMS error of the image, sqrt(Σ (m_A − m_B)²/4) / sqrt(Σ μ²)
  // over covered pixels, from the pixel's two independently stratified halves (integrator.cpp;
  // 0 in the reference mode; NaN, unknown, with one sample per pixel).
  std::vector<double> relative_error{};
  // The same from the per-pixel sample variances as if the samples were independent,
  // sqrt(Σ s²/n) / sqrt(Σ μ²): what stratification gains over it (for the report).
  std::vector<double> independent_relative_error{};
};

// The Lambertian control variate's table (issue 21): how many distinct facet normals the
// camera sees, how many got an exact irradiance, the share of the camera-weighted facets they
// hold, and the time it took.
struct ControlVariateReport {
  std::size_t triangles = 0;
  std::size_t distinct_normals = 0;
  std::size_t table_entries = 0;
  double covered_weight = 0;
  std::size_t below_pixel_threshold = 0;  // sides too small in the image to be worth an entry
  double setup_s = 0;
};

struct RenderResult {
  // One plane per band: mean radiance over each pixel, the background counted as 0 (i.e.
  // premultiplied by coverage); extra planes "coverage" (fraction of the pixel on the
  // vehicle) and "sigma.<band>" (standard error of the pixel mean).
  image::RadianceImage image;
  std::vector<ConvergenceSample> convergence;
  std::string stop_reason;
  std::size_t spp = 0;
  double elapsed_s = 0;   // setup and sampling
  double setup_s = 0;     // before the first sample (the control variate's table)
  double sampling_s = 0;  // the sample passes (rays_traced / sampling_s is the ray rate)
  std::size_t rays_traced = 0;
  std::optional<ControlVariateReport> control_variate{};
  // Per band: the variance of the stratified pixel means over s²/n (sampled mode).
  std::vector<double> stratification_gain{};
  // Pixel means (over all bands) below zero, clamped to zero in the image.
  std::size_t negative_means_clamped = 0;
};

RenderResult render(const RenderScene& scene, const PinholeCamera& camera,
                    const RenderSettings& settings);

// The reference quadrature on its own, for single rays (validations): built once per scene
// (it coarsens each group's map), then radiance() per ray, empty on a miss.
class ReferenceQuadrature {
 public:
  ReferenceQuadrature(const RenderScene& scene, const RenderSettings& settings);
  ~ReferenceQuadrature();
  ReferenceQuadrature(ReferenceQuadrature&&) noexcept;
  std::optional<std::vector<double>> radiance(const Vec3& origin, const Vec3& direction) const;
  std::optional<std::vector<double>> radiance(const Vec3& origin, const Vec3& direction,
                                              std::size_t& rays) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The Monte Carlo estimate along one camera ray from `samples` samples (validations): the
// mean per band and its standard error (sample standard deviation / √samples).
struct RayEstimate {
  std::vector<double> mean{};
  std::vector<double> standard_error{};
};
std::optional<RayEstimate> sampled_radiance(const RenderScene& scene, const Vec3& origin,
                                            const Vec3& direction, std::size_t samples,
                                            std::uint64_t seed, bool control_variate = true);

}  // namespace rv::render
