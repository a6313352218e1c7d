// Degenerate photon-transfer data (issue 22, item 13): statistics no sensor can produce, an
// all-saturated series, values far outside any ADC's range. Each ends in a parameter left
// absent with its reason or a refusal naming the field, never a number with a small σ; and
// a value read off the data without an uncertainty estimate carries no σ, not σ = 0.
#include <doctest/doctest.h>

#include <string>

#include "rv/calib/ptc_analysis.hpp"
#include "rv/core/error.hpp"

using namespace rv::calib;

namespace {

constexpr double kGain = 0.5;  // K, DN/e
constexpr double kDarkDn = 50.0;
constexpr double kDarkVariance = 2.0;

// Step k: 100 k electrons at 0.5 QE, clipping at 2000 e (the ptc CLI test's series).
PtcPoint step(int k) {
  const double electrons = 100.0 * k;
  const bool clipped = electrons > 2000.0;
  PtcPoint p;
  p.exposure_s = 1e-3 * k;
  p.photons_per_pixel = electrons / 0.5;
  p.dark_mean_dn = kDarkDn;
  p.dark_variance_dn2 = kDarkVariance;
  p.mean_dn = kDarkDn + kGain * std::min(electrons, 2000.0);
  p.variance_dn2 = clipped ? 0.0 : kGain * kGain * electrons + kDarkVariance;
  p.saturated_fraction = clipped ? 1.0 : 0.0;
  p.pixel_count = 100000;
  return p;
}

PtcChannelSeries series(int first, int last) {
  PtcChannelSeries s{.channel = "g", .points = {}, .floor_pixels = 0};
  for (int k = first; k <= last; ++k)
    s.points.push_back(step(k));
  return s;
}

bool contains(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("a constant mean with a rising variance is not photon transfer: K, η absent") {
  // The case: one signal, variances rising step by step. A line through the origin
  // gave K = 2.75 ± 0.48 and η = 1.3 %; no slope exists at one signal.
  PtcChannelSeries s = series(1, 12);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    s.points[i].mean_dn = 600.0 + 0.01 * static_cast<double>(i);
    s.points[i].variance_dn2 = 100.0 + 50.0 * static_cast<double>(i);
  }
  const ChannelPtcResult r = analyse_ptc_channel(s);
  CHECK_FALSE(r.system_gain_dn_per_e.value);
  CHECK(contains(r.system_gain_dn_per_e.note, "does not vary"));
  CHECK_FALSE(r.system_gain_dn_per_e.sigma);
  CHECK_FALSE(r.quantum_efficiency.value);
  CHECK_FALSE(r.temporal_dark_noise_e.value);
  CHECK_FALSE(r.warnings.empty());
}

TEST_CASE("an all-saturated series is diagnosed as such") {
  PtcChannelSeries s = series(30, 40);  // every step past the 2000 e clip
  const ChannelPtcResult r = analyse_ptc_channel(s);
  CHECK_FALSE(r.system_gain_dn_per_e.value);
  CHECK(contains(r.system_gain_dn_per_e.note, "every step is saturated"));
  REQUIRE_FALSE(r.warnings.empty());
  CHECK(contains(r.warnings.back(), "saturated"));
  // A series that ends saturated but starts below is ordinary (§6.6 goes past saturation).
  const ChannelPtcResult full = analyse_ptc_channel(series(1, 24));
  REQUIRE(full.system_gain_dn_per_e.value);
  CHECK(*full.system_gain_dn_per_e.value == doctest::Approx(kGain));
}

TEST_CASE("values beyond any sensor's range are refused by field before a fit") {
  const auto refused = [](auto change, const char* field) {
    PtcChannelSeries s = series(1, 24);
    change(s.points[5]);
    CHECK_THROWS_WITH_AS(analyse_ptc_channel(s), doctest::Contains(field), rv::Error);
  };
  refused([](PtcPoint& p) { p.mean_dn = 1e300; }, "mean_dn");
  refused([](PtcPoint& p) { p.dark_mean_dn = -1e300; }, "dark_mean_dn");
  refused([](PtcPoint& p) { p.variance_dn2 = 1e300; }, "variance_dn2");
  refused([](PtcPoint& p) { p.dark_variance_dn2 = 1e300; }, "dark_variance_dn2");
  refused([](PtcPoint& p) { p.photons_per_pixel = 1e300; }, "photons_per_pixel");
  refused([](PtcPoint& p) { p.exposure_s = 1e300; }, "exposure_s");
  // The largest values a 32-bit ADC can give still fit, with finite results.
  PtcChannelSeries big = series(1, 24);
  for (PtcPoint& p : big.points) {
    p.mean_dn *= 1e6;
    p.dark_mean_dn *= 1e6;
    p.variance_dn2 *= 1e12;
    p.dark_variance_dn2 *= 1e12;
  }
  const ChannelPtcResult r = analyse_ptc_channel(big);
  REQUIRE(r.system_gain_dn_per_e.value);
  CHECK(*r.system_gain_dn_per_e.value == doctest::Approx(kGain * 1e6));
}

TEST_CASE("a quantum efficiency above 1 is refused as impossible") {
  PtcChannelSeries s = series(1, 24);
  for (PtcPoint& p : s.points)
    *p.photons_per_pixel *= 0.1;  // counts 10× too low: η = 5
  const ChannelPtcResult r = analyse_ptc_channel(s);
  REQUIRE(r.system_gain_dn_per_e.value);
  REQUIRE(r.responsivity_dn_per_photon.value);
  CHECK_FALSE(r.quantum_efficiency.value);
  CHECK(contains(r.quantum_efficiency.note, "exceeds 1"));
}

TEST_CASE("a responsivity needs photon counts that vary") {
  PtcChannelSeries s = series(1, 24);
  for (PtcPoint& p : s.points)
    p.photons_per_pixel = 1000.0;  // one level, exposures vary
  const ChannelPtcResult r = analyse_ptc_channel(s);
  REQUIRE(r.system_gain_dn_per_e.value);
  CHECK_FALSE(r.responsivity_dn_per_photon.value);
  CHECK(contains(r.responsivity_dn_per_photon.note, "photon count"));
}

TEST_CASE("values read off the data carry no σ, estimates carry a positive one") {
  const ChannelPtcResult r = analyse_ptc_channel(series(1, 24));
  REQUIRE(r.saturation_signal_dn.value);
  CHECK_FALSE(r.saturation_signal_dn.sigma);
  REQUIRE(r.linearity_error_max_pct.value);
  CHECK_FALSE(r.linearity_error_max_pct.sigma);
  CHECK_FALSE(r.linearity_error_min_pct.sigma);
  CHECK_FALSE(r.dsnu_e.sigma);  // absent: no σ either
  REQUIRE(r.system_gain_dn_per_e.sigma);
  CHECK(*r.system_gain_dn_per_e.sigma > 0.0);
  REQUIRE(r.quantum_efficiency.sigma);
  CHECK(*r.quantum_efficiency.sigma > 0.0);
}
