// The photon-transfer analysis on noise-free series built here from the EMVA 1288 linear
// model (Release 3.1, §2.1–2.2), whose parameters must come back exactly, and at its extreme
// ends: one step, too few steps, saturation never reached, one exposure time, signals at or
// below the dark level, quantisation-limited darks, invalid numbers.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "rv/calib/ptc_analysis.hpp"
#include "rv/core/error.hpp"

using namespace rv::calib;

namespace {

constexpr double kGain = 0.25;       // K, DN/e
constexpr double kReadNoise = 8.0;   // σ_d, e
constexpr double kEta = 0.6;         // quantum efficiency
constexpr double kCapacity = 10000;  // e: the ADC clips here
constexpr double kDarkDn = 64.0;
const double kDarkVariance = kGain * kGain * kReadNoise * kReadNoise + 1.0 / 12.0;

// Step k holds 100 k electrons; past the capacity every photosite reads the clip (variance 0).
PtcPoint model_point(int k, double exposure_s = 0.01) {
  const double electrons = 100.0 * k;
  PtcPoint p;
  p.exposure_s = exposure_s;
  p.photons_per_pixel = electrons / kEta;
  p.dark_mean_dn = kDarkDn;
  p.dark_variance_dn2 = kDarkVariance;
  const bool clipped = electrons > kCapacity;
  p.mean_dn = kDarkDn + kGain * std::min(electrons, kCapacity);
  p.variance_dn2 = clipped ? 0.0 : kGain * kGain * electrons + kDarkVariance;
  p.saturated_fraction = clipped ? 1.0 : 0.0;
  p.pixel_count = clipped ? 0 : 100000;
  return p;
}

PtcChannelSeries model_series(int first, int last) {
  PtcChannelSeries s{.channel = "g", .points = {}, .floor_pixels = 0};
  for (int k = last; k >= first; --k)  // reversed: the analysis sorts by irradiation
    s.points.push_back(model_point(k));
  return s;
}

}  // namespace

TEST_CASE("a noise-free linear-model series gives back K, σ_d, η, μ_e.sat and zero LE") {
  const ChannelPtcResult r = analyse_ptc_channel(model_series(1, 110));
  REQUIRE(r.system_gain_dn_per_e.value);
  CHECK(*r.system_gain_dn_per_e.value == doctest::Approx(kGain).epsilon(1e-10));
  // Exact data: the χ²-scaled covariance vanishes; what remains is the sampling error of
  // variances from 10⁵ photosites, √(2/10⁵) = 0.45 % per step, through the slope: ≈ 0.07 %.
  CHECK(r.gain_fit->slope_sigma < 1e-9);
  CHECK(r.system_gain_dn_per_e.sigma.value_or(0.0) / kGain == doctest::Approx(0.0007).epsilon(0.3));
  // The variance peaks at step 100 (10 000 e, index 99); K fits up to 70 % of 2500 DN.
  REQUIRE(r.saturation_index);
  CHECK(*r.saturation_index == 99);
  CHECK(r.gain_fit_points.size() == 70);
  CHECK(r.linearity_fit_points.size() == 91);  // 500 … 9500 e
  CHECK(*r.temporal_dark_noise_e.value == doctest::Approx(kReadNoise).epsilon(1e-9));
  CHECK(*r.temporal_dark_noise_dn.value == doctest::Approx(std::sqrt(kDarkVariance)));
  CHECK(*r.responsivity_dn_per_photon.value == doctest::Approx(kGain * kEta).epsilon(1e-10));
  CHECK(*r.quantum_efficiency.value == doctest::Approx(kEta).epsilon(1e-10));
  CHECK(*r.saturation_capacity_e.value == doctest::Approx(kCapacity).epsilon(1e-9));
  CHECK(*r.saturation_capacity_photons.value == doctest::Approx(kCapacity / kEta));
  CHECK(std::abs(*r.linearity_error_min_pct.value) < 1e-8);
  CHECK(std::abs(*r.linearity_error_max_pct.value) < 1e-8);
  CHECK(r.irradiation_measure == "photons_per_pixel");
  CHECK(r.warnings.empty());
  // Ceres' trace: the cost falls to ~0 and every iteration has a time.
  REQUIRE(r.gain_fit);
  REQUIRE(!r.gain_fit->trace.empty());
  CHECK(r.gain_fit->trace.back().cost <= r.gain_fit->trace.front().cost);
}

