// Extreme cases of the sphere fit: one exposure time (unidentifiable parameters named, not
// numbers), exposure times from 1/8000 s to 30 s, hot pixels, dark frames whose
// black-subtracted values are zero or negative, bad input.
#include <doctest/doctest.h>

#include <limits>

#include <algorithm>
#include <cmath>
#include <string>

#include "rv/calib/sphere_fit.hpp"
#include "rv/core/error.hpp"
#include "sphere_sim.hpp"

namespace {

bool mentions(const std::vector<std::string>& list, const std::string& what) {
  return std::any_of(list.begin(), list.end(),
                     [&](const std::string& s) { return s.find(what) != std::string::npos; });
}

}  // namespace

TEST_CASE("one exposure time: the shutter table and dark current are reported unidentifiable") {
  rv::test::SphereSimSetup setup;
  setup.exposures_s = {1.0 / 60};
  setup.level_step = 0.5;  // dimmer settings: nothing saturates
  setup.first_level_fraction = 0.8;
  const auto sim = rv::test::simulate_sphere_series(setup, rv::test::test_sensor(3));
  const auto r = rv::calib::fit_sphere(sim.frames, sim.band_radiance, {.block_px = 8});
  CHECK(mentions(r.unidentifiable, "shutter table"));
  CHECK(mentions(r.unidentifiable, "dark current"));
  for (const auto& c : r.channels) {
    CHECK_FALSE(c.dark_current_dn_per_s.value);
    CHECK(!c.dark_current_dn_per_s.note.empty());
    REQUIRE(c.responsivity.value);  // still defined: in the gauge of the only speed
  }
  REQUIRE(r.shutter.size() == 1);
  CHECK(*r.shutter[0].ratio.value == 1.0);
  // With one speed the gauge is that speed: R within 0.2 % of the truth in that gauge.
  for (std::size_t c = 0; c < 3; ++c)
    CHECK(std::abs(*r.channels[c].responsivity.value /
                       (sim.responsivity_true[c] * sim.actual_over_nominal[0]) -
                   1.0) < 2e-3);
}

TEST_CASE(
    "exposure times from 1/8000 s to 30 s: shutter table within 0.1 %, dark current from 30 s "
    "darks") {
  rv::test::SphereSimSetup setup;
  setup.width = 64;
  setup.height = 48;
  setup.exposures_s = {1.0 / 8000, 1.0 / 4000, 1.0 / 2000, 1.0 / 1000, 1.0 / 500,
                       1.0 / 250,  1.0 / 125,  1.0 / 60,   1.0 / 30,   1.0 / 15,
                       1.0 / 8,    1.0 / 4,    1.0 / 2,    1.0,        2.0,
                       4.0,        8.0,        15.0,       30.0};
  setup.frames_per_step = 1;
  setup.settings = 7;
  setup.level_step = 8.0;  // 3 stops per setting: each speed sees 1–2 settings in range
  auto params = rv::test::test_sensor(5);
  params.dark_current_e_per_s = 20.0;  // 600 e at 30 s: measurable
  const auto sim = rv::test::simulate_sphere_series(setup, params);
  const auto r = rv::calib::fit_sphere(sim.frames, sim.band_radiance, {.block_px = 8});
  CHECK(r.unidentifiable.empty());
  REQUIRE(r.shutter.size() == 19);
  const double g = sim.actual_over_nominal.back();
  for (std::size_t k = 0; k < r.shutter.size(); ++k) {
    INFO("speed " << r.shutter[k].nominal_s << " s");
    REQUIRE(r.shutter[k].ratio.value);
    CHECK(std::abs(*r.shutter[k].ratio.value / (sim.actual_over_nominal[k] / g) - 1.0) < 1e-3);
  }
  const double dark_dn_per_s = 20.0 / params.gain_e_per_dn;
  for (std::size_t ci = 0; ci < 3; ++ci) {
    const auto& c = r.channels[ci];
    REQUIRE(c.dark_current_dn_per_s.value);
    CHECK(std::abs(*c.dark_current_dn_per_s.value - dark_dn_per_s) <
          4.0 * c.dark_current_dn_per_s.sigma + 1e-3);
    // One 64 × 48 frame per step (not the default series): within 4σ and 0.5 %.
    const double truth = sim.responsivity_true[ci] * g;
    CHECK(std::abs(*c.responsivity.value - truth) < 4.0 * c.responsivity.sigma);
    CHECK(std::abs(*c.responsivity.value / truth - 1.0) < 5e-3);
  }
}

