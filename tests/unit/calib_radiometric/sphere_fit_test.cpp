// The sphere fit against the virtual rig's truth (issue 6 accuracy targets), on 96 × 64
// frames simulated in memory: responsivity within 0.2 %, shutter table within 0.1 %,
// vignetting within 0.3 % rms, and uncertainties that are calibrated (z-scores of O(1)).
#include <doctest/doctest.h>

#include <cmath>

#include "rv/calib/sphere_fit.hpp"
#include "rv/sim/sensor_response.hpp"
#include "sphere_sim.hpp"

namespace {

using rv::calib::fit_sphere;
using rv::calib::SphereFitResult;

double gauge_exposure(const SphereFitResult& r) {
  for (const auto& s : r.shutter)
    if (s.ratio.note.rfind("gauge", 0) == 0)
      return s.nominal_s;
  return 0.0;
}

double vignetting_rms_error(const SphereFitResult& r, const rv::test::SphereSim& sim,
                            std::size_t c) {
  const auto& v = r.channels[c].vignetting;
  double sum = 0.0;
  int n = 0;
  for (int y = 0; y < static_cast<int>(r.height); ++y)
    for (int x = 0; x < static_cast<int>(r.width); ++x) {
      const double truth = rv::sim::vignetting_factor(sim.params, static_cast<int>(r.width),
                                                      static_cast<int>(r.height), x, y);
      const double fitted = v.at(x + 0.5, y + 0.5);  // the fit's pixel centres are at +0.5
      sum += std::pow(fitted / truth - 1.0, 2);
      ++n;
    }
  return std::sqrt(sum / n);
}

}  // namespace

TEST_CASE("sphere fit recovers responsivity, shutter table and vignetting of the virtual rig") {
  const rv::test::SphereSimSetup setup;
  const auto sim = rv::test::simulate_sphere_series(setup, rv::test::test_sensor(1));
  const SphereFitResult r = fit_sphere(sim.frames, sim.band_radiance, {.block_px = 8});
  CHECK(r.unidentifiable.empty());
  const double g = rv::test::gauge_ratio(sim, gauge_exposure(r));
  CHECK(gauge_exposure(r) == doctest::Approx(0.25));
  for (std::size_t c = 0; c < 3; ++c) {
    INFO("channel " << r.channels[c].channel);
    const auto& e = r.channels[c].responsivity;
    REQUIRE(e.value);
    const double truth = sim.responsivity_true[c] * g;
    // Target (issue 6): within 0.2 % of the truth.
    CHECK(std::abs(*e.value / truth - 1.0) < 2e-3);
    CHECK(e.sigma > 0.0);
    CHECK(e.sigma / *e.value < 2e-3);
    // Black level: the sim's 128 DN; σ of a mean over thousands of dark photosites ≪ 0.1 DN.
    CHECK(*r.channels[c].black_level_dn.value == doctest::Approx(128.0).epsilon(1e-3));
    // Vignetting model against the simulator's cos⁴ × polynomial: < 0.3 % rms.
    CHECK(vignetting_rms_error(r, sim, c) < 3e-3);
    // Some blocks saturate at the brighter settings: they are masked, not fitted.
    CHECK(r.channels[c].blocks_saturated > 0);
  }
  // Shutter table relative to the gauge (1/4 s): within 0.1 %.
  for (std::size_t k = 0; k < r.shutter.size(); ++k) {
    const double truth = sim.actual_over_nominal[k] / g;
    REQUIRE(r.shutter[k].ratio.value);
    INFO("speed " << r.shutter[k].nominal_s);
    CHECK(std::abs(*r.shutter[k].ratio.value / truth - 1.0) < 1e-3);
  }
  CHECK(r.reduced_chi_square > 0.5);
  CHECK(r.reduced_chi_square < 2.0);
  CHECK(!r.trace.empty());
  CHECK(r.trace.back().cost <= r.trace.front().cost);
}

