// The EMVA 1288 reference data set 001 (CCD, 12 bit, 640 × 480) in the reference
// implementation's descriptor form, converted and analysed. The reference values are the
// EMVA1288/emva1288 implementation's published results for this data set
// (doc/datasets/datasets_results.rst: K = 0.280769280926 DN/e, σ_y.dark = 3.07341849276 DN,
// σ_d = 10.8980275235 e, μ_e.sat = 13972.6302563 e, μ_p.sat = 30957 photons,
// R = 0.126726922819 DN/photon, η = 45.1356082834 %, LE_min = −0.615797581149 %,
// LE_max = 0.480448332752 %, saturation at step 36, K fit over steps 0–25, LE over 2–34).
// Our analysis follows the same definitions (§6.6–6.8), so it must agree to rounding.
#include <doctest/doctest.h>

#include <filesystem>

#include "rv/calib/emva_reference.hpp"
#include "rv/calib/ptc_analysis.hpp"
#include "rv/calib/ptc_csv.hpp"
#include "rv/core/error.hpp"

using namespace rv::calib;

TEST_CASE("the EMVA 1288 reference data set converts and analyses to the reference results") {
  const std::filesystem::path file = RV_EMVA1288_DATA;
  if (!std::filesystem::exists(file)) {
    MESSAGE("skipped: " << file << " is not here (it comes with ../shared/data)");
    return;
  }
  const EmvaReferenceData data = read_emva1288_reference(file);
  CHECK(data.width == 640);
  CHECK(data.height == 480);
  CHECK(data.bits == 12);
  REQUIRE(data.series.points.size() == 50);
  // First step by hand: sum 19025387 / (2 · 307200), pvar 17113102 / (4 · 307200).
  CHECK(data.series.points[0].mean_dn == doctest::Approx(19025387.0 / 614400.0));
  CHECK(data.series.points[0].variance_dn2 == doctest::Approx(17113102.0 / 1228800.0));
  CHECK(data.series.points[0].exposure_s == doctest::Approx(40e-6));

  // Through the CSV format too, as `rview calib ptc --stats` reads it.
  const auto series = parse_ptc_statistics_csv(to_ptc_statistics_csv({data.series}), "emva.csv");
  const ChannelPtcResult r = analyse_ptc_channel(series.at(0));
  REQUIRE(r.saturation_index);
  CHECK(*r.saturation_index == 36);
  CHECK(r.gain_fit_points.front() == 0);
  CHECK(r.gain_fit_points.back() == 25);
  CHECK(r.linearity_fit_points.front() == 2);
  CHECK(r.linearity_fit_points.back() == 34);
  // Tolerances: 1e-8 relative for the least-squares slopes (Ceres converges to the normal
  // equations' solution; the reference prints 12 digits).
  CHECK(*r.system_gain_dn_per_e.value == doctest::Approx(0.280769280926).epsilon(1e-8));
  CHECK(*r.temporal_dark_noise_dn.value == doctest::Approx(3.07341849276).epsilon(1e-8));
  CHECK(*r.temporal_dark_noise_e.value == doctest::Approx(10.8980275235).epsilon(1e-8));
  CHECK(*r.responsivity_dn_per_photon.value == doctest::Approx(0.126726922819).epsilon(1e-8));
  CHECK(*r.quantum_efficiency.value == doctest::Approx(0.451356082834).epsilon(1e-8));
  CHECK(*r.saturation_capacity_photons.value == 30957.0);
  CHECK(*r.saturation_capacity_e.value == doctest::Approx(13972.6302563).epsilon(1e-8));
  CHECK(*r.linearity_error_min_pct.value == doctest::Approx(-0.615797581149).epsilon(1e-6));
  CHECK(*r.linearity_error_max_pct.value == doctest::Approx(0.480448332752).epsilon(1e-6));
  // The 1σ of K from 26 steps (reduced chi-square scaled): small but not zero.
  CHECK(r.system_gain_dn_per_e.sigma.value_or(0.0) > 0.0);
  CHECK(r.system_gain_dn_per_e.sigma.value_or(0.0) < 0.01 * *r.system_gain_dn_per_e.value);
  MESSAGE("EMVA 1288 data set 001: K = "
          << *r.system_gain_dn_per_e.value << " ± " << r.system_gain_dn_per_e.sigma.value_or(0.0)
          << " DN/e, σ_d = " << *r.temporal_dark_noise_e.value
          << " e, μ_e.sat = " << *r.saturation_capacity_e.value << " e");
}

TEST_CASE("malformed descriptor data is an error naming the file") {
  CHECK_THROWS_WITH_AS(parse_emva1288_reference("{'format': {'bits': 12}", "d.txt"),
                       doctest::Contains("d.txt"), rv::Error);
  CHECK_THROWS_WITH_AS(
      parse_emva1288_reference("{'format': {'bits': 12, 'width': 4, 'height': 4}}", "d.txt"),
      doctest::Contains("temporal"), rv::Error);
  CHECK_THROWS_WITH_AS(
      parse_emva1288_reference("{'format': {'bits': 12, 'width': 4, 'height': 4}, 'temporal': "
                               "{'bright': {1.0: {5.0: {'pvar': 1, 'sum': 2}}}, 'dark': {}}}",
                               "d.txt"),
      doctest::Contains("dark pair"), rv::Error);
  CHECK_THROWS_WITH_AS(parse_emva1288_reference("{'format': nan}", "d.txt"),
                       doctest::Contains("d.txt"), rv::Error);
}
