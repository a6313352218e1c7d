#include "rv/lwir/clear_sky_angular.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "rv/core/error.hpp"

namespace rv::lwir {
namespace {

// m = L₀ (1 − q^{1/μ}), q = 1 − ε. Computed as −L₀ expm1(log(q)/μ) so that a thin sky
// (ε → 0) near the zenith keeps its digits.
double model(double l0, double eps, double mu) {
  return -l0 * std::expm1(std::log1p(-eps) / mu);
}

struct Normal {
  double a00 = 0, a01 = 0, a11 = 0, b0 = 0, b1 = 0, cost = 0;
};

// Normal equations in (L₀, s) with ε = 1 / (1 + e^{−s}).
Normal normal_equations(const std::vector<ClearSkySample>& samples, double l0, double s) {
  const double eps = 1.0 / (1.0 + std::exp(-s));
  Normal n;
  for (const auto& p : samples) {
    const double mu = std::cos(p.zenith_rad);
    const double r = p.radiance - model(l0, eps, mu);
    const double qpow = std::exp(std::log1p(-eps) / mu);  // q^{1/μ}
    const double d_l0 = 1.0 - qpow;
    // ∂m/∂ε = L₀ (1/μ) q^{1/μ − 1}; ∂ε/∂s = ε (1 − ε)
    const double d_s = l0 / mu * qpow / (1.0 - eps) * eps * (1.0 - eps);
    n.a00 += p.weight * d_l0 * d_l0;
    n.a01 += p.weight * d_l0 * d_s;
    n.a11 += p.weight * d_s * d_s;
    n.b0 += p.weight * d_l0 * r;
    n.b1 += p.weight * d_s * r;
    n.cost += p.weight * r * r;
  }
  return n;
}

}  // namespace

double ClearSkyFit::radiance_at(double zenith_rad) const noexcept {
  return model(l0, zenith_emissivity,
               std::cos(std::min(zenith_rad, 0.5 * std::numbers::pi - 1e-9)));
}

ClearSkyFit fit_clear_sky(const std::vector<ClearSkySample>& samples) {
  const auto fail = [](const std::string& why) {
    throw Error(
        {.field = "zenith fill", .expected = "a clear sky measured over a range of elevations"},
        "cannot fit the clear-sky angular model: " + why);
  };
  if (samples.size() < 8)
    fail(std::to_string(samples.size()) + " sky samples (need 8)");
  double lo = 10, hi = -10, wsum = 0;
  for (const auto& p : samples) {
    if (!(p.zenith_rad >= 0 && p.zenith_rad < 0.5 * std::numbers::pi) ||
        !std::isfinite(p.radiance) || !(p.weight > 0))
      fail("a sample below the horizon, non-finite or without weight");
    lo = std::min(lo, p.zenith_rad);
    hi = std::max(hi, p.zenith_rad);
    wsum += p.weight;
  }
  if (hi - lo < 2.0 * std::numbers::pi / 180.0)
    fail("all samples within 2 deg of one zenith angle");
  // A clear sky darkens towards the zenith (shorter path); one that brightens is cloud or
  // not sky at all, and extrapolating the model to the zenith would invent numbers.
  {
    double near_w = 0, near_l = 0, far_w = 0, far_l = 0;
    const double split_lo = lo + (hi - lo) / 3, split_hi = hi - (hi - lo) / 3;
    for (const auto& p : samples) {
      if (p.zenith_rad <= split_lo)
        near_w += p.weight, near_l += p.weight * p.radiance;
      if (p.zenith_rad >= split_hi)
        far_w += p.weight, far_l += p.weight * p.radiance;
    }
    if (near_w > 0 && far_w > 0 && near_l / near_w > far_l / far_w)
      fail("the sky is brighter towards the zenith than lower down (cloud?), not a clear sky");
  }
  // Start: the ε on a grid whose linear best L₀ fits best.
  double best_cost = INFINITY, l0 = 0, s = 0;
  for (int k = 1; k < 40; ++k) {
    const double eps = k / 40.0;
    double num = 0, den = 0;
    for (const auto& p : samples) {
      const double g = model(1.0, eps, std::cos(p.zenith_rad));
      num += p.weight * g * p.radiance;
      den += p.weight * g * g;
    }
    const double l = num / den;
    double cost = 0;
    for (const auto& p : samples)
      cost += p.weight * std::pow(p.radiance - l * model(1.0, eps, std::cos(p.zenith_rad)), 2);
    if (l > 0 && cost < best_cost) {
      best_cost = cost;
      l0 = l;
      s = std::log(eps / (1 - eps));
    }
  }
  if (!(l0 > 0))
    fail("no positive blackbody radiance fits (a sky brighter at the zenith than at the horizon?)");
  // Levenberg–Marquardt in (L₀, s).
  double lambda = 1e-3;
  Normal n = normal_equations(samples, l0, s);
  for (int it = 0; it < 100; ++it) {
    const double a00 = n.a00 * (1 + lambda), a11 = n.a11 * (1 + lambda),
                 det = a00 * a11 - n.a01 * n.a01;
    if (!(std::abs(det) > 0))
      break;
    const double d0 = (a11 * n.b0 - n.a01 * n.b1) / det, d1 = (a00 * n.b1 - n.a01 * n.b0) / det;
    const Normal trial = normal_equations(samples, l0 + d0, s + d1);
    if (l0 + d0 > 0 && trial.cost < n.cost) {
      const bool done = std::abs(d0) < 1e-12 * l0 && std::abs(d1) < 1e-10;
      l0 += d0;
      s += d1;
      n = trial;
      lambda = std::max(lambda / 10, 1e-12);
      if (done)
        break;
    } else {
      lambda *= 10;
      if (lambda > 1e12)
        break;
    }
  }
  const double eps = 1.0 / (1.0 + std::exp(-s));
  if (!(eps > 1e-6 && eps < 1 - 1e-6) || !std::isfinite(l0))
    fail("the fit left the physical range (0 < emissivity < 1)");
  ClearSkyFit fit;
  fit.l0 = l0;
  fit.zenith_emissivity = eps;
  fit.samples = samples.size();
  fit.rms_residual = std::sqrt(n.cost / wsum);
  const double det = n.a00 * n.a11 - n.a01 * n.a01;
  // Covariance σ̂² (JᵀWJ)⁻¹ with var(r_i) = σ²/w_i and σ̂² = cost / (n − 2).
  const double scale = n.cost / (static_cast<double>(samples.size()) - 2.0);
  fit.l0_sigma = std::sqrt(std::max(0.0, n.a11 / det * scale));
  fit.zenith_emissivity_sigma = eps * (1 - eps) * std::sqrt(std::max(0.0, n.a00 / det * scale));
  return fit;
}

}  // namespace rv::lwir
