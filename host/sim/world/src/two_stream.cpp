// Delta-Eddington two-stream fluxes for a homogeneous layer (see two_stream.hpp for the
// equations and their sources). The homogeneous solutions are the eigenvectors of
// [[γ1, −γ2], [γ2, −γ1]] for ±k, k = sqrt(γ1² − γ2²): [γ1 + k, γ2] (growing, written as
// e^{k(τ − τ*)} so nothing overflows) and [γ2, γ1 + k] (decaying, e^{−kτ}); the particular
// solution is C e^{−τ/μ0}. The two boundary conditions (no diffuse light entering the top,
// a Lambertian surface reflecting its total downward flux) fix the two amplitudes.
#include "rv/sim/two_stream.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rv/core/error.hpp"

namespace rv::sim {
namespace {

void require(bool ok, const char* field, const char* expected, double got) {
  if (!ok) {
    throw Error({.field = field, .expected = expected, .got = std::to_string(got)},
                "two-stream layer");
  }
}

constexpr double kMaxSingleScatteringAlbedo = 1.0 - 1e-9;

}  // namespace

ScatteringLayer mixed_layer(double rayleigh_optical_depth, double aerosol_optical_depth,
                            double aerosol_single_scattering_albedo, double aerosol_asymmetry) {
  require(std::isfinite(rayleigh_optical_depth) && rayleigh_optical_depth >= 0.0,
          "rayleigh_optical_depth", ">= 0", rayleigh_optical_depth);
  require(std::isfinite(aerosol_optical_depth) && aerosol_optical_depth >= 0.0,
          "aerosol_optical_depth", ">= 0", aerosol_optical_depth);
  ScatteringLayer layer;
  layer.optical_depth = rayleigh_optical_depth + aerosol_optical_depth;
  const double scattering =
      rayleigh_optical_depth + aerosol_single_scattering_albedo * aerosol_optical_depth;
  if (layer.optical_depth > 0.0) {
    layer.single_scattering_albedo = scattering / layer.optical_depth;
    layer.asymmetry = scattering > 0.0 ? aerosol_single_scattering_albedo * aerosol_optical_depth *
                                             aerosol_asymmetry / scattering
                                       : 0.0;
  }
  return layer;
}

TwoStreamFluxes delta_eddington(const ScatteringLayer& layer, double mu0, double surface_albedo) {
  require(std::isfinite(layer.optical_depth) && layer.optical_depth >= 0.0 &&
              layer.optical_depth <= 1e3,
          "optical_depth", "0 ... 1e3", layer.optical_depth);
  require(layer.single_scattering_albedo >= 0.0 && layer.single_scattering_albedo <= 1.0,
          "single_scattering_albedo", "0 ... 1", layer.single_scattering_albedo);
  require(layer.asymmetry >= 0.0 && layer.asymmetry < 1.0, "asymmetry", "0 ... < 1",
          layer.asymmetry);
  require(mu0 > 0.0 && mu0 <= 1.0, "mu0", "a cosine in (0, 1]", mu0);
  require(surface_albedo >= 0.0 && surface_albedo <= 1.0, "surface_albedo", "0 ... 1",
          surface_albedo);

  TwoStreamFluxes out;
  const double tau = layer.optical_depth;
  out.direct_down_surface = mu0 * std::exp(-tau / mu0);

  // Delta scaling (Joseph et al. 1976).
  const double g = layer.asymmetry;
  const double w = layer.single_scattering_albedo;
  const double f = g * g;
  const double ts = (1.0 - w * f) * tau;
  const double ws = std::min((1.0 - f) * w / (1.0 - w * f), kMaxSingleScatteringAlbedo);
  const double gs = g / (1.0 + g);
  // A beam cosine at the resonance 1/μ0 = k makes the particular solution singular; a shift
  // of one part in 1e7 moves the fluxes by as little (the test compares 1e-4 away: 1e-3).
  double mu = mu0;

  const double g1 = (7.0 - ws * (4.0 + 3.0 * gs)) / 4.0;
  const double g2 = -(1.0 - ws * (4.0 - 3.0 * gs)) / 4.0;
  const double k = std::sqrt(std::max(g1 * g1 - g2 * g2, 0.0));
  if (std::abs(1.0 / mu - k) < 1e-6 * k)
    mu *= 1.0 + 1e-7;
  const double g3 = (2.0 - 3.0 * gs * mu) / 4.0;
  const double g4 = 1.0 - g3;

  // Particular solution C e^{−τ/μ}.
  const double inv_mu = 1.0 / mu;
  const double det = inv_mu * inv_mu - k * k;
  const double c_up = ws * (g3 * (inv_mu - g1) - g2 * g4) / det;
  const double c_down = -ws * (g4 * (g1 + inv_mu) + g2 * g3) / det;

  const double e_beam = std::exp(-ts * inv_mu);  // the scaled beam at the surface
  const double e_k = std::exp(-k * ts);
  const double a_plus = g1 + k;  // component of the modes' eigenvectors
  const double a = surface_albedo;
  // Top (τ = 0): D = 0:   α γ2 e^{−kτ*} + β (γ1 + k) = −C↓.
  // Surface: U = A (D + μ e^{−τ*/μ}):
  //   α [(γ1 + k) − A γ2] + β e^{−kτ*} [γ2 − A (γ1 + k)] = e^{−τ*/μ} [A (C↓ + μ) − C↑].
  const double m11 = g2 * e_k, m12 = a_plus, r1 = -c_down;
  const double m21 = a_plus - a * g2, m22 = e_k * (g2 - a * a_plus);
  const double r2 = e_beam * (a * (c_down + mu) - c_up);
  const double d = m11 * m22 - m12 * m21;
  if (!(std::abs(d) > 0.0) || !std::isfinite(d)) {
    throw Error("two-stream layer: the boundary conditions are singular (τ " + std::to_string(tau) +
                ", ω " + std::to_string(w) + ")");
  }
  const double alpha = (r1 * m22 - m12 * r2) / d;
  const double beta = (m11 * r2 - r1 * m21) / d;

  const double diffuse_down = alpha * g2 + beta * a_plus * e_k + c_down * e_beam;
  const double up_top = alpha * a_plus * e_k + beta * g2 + c_up;
  // The delta-scaled beam carries the forward peak; what it has beyond the true beam is
  // diffuse light at the surface.
  out.diffuse_down_surface = std::max(diffuse_down + mu * e_beam - out.direct_down_surface, 0.0);
  out.up_top = std::max(up_top, 0.0);
  if (!std::isfinite(out.diffuse_down_surface) || !std::isfinite(out.up_top)) {
    throw Error("two-stream layer: the fluxes are not finite (τ " + std::to_string(tau) + ")");
  }
  return out;
}

}  // namespace rv::sim