TEST_CASE("a 2 % non-linearity near saturation shows in LE") {
  PtcChannelSeries s = model_series(1, 110);
  // Compress the top: signal × (1 − 0.02 ((e/capacity − 0.5)/0.5)²) above half capacity.
  for (PtcPoint& p : s.points) {
    const double e = (p.mean_dn - kDarkDn) / kGain;
    if (e > 0.5 * kCapacity && e < kCapacity) {
      const double u = (e / kCapacity - 0.5) / 0.5;
      p.mean_dn = kDarkDn + kGain * e * (1.0 - 0.02 * u * u);
    }
  }
  const ChannelPtcResult r = analyse_ptc_channel(s);
  REQUIRE(r.linearity_error_min_pct.value);
  // The relative-deviation fit spreads the 1.6 % drop at 95 % (u = 0.9) over both signs.
  CHECK(*r.linearity_error_min_pct.value < -0.5);
  CHECK(*r.linearity_error_max_pct.value > 0.1);
  const double spread = *r.linearity_error_max_pct.value - *r.linearity_error_min_pct.value;
  CHECK(spread > 1.0);
  CHECK(spread < 2.0);
}

TEST_CASE("one step: only the dark noise in DN is identifiable") {
  const ChannelPtcResult r = analyse_ptc_channel(model_series(20, 20));
  CHECK_FALSE(r.system_gain_dn_per_e.value);
  CHECK(r.system_gain_dn_per_e.note.find("at least 3") != std::string::npos);
  CHECK_FALSE(r.temporal_dark_noise_e.value);
  CHECK(r.temporal_dark_noise_e.note.find("needs the system gain K") != std::string::npos);
  CHECK_FALSE(r.saturation_capacity_e.value);
  CHECK_FALSE(r.quantum_efficiency.value);
  CHECK_FALSE(r.linearity_error_max_pct.value);
  CHECK(r.temporal_dark_noise_dn.value);
}

TEST_CASE("two steps in the fit range are too few for K") {
  PtcChannelSeries s = model_series(1, 2);
  s.points.push_back(model_point(120));  // saturated: the variance peaks at step 2
  const ChannelPtcResult r = analyse_ptc_channel(s);
  CHECK_FALSE(r.system_gain_dn_per_e.value);
  CHECK(r.system_gain_dn_per_e.note.find("needs at least 3") != std::string::npos);
}

TEST_CASE("saturation never reached: K with a warning, no saturation capacity, no LE") {
  const ChannelPtcResult r = analyse_ptc_channel(model_series(1, 50));
  REQUIRE(r.system_gain_dn_per_e.value);
  CHECK(*r.system_gain_dn_per_e.value == doctest::Approx(kGain));
  CHECK_FALSE(r.saturation_index);
  CHECK_FALSE(r.saturation_capacity_e.value);
  CHECK(r.saturation_capacity_e.note.find("saturation not reached") != std::string::npos);
  CHECK_FALSE(r.linearity_error_min_pct.value);
  CHECK_FALSE(r.warnings.empty());
}

TEST_CASE("one exposure time without photon counts: no linearity, no R or η") {
  PtcChannelSeries s = model_series(1, 110);
  for (PtcPoint& p : s.points)
    p.photons_per_pixel.reset();
  const ChannelPtcResult r = analyse_ptc_channel(s);
  CHECK(r.irradiation_measure.empty());
  CHECK(*r.system_gain_dn_per_e.value == doctest::Approx(kGain));
  CHECK_FALSE(r.linearity_error_max_pct.value);
  CHECK(r.linearity_error_max_pct.note.find("one exposure time") != std::string::npos);
  CHECK_FALSE(r.responsivity_dn_per_photon.value);
  CHECK_FALSE(r.quantum_efficiency.value);
  // μ_e.sat falls back to (μ_y.sat − μ_y.dark) / K.
  CHECK(*r.saturation_capacity_e.value == doctest::Approx(kCapacity));
}

TEST_CASE(
    "exposure-time series at constant irradiance: linearity against time, darks fitted in t") {
  PtcChannelSeries s{.channel = "r", .points = {}, .floor_pixels = 0};
  for (int k = 1; k <= 110; ++k) {
    // 100 e per ms; the dark signal grows 2 DN/s and its variance 0.5 DN²/s (dark current).
    PtcPoint p = model_point(k, 1e-3 * k);
    p.photons_per_pixel.reset();
    p.dark_mean_dn += 2.0 * p.exposure_s;
    p.mean_dn += 2.0 * p.exposure_s;
    p.dark_variance_dn2 += 0.5 * p.exposure_s;
    if (p.saturated_fraction == 0.0)
      p.variance_dn2 += 0.5 * p.exposure_s;
    s.points.push_back(p);
  }
  const ChannelPtcResult r = analyse_ptc_channel(s);
  CHECK(r.irradiation_measure == "exposure_s");
  REQUIRE(r.dark_fit);
  CHECK(r.dark_fit->slope == doctest::Approx(0.5));
  // σ²_y.dark at t = 0 is the read noise alone.
  CHECK(*r.temporal_dark_noise_e.value == doctest::Approx(kReadNoise).epsilon(1e-9));
  CHECK(std::abs(*r.linearity_error_max_pct.value) < 1e-8);
}