TEST_CASE("sphere fit uncertainties are calibrated over trials (z-scores of order 1)") {
  // 8 seeded trials × 3 colours of responsivity and 4 shutter ratios: the rms z-score of a
  // calibrated σ is 1; with 24 (resp. 32) z values its 95 % range is about 0.7–1.3. We ask for
  // 0.5–1.6 so that the test is stable yet fails for σ off by a factor of two.
  rv::test::SphereSimSetup setup;
  setup.width = 64;
  setup.height = 48;
  setup.frames_per_step = 1;
  double z2_r = 0.0, z2_t = 0.0;
  int n_r = 0, n_t = 0;
  for (std::uint64_t trial = 1; trial <= 8; ++trial) {
    setup.seed = trial * 31;
    const auto sim = rv::test::simulate_sphere_series(setup, rv::test::test_sensor(trial + 100));
    const SphereFitResult r = fit_sphere(sim.frames, sim.band_radiance, {.block_px = 8});
    const double g = rv::test::gauge_ratio(sim, gauge_exposure(r));
    for (std::size_t c = 0; c < 3; ++c) {
      const auto& e = r.channels[c].responsivity;
      z2_r += std::pow((*e.value - sim.responsivity_true[c] * g) / e.sigma, 2);
      ++n_r;
    }
    for (std::size_t k = 0; k + 1 < r.shutter.size(); ++k) {
      const auto& e = r.shutter[k].ratio;
      z2_t += std::pow((*e.value - sim.actual_over_nominal[k] / g) / e.sigma, 2);
      ++n_t;
    }
  }
  const double rms_r = std::sqrt(z2_r / n_r), rms_t = std::sqrt(z2_t / n_t);
  MESSAGE("rms z: responsivity " << rms_r << ", shutter " << rms_t);
  CHECK(rms_r > 0.5);
  CHECK(rms_r < 1.6);
  CHECK(rms_t > 0.5);
  CHECK(rms_t < 1.6);
}

TEST_CASE("sphere fit uncertainties with a held parameter (no dark frames) are calibrated too") {
  // Without dark frames the dark current is held by a Ceres SubsetManifold, so the Jacobian
  // has fewer columns than the ambient parameters; the cluster sandwich must be formed in the
  // same (tangent) space as the bread. Misaligned, it made σ(R) 280 % against an error of
  // 0.2 %. Two settings at two speeds, 8 trials: rms z of R and of the black level 0.5–1.6 as
  // above (24 values each).
  rv::test::SphereSimSetup setup;
  setup.width = 64;
  setup.height = 48;
  setup.frames_per_step = 1;
  setup.settings = 2;
  setup.level_step = 0.5;
  setup.first_level_fraction = 0.8;
  setup.exposures_s = {1.0 / 125, 1.0 / 60};
  setup.dark_frames = false;
  double z2_r = 0.0, z2_b = 0.0;
  int n = 0;
  for (std::uint64_t trial = 1; trial <= 8; ++trial) {
    setup.seed = trial * 37;
    const auto params = rv::test::test_sensor(trial + 200);
    const auto sim = rv::test::simulate_sphere_series(setup, params);
    const SphereFitResult r = fit_sphere(sim.frames, sim.band_radiance, {.block_px = 8});
    const double g = rv::test::gauge_ratio(sim, gauge_exposure(r));
    for (std::size_t c = 0; c < 3; ++c) {
      const auto& e = r.channels[c].responsivity;
      const auto& b = r.channels[c].black_level_dn;
      REQUIRE(e.value);
      REQUIRE(b.value);
      z2_r += std::pow((*e.value - sim.responsivity_true[c] * g) / e.sigma, 2);
      z2_b += std::pow((*b.value - params.black_level_dn) / std::max(b.sigma, 1e-9), 2);
      ++n;
    }
  }
  const double rms_r = std::sqrt(z2_r / n), rms_b = std::sqrt(z2_b / n);
  MESSAGE("no darks, rms z: responsivity " << rms_r << ", black level " << rms_b);
  CHECK(rms_r > 0.5);
  CHECK(rms_r < 1.6);
  CHECK(rms_b < 1.6);
}
