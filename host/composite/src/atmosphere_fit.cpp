#include "rv/composite/atmosphere_fit.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rv/core/error.hpp"

namespace rv::composite {
namespace {

std::string band_field(const std::string& band) {
  return "band '" + band + "'";
}

std::string number(double value) {
  std::ostringstream out;
  out.precision(4);
  out << value;
  return out.str();
}

void check_measurements(const std::string& band, const std::vector<PairMeasurement>& pairs) {
  if (pairs.size() < 2) {
    throw Error({.field = band_field(band),
                 .expected = "at least 2 feature pairs (one pair cannot fix both τ and L_path)",
                 .got = std::to_string(pairs.size())},
                "too few feature pairs for the aerial-perspective fit");
  }
  for (const auto& p : pairs) {
    const bool finite = std::isfinite(p.near_radiance) && std::isfinite(p.far_radiance) &&
                        std::isfinite(p.near_standard_error) && std::isfinite(p.far_standard_error);
    if (!finite || p.near_standard_error < 0.0 || p.far_standard_error < 0.0) {
      throw Error({.field = band_field(band) + ", pair '" + p.name + "'",
                   .expected = "finite radiances and standard errors ≥ 0"},
                  "invalid feature-pair measurement");
    }
  }
}

// The ill-conditioning test: the slope is only determined when the near radiances spread
// well beyond their errors, and the normal equations only when the spread is not lost in
// the mean's digits.
void check_conditioning(const std::string& band, const std::vector<YorkPoint>& points,
                        const AtmosphereFitOptions& options) {
  const auto n = static_cast<double>(points.size());
  double mean = 0.0, mean_square_error = 0.0;
  for (const auto& p : points) {
    mean += p.x;
    mean_square_error += p.sigma_x * p.sigma_x;
  }
  mean /= n;
  mean_square_error /= n;
  double squares = 0.0;
  for (const auto& p : points)
    squares += (p.x - mean) * (p.x - mean);
  const double spread = std::sqrt(squares / (n - 1.0));
  const double typical_error = std::sqrt(mean_square_error);
  if (!(spread >= options.min_near_spread_in_standard_errors * typical_error) ||
      !(spread >= options.min_near_relative_spread * std::abs(mean)) || !(spread > 0.0)) {
    throw Error({.field = band_field(band),
                 .expected = "near radiances that differ by at least " +
                             number(options.min_near_spread_in_standard_errors) +
                             " standard errors (features of distinct brightness)",
                 .got = "a spread of " + number(spread) + " against standard errors of " +
                        number(typical_error) + " W m-2 sr-1 nm-1"},
                "the near radiances hardly differ: the aerial-perspective fit is "
                "ill-conditioned");
  }
}

void check_options(const AtmosphereFitOptions& o) {
  const bool ok = std::isfinite(o.range_tolerance) && o.range_tolerance >= 0.0 &&
                  std::isfinite(o.min_near_spread_in_standard_errors) &&
                  o.min_near_spread_in_standard_errors >= 0.0 &&
                  std::isfinite(o.min_near_relative_spread) && o.min_near_relative_spread >= 0.0 &&
                  std::isfinite(o.relative_error_floor) && o.relative_error_floor >= 0.0 &&
                  std::isfinite(o.max_transmittance) && o.max_transmittance > 0.0;
  if (!ok) {
    throw Error({.field = "aerial-perspective fit options",
                 .expected = "finite tolerances ≥ 0 and a maximum transmittance > 0"},
                "invalid fit options");
  }
}

}  // namespace

std::vector<PairMeasurement> measure_feature_pairs(const image::RadianceImage& image,
                                                   std::string_view band,
                                                   std::span<const FeaturePair> pairs) {
  std::vector<PairMeasurement> out;
  out.reserve(pairs.size());
  for (const auto& pair : pairs) {
    const auto near = region_statistics(image, band, pair.near_region, pair.name + " (near)");
    const auto far = region_statistics(image, band, pair.far_region, pair.name + " (far)");
    out.push_back({.name = pair.name,
                   .near_radiance = near.mean,
                   .near_standard_error = near.standard_error,
                   .near_pixels = near.valid_pixels,
                   .far_radiance = far.mean,
                   .far_standard_error = far.standard_error,
                   .far_pixels = far.valid_pixels});
  }
  return out;
}

std::pair<double, double> common_ranges(std::span<const FeaturePair> pairs, double tolerance) {
  if (pairs.empty()) {
    throw Error({.field = "feature pairs", .expected = "at least 2 pairs", .got = "none"},
                "no feature pairs for the aerial-perspective fit");
  }
  if (!std::isfinite(tolerance) || tolerance < 0.0) {
    throw Error({.field = "range_tolerance", .expected = "a finite fraction ≥ 0"},
                "invalid range tolerance");
  }
  double near = 0.0, far = 0.0;
  for (const auto& p : pairs) {
    if (!std::isfinite(p.near_range_m) || !std::isfinite(p.far_range_m) ||
        !(p.near_range_m > 0.0) || !(p.far_range_m > p.near_range_m)) {
      throw Error({.field = "pair '" + p.name + "'",
                   .expected = "finite ranges with 0 < near < far",
                   .got = number(p.near_range_m) + " m and " + number(p.far_range_m) + " m"},
                  "invalid feature-pair ranges");
    }
    near += p.near_range_m;
    far += p.far_range_m;
  }
  near /= static_cast<double>(pairs.size());
  far /= static_cast<double>(pairs.size());
  for (const auto& p : pairs) {
    const bool near_ok = std::abs(p.near_range_m - near) <= tolerance * near;
    const bool far_ok = std::abs(p.far_range_m - far) <= tolerance * far;
    if (!near_ok || !far_ok) {
      throw Error(
          {.field = "pair '" + p.name + "'",
           .expected = "near and far ranges within " + number(100.0 * tolerance) +
                       " % of the pairs' mean " + number(near) + " m and " + number(far) + " m",
           .got = number(p.near_range_m) + " m and " + number(p.far_range_m) + " m"},
          "the feature pairs do not share one near and one far range");
    }
  }
  if (!(far > near)) {
    throw Error({.field = "feature pairs", .expected = "far range beyond the near range"},
                "invalid feature-pair ranges");
  }
  return {near, far};
}

BandAtmosphereFit fit_band(std::string band, std::vector<PairMeasurement> pairs,
                           double path_length_m, const AtmosphereFitOptions& options) {
  if (!std::isfinite(path_length_m) || !(path_length_m > 0.0)) {
    throw Error({.field = band_field(band),
                 .expected = "a path length > 0 m",
                 .got = number(path_length_m)},
                "invalid path length for the aerial-perspective fit");
  }
  check_options(options);
  check_measurements(band, pairs);
  std::vector<YorkPoint> points;
  for (const auto& p : pairs) {
    const double floor_near = options.relative_error_floor * std::abs(p.near_radiance);
    const double floor_far = options.relative_error_floor * std::abs(p.far_radiance);
    points.push_back({.x = p.near_radiance,
                      .sigma_x = std::max(p.near_standard_error, floor_near),
                      .y = p.far_radiance,
                      .sigma_y = std::max(p.far_standard_error, floor_far),
                      .correlation = 0.0});  // separate regions: independent noise
  }
  check_conditioning(band, points, options);
  YorkLineFit line;
  try {
    line = york_line_fit(points);
  } catch (const Error& error) {
    throw Error({.field = band_field(band)}, error.what());
  }
  if (!std::isfinite(line.slope) || !(line.slope > 0.0) || line.slope > options.max_transmittance) {
    throw Error({.field = band_field(band),
                 .expected = "a transmittance in (0, " + number(options.max_transmittance) +
                             "] (features equally lit at both ranges)",
                 .got = number(line.slope)},
                "the aerial-perspective fit gives an impossible transmittance");
  }
  BandAtmosphereFit fit;
  fit.band = band;
  fit.transmittance = line.slope;
  fit.sigma_transmittance = line.sigma_slope;
  fit.path_radiance = line.intercept;
  fit.sigma_path_radiance = line.sigma_intercept;
  fit.covariance = line.covariance;
  fit.chi_square = line.chi_square;
  fit.degrees_of_freedom = line.degrees_of_freedom;
  fit.reduced_chi_square = line.reduced_chi_square;
  fit.iterations = line.iterations;
  fit.uncertainty_scale =
      line.degrees_of_freedom > 0 ? std::sqrt(std::max(1.0, line.reduced_chi_square)) : 1.0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    fit.residuals.push_back(
        {.name = pairs[i].name,
         .residual = line.residuals[i],
         .normalised_residual = line.residuals[i] * std::sqrt(line.weights[i])});
  }
  const double s2 = fit.uncertainty_scale * fit.uncertainty_scale;
  try {
    fit.model = make_band_path_model(band, path_length_m, fit.transmittance, fit.path_radiance,
                                     s2 * line.sigma_slope * line.sigma_slope,
                                     s2 * line.sigma_intercept * line.sigma_intercept,
                                     s2 * line.covariance);
  } catch (const Error& error) {
    throw Error({.field = band_field(band)}, error.what());
  }
  fit.pairs = std::move(pairs);
  return fit;
}