TEST_CASE("hot pixels are down-weighted by the robust loss") {
  rv::test::SphereSimSetup setup;
  setup.hot_pixels = 12;
  setup.hot_pixel_dn_per_s = 4000.0;
  const auto sim = rv::test::simulate_sphere_series(setup, rv::test::test_sensor(7));
  const auto r = rv::calib::fit_sphere(sim.frames, sim.band_radiance, {.block_px = 8});
  const double g = sim.actual_over_nominal.back();
  std::size_t downweighted = 0;
  for (std::size_t c = 0; c < 3; ++c) {
    downweighted += r.channels[c].blocks_downweighted;
    CHECK(std::abs(*r.channels[c].responsivity.value / (sim.responsivity_true[c] * g) - 1.0) <
          2e-3);
  }
  CHECK(downweighted > 0);
}

TEST_CASE("bad series input is refused with a clear error") {
  rv::test::SphereSimSetup setup;
  setup.settings = 1;
  setup.exposures_s = {1.0 / 60, 1.0 / 15};
  auto sim = rv::test::simulate_sphere_series(setup, rv::test::test_sensor(9));
  // A frame naming a setting the certificate does not have.
  auto frames = sim.frames;
  frames[0].setting = 5;
  CHECK_THROWS_AS(rv::calib::fit_sphere(frames, sim.band_radiance), rv::Error);
  // Dark frames only.
  std::vector<rv::calib::SphereFrame> dark;
  for (const auto& f : sim.frames)
    if (f.setting < 0)
      dark.push_back(f);
  CHECK_THROWS_WITH_AS(rv::calib::fit_sphere(dark, sim.band_radiance),
                       doctest::Contains("no usable lit block"), rv::Error);
  // Odd block size.
  CHECK_THROWS_AS(rv::calib::fit_sphere(sim.frames, sim.band_radiance, {.block_px = 7}), rv::Error);
  // A non-positive band radiance, and a NaN one.
  auto bad = sim.band_radiance;
  bad[0][1] = 0.0;
  CHECK_THROWS_AS(rv::calib::fit_sphere(sim.frames, bad), rv::Error);
  bad[0][1] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(rv::calib::fit_sphere(sim.frames, bad), rv::Error);
  // Every lit frame saturated (degeneracy suite, issue 22): a named refusal, not a fit.
  rv::test::SphereSimSetup bright = setup;
  bright.first_level_fraction = 20.0;  // the shortest exposure of the dimmest setting clips
  const auto clipped = rv::test::simulate_sphere_series(bright, rv::test::test_sensor(9));
  CHECK_THROWS_WITH_AS(rv::calib::fit_sphere(clipped.frames, clipped.band_radiance),
                       doctest::Contains("saturated"), rv::Error);
}

TEST_CASE(
    "one source setting at many speeds: the non-linearity is reported unidentifiable, the shutter "
    "table is not") {
  // Within one setting every speed's actual time absorbs a signal-dependent response, so the
  // non-linearity must be held at 0 and named, not fitted with a ballooning σ.
  rv::test::SphereSimSetup setup;
  setup.settings = 1;
  setup.first_level_fraction = 0.6;  // nothing near saturation: the sim is linear there
  const auto sim = rv::test::simulate_sphere_series(setup, rv::test::test_sensor(5));
  const auto r = rv::calib::fit_sphere(sim.frames, sim.band_radiance, {.block_px = 8});
  REQUIRE(r.unidentifiable.size() == 1);  // the non-linearity and nothing else
  CHECK(mentions(r.unidentifiable, "non-linearity"));
  for (const auto& c : r.channels)
    CHECK_FALSE(c.nonlinearity.value);
  double gauge = 0.0;
  for (const auto& s : r.shutter)
    if (s.ratio.note.rfind("gauge", 0) == 0)
      gauge = s.nominal_s;
  const double g = rv::test::gauge_ratio(sim, gauge);
  REQUIRE(r.shutter.size() == setup.exposures_s.size());
  for (std::size_t k = 0; k < r.shutter.size(); ++k) {
    REQUIRE(r.shutter[k].ratio.value);
    INFO("speed " << r.shutter[k].nominal_s);
    // Target (issue 6): shutter ratios within 0.1 %, and within 4σ. σ is not inflated by a
    // degenerate non-linearity: below 0.1 % wherever the signal is 1/60 of the span or more
    // (at 1/1000 s it is ~10 DN, so shot and read noise alone give ~0.2 %).
    const double truth = sim.actual_over_nominal[k] / g;
    CHECK(std::abs(*r.shutter[k].ratio.value / truth - 1.0) < 1e-3);
    CHECK(std::abs(*r.shutter[k].ratio.value - truth) <=
          4.0 * r.shutter[k].ratio.sigma);  // gauge: 0 <= 0
    if (r.shutter[k].nominal_s >= 1.0 / 250)
      CHECK(r.shutter[k].ratio.sigma < 1e-3);
  }
}

