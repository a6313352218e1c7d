#include "rv/composite/path_model.hpp"

#include <cmath>

#include "rv/core/error.hpp"

namespace rv::composite {
namespace {

// Below this |q| = |ln τ_ref| the closed forms of g = expm1(rq)/expm1(q) and ∂g/∂q lose
// digits to cancellation; their series to first order in q are then exact to ~1e-10.
constexpr double kSeriesBelow = 1e-5;

bool finite_all(std::initializer_list<double> values) {
  for (const double v : values) {
    if (!std::isfinite(v))
      return false;
  }
  return true;
}

// g(r, q) = expm1(rq) / expm1(q): the path radiance at r s_ref relative to that at s_ref.
double path_fraction(double r, double q) {
  if (std::abs(q) < kSeriesBelow)
    return r * (1.0 + 0.5 * (r - 1.0) * q);
  return std::expm1(r * q) / std::expm1(q);
}

// ∂g/∂q = [r e^{rq} expm1(q) − expm1(rq) e^{q}] / expm1(q)², → r (r − 1) / 2 as q → 0.
double path_fraction_derivative(double r, double q) {
  if (std::abs(q) < kSeriesBelow)
    return 0.5 * r * (r - 1.0);
  const double em1 = std::expm1(q);
  return (r * std::exp(r * q) * em1 - std::expm1(r * q) * std::exp(q)) / (em1 * em1);
}

}  // namespace

BandPathModel make_band_path_model(std::string band, double reference_path_m, double transmittance,
                                   double path_radiance, double variance_transmittance,
                                   double variance_path_radiance, double covariance) {
  const std::string field = "band '" + band + "'";
  if (!finite_all({reference_path_m, transmittance, path_radiance, variance_transmittance,
                   variance_path_radiance, covariance}) ||
      !(reference_path_m > 0.0) || !(transmittance > 0.0) || variance_transmittance < 0.0 ||
      variance_path_radiance < 0.0 ||
      covariance * covariance >
          variance_transmittance * variance_path_radiance * (1.0 + 1e-9) + 1e-300) {
    throw Error({.field = field,
                 .expected = "finite parameters, reference path > 0 m, transmittance > 0, "
                             "variances ≥ 0 and |correlation| ≤ 1"},
                "invalid path-model parameters");
  }
  BandPathModel m;
  m.band = std::move(band);
  m.reference_path_m = reference_path_m;
  m.transmittance = transmittance;
  m.path_radiance = path_radiance;
  m.variance_transmittance = variance_transmittance;
  m.variance_path_radiance = variance_path_radiance;
  m.covariance = covariance;
  // β = −ln τ / s: first-order propagation σ_β = σ_τ / (τ s).
  m.extinction_per_m = -std::log(transmittance) / reference_path_m;
  const double sigma_tau = std::sqrt(variance_transmittance);
  m.sigma_extinction_per_m = sigma_tau / (transmittance * reference_path_m);
  const double one_minus = 1.0 - transmittance;
  m.extinction_resolved = one_minus > 2.0 * sigma_tau && one_minus > 0.0;
  if (m.extinction_resolved) {
    // L_h = P / (1 − τ); J = (∂L_h/∂τ, ∂L_h/∂P) = (P / (1 − τ)², 1 / (1 − τ)).
    m.horizon_radiance = path_radiance / one_minus;
    const double j_tau = path_radiance / (one_minus * one_minus);
    const double j_p = 1.0 / one_minus;
    const double variance = j_tau * j_tau * variance_transmittance +
                            j_p * j_p * variance_path_radiance + 2.0 * j_tau * j_p * covariance;
    m.sigma_horizon_radiance = std::sqrt(std::max(0.0, variance));
  }
  if (!finite_all({m.extinction_per_m, m.sigma_extinction_per_m, m.horizon_radiance,
                   m.sigma_horizon_radiance})) {
    throw Error({.field = field, .expected = "a transmittance away from 0"},
                "the path model's extinction overflowed");
  }
  return m;
}

PathModel::PathModel(std::string source, std::vector<BandPathModel> bands)
    : source_(std::move(source)), bands_(std::move(bands)) {
  for (std::size_t i = 0; i < bands_.size(); ++i) {
    const auto& b = bands_[i];
    for (std::size_t j = 0; j < i; ++j) {
      if (bands_[j].band == b.band) {
        throw Error({.field = "band '" + b.band + "'", .expected = "each band once"},
                    "a band is modelled twice");
      }
    }
    // Re-derive to validate whatever the caller filled in by hand.
    bands_[i] =
        make_band_path_model(b.band, b.reference_path_m, b.transmittance, b.path_radiance,
                             b.variance_transmittance, b.variance_path_radiance, b.covariance);
  }
}

const BandPathModel& PathModel::band(std::string_view name) const {
  std::string available;
  for (const auto& b : bands_) {
    if (b.band == name)
      return b;
    available += (available.empty() ? "" : ", ") + b.band;
  }
  throw Error({.field = "band",
               .expected = "one of " + (available.empty() ? "(none)" : available),
               .got = "'" + std::string(name) + "'"},
              "the path model has no such band");
}

double PathModel::transmittance(std::string_view band_name, double range_m) const {
  if (!std::isfinite(range_m) || range_m < 0.0) {
    throw Error(
        {.field = "range_m", .expected = "a finite range ≥ 0 m", .got = std::to_string(range_m)},
        "invalid range for the path model");
  }
  const auto& b = band(band_name);
  return std::exp(range_m / b.reference_path_m * std::log(b.transmittance));
}

PathModel::AtRange PathModel::at_range(std::string_view band_name, double range_m) const {
  const auto& b = band(band_name);
  const double tau_s = transmittance(band_name, range_m);
  const double r = range_m / b.reference_path_m, q = std::log(b.transmittance);
  const double g = path_fraction(r, q);
  // (τ_s, P_s) = (τ_ref^r, P_ref g(r, q)): J = [[r τ_s / τ_ref, 0], [P_ref ∂g/∂q / τ_ref, g]].
  const double j11 = r * tau_s / b.transmittance,
               j21 = b.path_radiance * path_fraction_derivative(r, q) / b.transmittance, j22 = g;
  AtRange out;
  out.transmittance = tau_s;
  out.path_radiance = b.path_radiance * g;
  out.variance_transmittance = j11 * j11 * b.variance_transmittance;
  out.covariance = j11 * (j21 * b.variance_transmittance + j22 * b.covariance);
  out.variance_path_radiance = j21 * j21 * b.variance_transmittance +
                               2.0 * j21 * j22 * b.covariance +
                               j22 * j22 * b.variance_path_radiance;
  if (!std::isfinite(out.transmittance) || !std::isfinite(out.variance_path_radiance) ||
      !std::isfinite(out.covariance))
    throw Error({.field = "band '" + b.band + "'",
                 .expected = "a range the model's transmittance stays finite over",
                 .got = std::to_string(range_m) + " m"},
                "the path model overflowed");
  return out;
}

ApparentRadiance PathModel::apply(double radiance_zero_range, std::string_view band_name,
                                  double range_m, double sigma_zero_range) const {
  if (!std::isfinite(radiance_zero_range) || !std::isfinite(sigma_zero_range) ||
      sigma_zero_range < 0.0) {
    throw Error({.field = "radiance_zero_range", .expected = "a finite radiance and sigma ≥ 0"},
                "invalid radiance for the path model");
  }
  const auto& b = band(band_name);
  const double tau_s = transmittance(band_name, range_m);
  const double r = range_m / b.reference_path_m;
  const double q = std::log(b.transmittance);
  const double g = path_fraction(r, q);
  ApparentRadiance out;
  out.radiance = radiance_zero_range * tau_s + b.path_radiance * g;  // (M4.1')
  // J = ∂L/∂(τ_ref, P_ref); ∂/∂τ_ref = (∂/∂q) / τ_ref with ∂τ(s)/∂q = r τ(s).
  const double j_tau =
      (radiance_zero_range * r * tau_s + b.path_radiance * path_fraction_derivative(r, q)) /
      b.transmittance;
  const double j_p = g;
  const double variance = tau_s * tau_s * sigma_zero_range * sigma_zero_range +
                          j_tau * j_tau * b.variance_transmittance +
                          j_p * j_p * b.variance_path_radiance + 2.0 * j_tau * j_p * b.covariance;
  out.sigma = std::sqrt(std::max(0.0, variance));
  if (!std::isfinite(out.radiance) || !std::isfinite(out.sigma)) {
    throw Error({.field = "band '" + b.band + "'",
                 .expected = "a range the model's transmittance stays finite over",
                 .got = std::to_string(range_m) + " m"},
                "the path model overflowed");
  }
  return out;
}

nlohmann::json PathModel::to_json() const {
  nlohmann::json bands = nlohmann::json::array();
  for (const auto& b : bands_) {
    nlohmann::json j = {{"band", b.band},
                        {"reference_path_m", b.reference_path_m},
                        {"transmittance", b.transmittance},
                        {"sigma_transmittance", std::sqrt(b.variance_transmittance)},
                        {"path_radiance_w_m2_sr_nm", b.path_radiance},
                        {"sigma_path_radiance_w_m2_sr_nm", std::sqrt(b.variance_path_radiance)},
                        {"covariance_transmittance_path_radiance", b.covariance},
                        {"extinction_per_m", b.extinction_per_m},
                        {"sigma_extinction_per_m", b.sigma_extinction_per_m},
                        {"extinction_resolved", b.extinction_resolved}};
    if (b.extinction_resolved) {
      j["horizon_radiance_w_m2_sr_nm"] = b.horizon_radiance;
      j["sigma_horizon_radiance_w_m2_sr_nm"] = b.sigma_horizon_radiance;
    } else {
      j["horizon_radiance_w_m2_sr_nm"] = nullptr;
      j["note"] =
          "transmittance ≥ 1 within its error: extinction consistent with 0, "
          "horizon radiance undetermined";
    }
    bands.push_back(std::move(j));
  }
  return {{"source", source_},
          {"model",
           "L(s) = L0 exp(-beta s) + L_h (1 - exp(-beta s)) (Koschmieder 1924; "
           "Middleton 1952 §4)"},
          {"bands", bands}};
}

PathModel koschmieder_path_model(double visibility_m, double sigma_visibility_m,
                                 const std::vector<KoschmiederBand>& bands) {
  if (!std::isfinite(visibility_m) || !(visibility_m > 0.0)) {
    throw Error({.field = "visibility_m",
                 .expected = "a finite visibility > 0 m",
                 .got = std::to_string(visibility_m)},
                "invalid visibility for the Koschmieder model");
  }
  if (!std::isfinite(sigma_visibility_m) || sigma_visibility_m < 0.0) {
    throw Error({.field = "sigma_visibility_m",
                 .expected = "a finite uncertainty ≥ 0 m",
                 .got = std::to_string(sigma_visibility_m)},
                "invalid visibility uncertainty for the Koschmieder model");
  }
  if (bands.empty()) {
    throw Error({.field = "bands", .expected = "at least one band with its horizon radiance"},
                "the Koschmieder model needs its bands");
  }
  // Over s_ref = V: τ = exp(−3.912 s_ref / V) = e^{−3.912}; ∂τ/∂V = τ · 3.912 s_ref / V².
  const double tau = std::exp(-kKoschmiederContrast);
  const double dtau_dv = tau * kKoschmiederContrast / visibility_m;
  const double var_tau = dtau_dv * dtau_dv * sigma_visibility_m * sigma_visibility_m;
  std::vector<BandPathModel> models;
  for (const auto& b : bands) {
    if (!std::isfinite(b.horizon_radiance) || b.horizon_radiance < 0.0 ||
        !std::isfinite(b.sigma_horizon_radiance) || b.sigma_horizon_radiance < 0.0) {
      throw Error({.field = "band '" + b.band + "'",
                   .expected = "a finite horizon radiance ≥ 0 and sigma ≥ 0"},
                  "invalid horizon radiance for the Koschmieder model");
    }
    // P = L_h (1 − τ): ∂P/∂L_h = 1 − τ, ∂P/∂τ = −L_h; τ and L_h independent.
    const double var_p =
        (1.0 - tau) * (1.0 - tau) * b.sigma_horizon_radiance * b.sigma_horizon_radiance +
        b.horizon_radiance * b.horizon_radiance * var_tau;
    models.push_back(make_band_path_model(b.band, visibility_m, tau,
                                          b.horizon_radiance * (1.0 - tau), var_tau, var_p,
                                          -b.horizon_radiance * var_tau));
  }
  return PathModel("Koschmieder from a visibility of " + std::to_string(visibility_m) + " m",
                   std::move(models));
}

}  // namespace rv::composite