AtmosphereFit fit_aerial_perspective(const image::RadianceImage& image,
                                     std::span<const FeaturePair> pairs,
                                     const std::vector<std::string>& bands,
                                     const AtmosphereFitOptions& options) {
  AtmosphereFit fit;
  fit.feature_pairs.assign(pairs.begin(), pairs.end());
  const auto [near, far] = common_ranges(pairs, options.range_tolerance);
  fit.near_range_m = near;
  fit.far_range_m = far;
  fit.path_length_m = far - near;
  const std::vector<std::string> names = bands.empty() ? image.band_names() : bands;
  for (const auto& band : names) {
    fit.bands.push_back(
        fit_band(band, measure_feature_pairs(image, band, pairs), fit.path_length_m, options));
  }
  return fit;
}

PathModel AtmosphereFit::path_model() const {
  std::vector<BandPathModel> models;
  for (const auto& b : bands)
    models.push_back(b.model);
  return PathModel("aerial-perspective fit over " + number(path_length_m) + " m", models);
}

nlohmann::json AtmosphereFit::to_json() const {
  nlohmann::json pair_list = nlohmann::json::array();
  for (const auto& p : feature_pairs) {
    pair_list.push_back({{"name", p.name},
                         {"near_region", composite::to_json(p.near_region)},
                         {"near_range_m", p.near_range_m},
                         {"far_region", composite::to_json(p.far_region)},
                         {"far_range_m", p.far_range_m}});
  }
  nlohmann::json band_list = nlohmann::json::array();
  for (const auto& b : bands) {
    nlohmann::json pairs_json = nlohmann::json::array();
    for (std::size_t i = 0; i < b.pairs.size(); ++i) {
      const auto& p = b.pairs[i];
      pairs_json.push_back({{"name", p.name},
                            {"near_radiance_w_m2_sr_nm", p.near_radiance},
                            {"near_standard_error_w_m2_sr_nm", p.near_standard_error},
                            {"near_pixels", p.near_pixels},
                            {"far_radiance_w_m2_sr_nm", p.far_radiance},
                            {"far_standard_error_w_m2_sr_nm", p.far_standard_error},
                            {"far_pixels", p.far_pixels},
                            {"residual_w_m2_sr_nm", b.residuals[i].residual},
                            {"normalised_residual", b.residuals[i].normalised_residual}});
    }
    nlohmann::json j = {{"band", b.band},
                        {"transmittance", b.transmittance},
                        {"sigma_transmittance", b.sigma_transmittance},
                        {"path_radiance_w_m2_sr_nm", b.path_radiance},
                        {"sigma_path_radiance_w_m2_sr_nm", b.sigma_path_radiance},
                        {"covariance_transmittance_path_radiance", b.covariance},
                        {"chi_square", b.chi_square},
                        {"degrees_of_freedom", b.degrees_of_freedom},
                        {"reduced_chi_square", b.reduced_chi_square},
                        {"uncertainty_scale", b.uncertainty_scale},
                        {"iterations", b.iterations},
                        {"extinction_per_m", b.model.extinction_per_m},
                        {"sigma_extinction_per_m", b.model.sigma_extinction_per_m},
                        {"extinction_resolved", b.model.extinction_resolved},
                        {"pairs", pairs_json}};
    if (b.model.extinction_resolved) {
      j["horizon_radiance_w_m2_sr_nm"] = b.model.horizon_radiance;
      j["sigma_horizon_radiance_w_m2_sr_nm"] = b.model.sigma_horizon_radiance;
    } else {
      j["horizon_radiance_w_m2_sr_nm"] = nullptr;
      j["sigma_horizon_radiance_w_m2_sr_nm"] = nullptr;
      j["note"] =
          "transmittance ≥ 1 within its error: extinction consistent with 0, "
          "horizon radiance undetermined";
    }
    band_list.push_back(std::move(j));
  }
  return {{"schema", "rv.composite.aerial-perspective/1"},
          {"model",
           "L_far = tau L_near + L_path per band, York et al. 2004 fit; "
           "tau = exp(-beta (s_far - s_near)), L_path = L_h (1 - tau)"},
          {"near_range_m", near_range_m},
          {"far_range_m", far_range_m},
          {"path_length_m", path_length_m},
          {"feature_pairs", pair_list},
          {"bands", band_list}};
}

}  // namespace rv::composite