TEST_CASE("two source settings at one speed: the non-linearity is fitted") {
  rv::test::SphereSimSetup setup;
  setup.settings = 2;
  setup.exposures_s = {1.0 / 60};
  setup.level_step = 0.5;
  setup.first_level_fraction = 0.8;
  const auto sim = rv::test::simulate_sphere_series(setup, rv::test::test_sensor(6));
  const auto r = rv::calib::fit_sphere(sim.frames, sim.band_radiance, {.block_px = 8});
  CHECK_FALSE(mentions(r.unidentifiable, "non-linearity"));
  for (const auto& c : r.channels)
    CHECK(c.nonlinearity.value);
}

TEST_CASE(
    "one level, one exposure, no darks: the black level is named unidentifiable, not a confident "
    "wrong number") {
  // Only the vignetting's spread of signal separates the black level from the responsivity
  // here (issue 22: 129.960 ± 7.9e-5 DN against a truth of 128). It must be held and named.
  rv::test::SphereSimSetup setup;
  setup.settings = 1;
  setup.exposures_s = {1.0 / 60};
  setup.dark_frames = false;
  setup.first_level_fraction = 0.5;
  const auto params = rv::test::test_sensor(11);
  const auto sim = rv::test::simulate_sphere_series(setup, params);
  const auto r = rv::calib::fit_sphere(sim.frames, sim.band_radiance, {.block_px = 8});
  CHECK(mentions(r.unidentifiable, "black level:"));
  CHECK(mentions(r.unidentifiable, "non-linearity"));
  CHECK(mentions(r.unidentifiable, "shutter table"));
  for (std::size_t c = 0; c < 3; ++c) {
    const auto& ch = r.channels[c];
    CHECK_FALSE(ch.black_level_dn.value);
    CHECK(ch.black_level_dn.note.find("unidentifiable") != std::string::npos);
    // Conditional on the stated black level (the sim states the true one): the responsivity
    // is right within its σ, and that σ is not the pseudo-inverse's.
    REQUIRE(ch.responsivity.value);
    const double truth = sim.responsivity_true[c] * sim.actual_over_nominal[0];
    INFO("channel " << c << ": " << *ch.responsivity.value << " ± " << ch.responsivity.sigma
                    << ", truth " << truth);
    CHECK(std::abs(*ch.responsivity.value - truth) < 4.0 * ch.responsivity.sigma);
    CHECK(ch.responsivity.sigma / truth < 5e-3);
  }
  // Nothing rank-deficient is left in the fit: every free parameter is identified.
  CHECK(r.warnings.empty());
}

TEST_CASE(
    "two levels at one exposure, no darks: black level fitted, the non-linearity named "
    "unidentifiable") {
  // Two signal levels and a free black level leave a quadratic term to the vignetting's spread
  // alone (issue 22: β −0.17 ± 5.6 and a responsivity σ of 11 % against an error of 0.1 %).
  rv::test::SphereSimSetup setup;
  setup.settings = 2;
  setup.exposures_s = {1.0 / 60};
  setup.dark_frames = false;
  setup.level_step = 0.5;
  setup.first_level_fraction = 0.8;
  const auto params = rv::test::test_sensor(12);
  const auto sim = rv::test::simulate_sphere_series(setup, params);
  const auto r = rv::calib::fit_sphere(sim.frames, sim.band_radiance, {.block_px = 8});
  CHECK(mentions(r.unidentifiable, "non-linearity"));
  CHECK_FALSE(mentions(r.unidentifiable, "black level:"));
  for (const auto& w : r.warnings)
    MESSAGE(w);
  for (std::size_t c = 0; c < 3; ++c) {
    const auto& ch = r.channels[c];
    CHECK_FALSE(ch.nonlinearity.value);
    REQUIRE(ch.black_level_dn.value);
    INFO("channel " << c << ": black " << *ch.black_level_dn.value << " ± "
                    << ch.black_level_dn.sigma << " (model " << ch.black_level_dn.sigma_model
                    << ") chi2 " << r.reduced_chi_square << " " << r.solver_message
                    << " iterations " << r.trace.size());
    CHECK(std::abs(*ch.black_level_dn.value - params.black_level_dn) <
          4.0 * ch.black_level_dn.sigma + 0.05);
    const double truth = sim.responsivity_true[c] * sim.actual_over_nominal[0];
    INFO("responsivity " << *ch.responsivity.value << " ± " << ch.responsivity.sigma << " (model "
                         << ch.responsivity.sigma_model << ", cluster "
                         << ch.responsivity.sigma_cluster << "), truth " << truth);
    CHECK(std::abs(*ch.responsivity.value - truth) < 4.0 * ch.responsivity.sigma);
    CHECK(ch.responsivity.sigma / truth < 1e-2);
  }
}
