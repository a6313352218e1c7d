// The virtual rig's two-stream skylight (two_stream.hpp): the closed form against a numerical
// integration of the same equations, energy conservation, the single-scattering limit, the
// stiff ends, and the world's two-stream sky against the IES daylight regression.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <limits>

#include "rv/core/error.hpp"
#include "rv/sim/atmosphere.hpp"
#include "rv/sim/two_stream.hpp"
#include "rv/sim/world.hpp"

using namespace rv::sim;

namespace {

// The delta-scaled two-stream equations integrated by RK4 in long double and solved by
// shooting (the problem is linear in the unknown upward flux at the top): an independent
// check of the closed-form amplitudes, not of the coefficients γ1…γ4.
TwoStreamFluxes shoot(const ScatteringLayer& layer, double mu0, double albedo) {
  using R = long double;
  const R g = layer.asymmetry, w = layer.single_scattering_albedo, f = g * g;
  const R ts = (1 - w * f) * layer.optical_depth;
  const R ws = std::min<R>((1 - f) * w / (1 - w * f), 1 - 1e-9L);
  const R gs = g / (1 + g), mu = mu0;
  const R g1 = (7 - ws * (4 + 3 * gs)) / 4, g2 = -(1 - ws * (4 - 3 * gs)) / 4;
  const R g3 = (2 - 3 * gs * mu) / 4, g4 = 1 - g3;
  const auto run = [&](R up0, R source) {
    std::array<R, 2> y{up0, 0};
    const auto rhs = [&](R t, const std::array<R, 2>& v) {
      const R s = source * std::exp(-t / mu);
      return std::array<R, 2>{g1 * v[0] - g2 * v[1] - ws * g3 * s,
                              g2 * v[0] - g1 * v[1] + ws * g4 * s};
    };
    const int steps = 20000;
    const R h = ts / steps;
    for (int i = 0; i < steps; ++i) {
      const R t = h * i;
      const auto k1 = rhs(t, y);
      const auto k2 = rhs(t + h / 2, {y[0] + h / 2 * k1[0], y[1] + h / 2 * k1[1]});
      const auto k3 = rhs(t + h / 2, {y[0] + h / 2 * k2[0], y[1] + h / 2 * k2[1]});
      const auto k4 = rhs(t + h, {y[0] + h * k3[0], y[1] + h * k3[1]});
      for (std::size_t j = 0; j < 2; ++j)
        y[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    return y;
  };
  const R beam = mu * std::exp(-ts / mu);
  const auto p = run(0, 1);  // the source, no upward flux at the top
  const auto h = run(1, 0);  // the homogeneous solution with unit upward flux at the top
  // Surface condition U = A (D + beam) on p + u0 h.
  const R u0 = (albedo * (p[1] + beam) - p[0]) / (h[0] - albedo * h[1]);
  TwoStreamFluxes out;
  out.direct_down_surface = static_cast<double>(mu * std::exp(-layer.optical_depth / mu));
  out.diffuse_down_surface = static_cast<double>(p[1] + u0 * h[1] + beam) - out.direct_down_surface;
  out.up_top = static_cast<double>(u0);
  return out;
}

}  // namespace

TEST_CASE("two-stream: the closed form agrees with a numerical integration of the equations") {
  struct Case {
    double tau, omega, g, mu0, albedo;
  };
  const Case cases[] = {{0.3, 1.0, 0.0, 0.8, 0.0},  {0.2, 0.97, 0.35, 0.5, 0.15},
                        {0.05, 0.9, 0.7, 0.2, 0.3}, {1.5, 0.95, 0.7, 0.7, 0.8},
                        {0.4, 0.5, 0.6, 0.05, 0.1}, {0.15, 0.99, 0.2, 1.0, 1.0}};
  for (const Case& c : cases) {
    CAPTURE(c.tau);
    CAPTURE(c.mu0);
    const ScatteringLayer layer{c.tau, c.omega, c.g};
    const TwoStreamFluxes closed = delta_eddington(layer, c.mu0, c.albedo);
    const TwoStreamFluxes numeric = shoot(layer, c.mu0, c.albedo);
    // RK4 with 2·10⁴ steps: its error is far below 1e-9 of the fluxes.
    CHECK(closed.diffuse_down_surface ==
          doctest::Approx(numeric.diffuse_down_surface).epsilon(1e-8));
    CHECK(closed.up_top == doctest::Approx(numeric.up_top).epsilon(1e-8));
  }
}

TEST_CASE("two-stream: a conservative layer conserves energy; a black one scatters nothing") {
  for (const double albedo : {0.0, 0.3, 1.0}) {
    for (const double mu0 : {1.0, 0.5, 0.1, 1.0 / 37.9}) {
      const TwoStreamFluxes f = delta_eddington({0.4, 1.0, 0.6}, mu0, albedo);
      // Absorbed by the surface = incident − reflected to space (ω = 1: the layer absorbs
      // nothing); 1e-7 covers the solver's ω ≤ 1 − 1e-9.
      const double down = f.direct_down_surface + f.diffuse_down_surface;
      CHECK(f.up_top + (1.0 - albedo) * down == doctest::Approx(mu0).epsilon(1e-7));
    }
  }
  const TwoStreamFluxes black = delta_eddington({0.4, 0.0, 0.0}, 0.6, 0.0);
  CHECK(black.diffuse_down_surface == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(black.up_top == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(black.direct_down_surface == doctest::Approx(0.6 * std::exp(-0.4 / 0.6)));
}

TEST_CASE("two-stream: a thin Rayleigh layer sends half of what it scatters down") {
  // Single scattering, isotropic in the forward/backward split (g = 0): of the scattered
  // μ0 · τ/μ0 half goes down (to first order in τ).
  const double tau = 1e-4;
  const TwoStreamFluxes f = delta_eddington(mixed_layer(tau, 0.0, 0.9, 0.7), 1.0, 0.0);
  CHECK(f.diffuse_down_surface == doctest::Approx(tau / 2).epsilon(2e-3));
  CHECK(f.up_top == doctest::Approx(tau / 2).epsilon(2e-3));
  // A forward-peaked aerosol sends most of it down.
  const TwoStreamFluxes a = delta_eddington(mixed_layer(0.0, tau, 1.0, 0.7), 1.0, 0.0);
  CHECK(a.diffuse_down_surface > 4.0 * a.up_top);
  CHECK(a.diffuse_down_surface + a.up_top == doctest::Approx(tau).epsilon(2e-3));
}

TEST_CASE("two-stream: stiff ends and the resonance stay finite; bad input is refused") {
  const TwoStreamFluxes deep = delta_eddington({1e3, 0.95, 0.7}, 1.0 / 37.9, 0.2);
  CHECK(std::isfinite(deep.diffuse_down_surface));
  CHECK(deep.diffuse_down_surface >= 0.0);
  CHECK(deep.diffuse_down_surface < 1e-12);
  CHECK(deep.direct_down_surface == 0.0);
  // 1/μ0 equal to the eigenvalue k: the particular solution's resonance.
  // (k > 1 needs an absorbing layer.)
  const ScatteringLayer layer{0.5, 0.2, 0.5};
  const double gs = 0.5 / 1.5, f = 0.25, ws = (1 - f) * 0.2 / (1 - 0.2 * f);
  const double g1 = (7 - ws * (4 + 3 * gs)) / 4, g2 = -(1 - ws * (4 - 3 * gs)) / 4;
  const double mu_resonant = 1.0 / std::sqrt(g1 * g1 - g2 * g2);
  REQUIRE(mu_resonant < 1.0);
  const double at = delta_eddington(layer, mu_resonant, 0.2).diffuse_down_surface;
  const double near = delta_eddington(layer, mu_resonant * (1 + 1e-4), 0.2).diffuse_down_surface;
  CHECK(std::isfinite(at));
  CHECK(at == doctest::Approx(near).epsilon(1e-3));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(delta_eddington({nan, 1, 0}, 0.5, 0.2), doctest::Contains("optical_depth"),
                       rv::Error);
  CHECK_THROWS_WITH_AS(delta_eddington({0.1, 1, 0}, 0.0, 0.2), doctest::Contains("mu0"), rv::Error);
  CHECK_THROWS_WITH_AS(delta_eddington({0.1, 1.1, 0}, 0.5, 0.2),
                       doctest::Contains("single_scattering_albedo"), rv::Error);
  CHECK_THROWS_WITH_AS(delta_eddington({0.1, 1, 0}, 0.5, -0.1), doctest::Contains("surface_albedo"),
                       rv::Error);
}

TEST_CASE(
    "world: the two-stream sky is tied to the aerosol, blue, and near the IES daylight level") {
  WorldConfig c;
  c.sky_scale = SkyScale::two_stream;
  const World clear(c);
  c.atmosphere.angstrom_beta = 0.15;
  const World hazy(c);
  const auto d = clear.diffuse_horizontal_irradiance();
  // More aerosol, more diffuse light (a sun at 45°, τ_500 0.12 → 0.37).
  CHECK(hazy.diffuse_horizontal_irradiance().value_at(550) > 1.5 * d.value_at(550));
  // Rayleigh makes the clear sky blue relative to the sun.
  const auto b = clear.direct_normal_irradiance();
  CHECK(d.value_at(450) / b.value_at(450) > 2.0 * d.value_at(650) / b.value_at(650));
  // The IES RP-21 clear-sky regression (an independent, empirical figure) at 45°:
  // 0.8 + 15.5 sqrt(sin 45°) = 13.8 klx; a physical sky of τ_500 0.12 should be within 30 %.
  const double lux = clear.truth_json()["sky"]["diffuse_horizontal_illuminance_lx"];
  MESSAGE("two-stream diffuse illuminance at 45 deg: " << lux << " lx");
  CHECK(lux == doctest::Approx(13834.0).epsilon(0.3));
  // Twilight: the IES regression and its colours; finite.
  c.sun_direction_enu = {0.0, -1.0, -0.05};
  const World twilight(c);
  CHECK(twilight.diffuse_horizontal_irradiance().value_at(550) > 0.0);
  CHECK(twilight.direct_normal_irradiance().value_at(550) == 0.0);
}
