#pragma once
// The aerial-perspective fit of issue 11 (the seed's empirical least-squares fit): pairs of
// features, each marked once in the foreground and once at range (the same kind of surface,
// equally lit), give per band the straight line
//   L_far = τ · L_near + L_path,
// with τ the transmittance and L_path the path radiance of the air between the two ranges.
// Both radiances are measured with errors, so the line is York's (York et al. 2004; see
// york_line_fit.hpp). With the pairs sharing one near range s_n and one far range s_f, the
// line is (M4.1) of path_model.hpp over Δs = s_f − s_n: τ = e^{−βΔs}, L_path = L_h (1 − τ)
// (Koschmieder 1924; Middleton 1952 §4), so the fit becomes a PathModel that puts the
// rendered vehicle (its radiance at zero range) at its own range. docs/reference/
// aerial-perspective.md gives the model, the uncertainties and the limits.
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/composite/path_model.hpp"
#include "rv/composite/region_statistics.hpp"
#include "rv/composite/york_line_fit.hpp"
#include "rv/image/radiance_image.hpp"

namespace rv::composite {

// One feature seen near and at range: two user-marked rectangles of the at-range image and
// the distance from the camera to each (slant range, metres).
struct FeaturePair {
  std::string name;
  PixelRect near_region;
  double near_range_m = 0.0;
  PixelRect far_region;
  double far_range_m = 0.0;
};

// One pair's radiances in one band (mean ± standard error of the mean over each region).
struct PairMeasurement {
  std::string name;
  double near_radiance = 0.0;  // W m⁻² sr⁻¹ nm⁻¹
  double near_standard_error = 0.0;
  std::size_t near_pixels = 0;
  double far_radiance = 0.0;
  double far_standard_error = 0.0;
  std::size_t far_pixels = 0;
};

struct AtmosphereFitOptions {
  // Every pair's near (far) range within this fraction of the pairs' mean near (far) range:
  // the fit measures one path, and pairs at other ranges would see other transmittances.
  double range_tolerance = 0.05;
  // Refuse the fit when the near radiances' spread (sample standard deviation) is below
  // this many of their typical (RMS) standard errors: the slope is then set by noise.
  double min_near_spread_in_standard_errors = 3.0;
  // ... or below this fraction of their mean (condition number of the normal equations
  // ~ (x̄² + s²) / s² beyond ~1e12).
  double min_near_relative_spread = 1e-6;
  // Standard errors below this fraction of the radiance are raised to it: a noise-free
  // synthetic region has σ ≈ 0, and York's weights need σ > 0. 1e-4 is far below any
  // camera's radiometric calibration uncertainty, so it never decides a real fit.
  double relative_error_floor = 1e-4;
  // The largest transmittance accepted: τ slightly above 1 is noise on a clear, short path;
  // far above 1 is a wrong pairing or unequal lighting.
  double max_transmittance = 1.2;
};

struct PairResidual {
  std::string name;
  double residual = 0.0;             // L_far − τ L_near − L_path, W m⁻² sr⁻¹ nm⁻¹
  double normalised_residual = 0.0;  // residual × √W_i: ~N(0, 1) when the errors are right
};

struct BandAtmosphereFit {
  std::string band;
  std::vector<PairMeasurement> pairs;
  double transmittance = 0.0;        // τ over the path Δs (York slope)
  double sigma_transmittance = 0.0;  // York 2004 eq. (13a)
  double path_radiance = 0.0;        // L_path, W m⁻² sr⁻¹ nm⁻¹ (York intercept)
  double sigma_path_radiance = 0.0;  // York 2004 eq. (13b)
  double covariance = 0.0;           // cov(τ, L_path)
  double chi_square = 0.0;
  std::size_t degrees_of_freedom = 0;
  double reduced_chi_square = 0.0;
  // √max(1, χ²/ν) (the Birge ratio; Birge 1932, Phys. Rev. 40, 207): the factor by which
  // the σ above are inflated in `model` when the scatter exceeds the stated errors. 1 when
  // ν = 0 (two pairs: no scatter to judge by).
  double uncertainty_scale = 1.0;
  std::vector<PairResidual> residuals;
  std::size_t iterations = 0;
  BandPathModel model;  // over Δs, with the inflated covariance
};

struct AtmosphereFit {
  std::vector<FeaturePair> feature_pairs;  // empty when fitted from measurements
  double near_range_m = 0.0;               // the pairs' mean near and far ranges
  double far_range_m = 0.0;
  double path_length_m = 0.0;  // Δs = far − near
  std::vector<BandAtmosphereFit> bands;

  PathModel path_model() const;
  // The fit for the render's JSON output: ranges, per band τ, σ_τ, L_path, σ, covariance,
  // χ², β, L_h and per-pair radiances and residuals, and the pairs' regions.
  nlohmann::json to_json() const;
};

// Each pair's region statistics in `band` (rv::Error naming the pair and side — e.g.
// "region 'gravel (near)'" — when a region leaves the image or has too few valid pixels).
std::vector<PairMeasurement> measure_feature_pairs(const image::RadianceImage& image,
                                                   std::string_view band,
                                                   std::span<const FeaturePair> pairs);

// The pairs' common ranges: {mean near, mean far}; rv::Error naming the first pair whose
// range is not finite and > 0, lies outside the tolerance, or whose far range is not beyond
// its near range.
std::pair<double, double> common_ranges(std::span<const FeaturePair> pairs, double tolerance);

// The York fit of one band over a path of path_length_m. rv::Error naming the band when
// fewer than 2 pairs are given, a value is non-finite or a standard error negative, the
// near radiances hardly differ (ill-conditioned), or τ is not in (0, max_transmittance].
BandAtmosphereFit fit_band(std::string band, std::vector<PairMeasurement> pairs,
                           double path_length_m, const AtmosphereFitOptions& options = {});

// Measures and fits every band in `bands` (all the image's bands when empty).
AtmosphereFit fit_aerial_perspective(const image::RadianceImage& image,
                                     std::span<const FeaturePair> pairs,
                                     const std::vector<std::string>& bands = {},
                                     const AtmosphereFitOptions& options = {});

}  // namespace rv::composite