TEST_CASE("signals at and below the dark level stay in the K fit but not in the linearity fit") {
  PtcChannelSeries s = model_series(1, 110);
  PtcPoint zero = model_point(1);
  zero.photons_per_pixel = 0.0;
  zero.mean_dn = kDarkDn - 0.01;  // below the dark level by noise
  zero.variance_dn2 = kDarkVariance - 0.002;
  s.points.push_back(zero);
  const ChannelPtcResult r = analyse_ptc_channel(s);
  REQUIRE(r.system_gain_dn_per_e.value);
  CHECK(*r.system_gain_dn_per_e.value == doctest::Approx(kGain).epsilon(1e-6));
  CHECK(r.gain_fit_points.front() == 0);  // sorted first
  CHECK_FALSE(r.linearity_deviation_pct.front().has_value());
}

TEST_CASE("a quantisation-limited dark variance is floored at 0.24 DN² with a warning") {
  PtcChannelSeries s = model_series(1, 110);
  for (PtcPoint& p : s.points)
    p.dark_variance_dn2 = 0.1;
  const ChannelPtcResult r = analyse_ptc_channel(s);
  CHECK(*r.temporal_dark_noise_dn.value == doctest::Approx(std::sqrt(0.24)));
  CHECK_FALSE(r.warnings.empty());
}

TEST_CASE("an empty series is unidentifiable throughout, invalid numbers are errors") {
  const ChannelPtcResult empty =
      analyse_ptc_channel({.channel = "b", .points = {}, .floor_pixels = 0});
  CHECK_FALSE(empty.system_gain_dn_per_e.value);
  CHECK_FALSE(empty.temporal_dark_noise_dn.value);
  PtcChannelSeries s = model_series(1, 10);
  s.points[3].mean_dn = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(analyse_ptc_channel(s), doctest::Contains("mean_dn"), rv::Error);
  s = model_series(1, 10);
  s.points[0].variance_dn2 = -1.0;
  CHECK_THROWS_WITH_AS(analyse_ptc_channel(s), doctest::Contains("variance_dn2"), rv::Error);
  PtcOptions bad;
  bad.gain_fit_max_fraction = 1.5;
  CHECK_THROWS_AS(analyse_ptc_channel(model_series(1, 10), bad), rv::Error);
}

TEST_CASE("DSNU and PRNU from stack statistics") {
  ChannelPtcResult r = analyse_ptc_channel(model_series(1, 110));
  // Dark stack of L = 4: spatial variance 0.5 DN², temporal 0.8 DN² / L = 0.2 DN² →
  // s²_dark = 0.3 DN², DSNU = √0.3 DN / K.
  const SpatialChannelStats dark{.mean_dn = 64.0,
                                 .spatial_variance_dn2 = 0.5,
                                 .stack_temporal_variance_dn2 = 0.8,
                                 .frame_count = 4,
                                 .used_pixels = 10000};
  // Bright stack: signal 1000 DN, s²_y = 110 − 40 / 4 = 100 DN² → PRNU = √(100 − 0.3) / 1000.
  const SpatialChannelStats bright{.mean_dn = 1064.0,
                                   .spatial_variance_dn2 = 110.0,
                                   .stack_temporal_variance_dn2 = 40.0,
                                   .frame_count = 4,
                                   .used_pixels = 10000};
  add_nonuniformity(r, bright, dark);
  CHECK(*r.dsnu_e.value == doctest::Approx(std::sqrt(0.3) / kGain));
  CHECK(*r.prnu_pct.value == doctest::Approx(100.0 * std::sqrt(99.7) / 1000.0));
  // A dark spatial variance below its temporal part: DSNU not resolved, reported absent.
  const SpatialChannelStats flat{.mean_dn = 64.0,
                                 .spatial_variance_dn2 = 0.1,
                                 .stack_temporal_variance_dn2 = 0.8,
                                 .frame_count = 4,
                                 .used_pixels = 10000};
  add_nonuniformity(r, bright, flat);
  CHECK_FALSE(r.dsnu_e.value);
  CHECK(r.dsnu_e.note.find("not resolved") != std::string::npos);
  CHECK(*r.prnu_pct.value == doctest::Approx(1.0));  // √(100 − 0) / 1000: s²_dark taken as 0
}
