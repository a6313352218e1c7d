// The stiff ends: near-black patches, a saturated white, a strongly coloured illuminant
// (CIE A), near-collinear training sets.
#include <doctest/doctest.h>

#include <cmath>

#include "chart_fixture.hpp"
#include "rv/core/error.hpp"
#include "rv/spectral/band_average.hpp"
#include "rv/spectral/spectral_library.hpp"

namespace rv {
namespace {

TEST_CASE("near-black patches: finite errors, no division by zero") {
  // Every patch 100× darker than the chart (ρ/100): the black patch is ρ ≈ 3e-4.
  std::vector<spectral::Spectrum> dark;
  for (const auto& r : test::ohta())
    dark.push_back(r.scaled(0.01, "1").renamed(r.name()));
  const auto ref = calib::predict_checker(dark, test::at_range_illuminant(), test::d70());
  CHECK(ref.lab[23].L < 1.0);
  // Measured values of exactly zero for the black patch and a tiny value elsewhere.
  auto measured = ref.camera;
  measured[23] = {0.0, 0.0, 0.0};
  const auto fit =
      calib::fit_colour_model(measured, ref.xyz, ref.white, std::vector<bool>(24, true), {});
  for (const auto& p : fit.patches) {
    CHECK(std::isfinite(p.de_ab));
    CHECK(std::isfinite(p.de_00));
  }
  // Lab of black is L = 0: the zero measurement predicts exactly black, ΔE*ab = L*, a*, b*
  // distance from the reference black (a fraction of a unit).
  CHECK(fit.patches[23].de_ab < 1.0);
  // Root polynomial at zero: √0 terms are 0, not NaN.
  const auto rp = calib::fit_colour_model(measured, ref.xyz, ref.white, std::vector<bool>(24, true),
                                          {.kind = calib::ColourModelKind::root_polynomial2});
  CHECK(std::isfinite(rp.patches[23].de_00));
}

TEST_CASE("saturated white patch: flagged and left out of the fits") {
  sim::ChartCaptureSettings s;
  s.reflectances = test::ohta();
  s.irradiance = test::at_range_illuminant();
  s.brightest_fraction_of_saturation =
      1.25;  // white (ρ ≈ 0.9) clips; neutral 8 (ρ ≈ 0.59) does not
  const auto cap = sim::simulate_chart_capture(s);
  const auto ref = calib::predict_checker(test::ohta(), test::at_range_illuminant(), test::d70());
  const auto cal = calib::calibrate_checker(
      cap.image, ref, {.corners = test::true_corners(cap), .peer = true, .delta_e_fits = false});
  CHECK(cal.samples[18].saturated);
  CHECK(cal.samples[18].saturated_pixels > 0);
  CHECK_FALSE(cal.used[18]);
  CHECK(cal.fits[0].train_00.count == 23);
  CHECK_FALSE(cal.fits[0].patches[18].used);
  // The other 23 patches still fit as well as theory allows (within 0.3 of the full set).
  CHECK(cal.fits[0].train_00.mean < 1.5);
  bool listed = false;
  for (const auto& w : cal.warnings)
    listed = listed || w.find("patch 19") != std::string::npos;
  CHECK(listed);
}

TEST_CASE("CIE A illuminant: the 3x3 still reaches theory, Lab relative to A's white") {
  const auto a = spectral::load_spectrum("a").scaled(0.01, "W m-2 nm-1");
  const auto ref = calib::predict_checker(test::ohta(), a, test::d70());
  // A's white: x = 0.44757, y = 0.40745 (CIE 15:2004 Table T.1) → X/Y = 1.0985, Z/Y = 0.3558.
  CHECK(ref.white.X == doctest::Approx(1.0985).epsilon(2e-3));
  CHECK(ref.white.Z == doctest::Approx(0.3558).epsilon(2e-3));
  const auto cap = test::capture(false, &a);
  const auto cal = calib::calibrate_checker(
      cap.image, ref, {.corners = test::true_corners(cap), .peer = true, .delta_e_fits = false});
  const auto photon = calib::predict_checker(test::ohta(), a, test::photon_counting_d70());
  const auto theory = calib::fit_colour_model(photon.camera, photon.xyz, photon.white,
                                              std::vector<bool>(24, true), {});
  MESSAGE("CIE A: 3x3 mean dE00 ", cal.fits[0].train_00.mean, " theory ", theory.train_00.mean,
          " opencv ", cal.peer->train_00.mean);
  CHECK(cal.fits[0].train_00.mean == doctest::Approx(theory.train_00.mean).epsilon(0.02));
  CHECK(cal.fits[0].train_00.mean < 2.0);
  // The illuminant estimate sees A's colour: R/G ratio against the assumed A within 3 %.
  REQUIRE(cal.illuminant.has_value());
  CHECK(cal.illuminant->red_green_ratio_vs_assumed == doctest::Approx(1.0).epsilon(0.03));
  // Against a wrongly assumed D65 the same capture shows a ratio far from 1.
  const auto d65 = spectral::load_spectrum("d65");
  const auto wrong = calib::predict_checker(test::ohta(), d65, test::d70());
  const auto est = calib::estimate_illuminant(cal.samples, wrong);
  MESSAGE("A capture vs assumed D65: R/G ratio ", est.red_green_ratio_vs_assumed, " B/G ",
          est.blue_green_ratio_vs_assumed);
  CHECK(est.blue_green_ratio_vs_assumed < 0.8);
}

TEST_CASE("near-collinear training set: ill-conditioning reported") {
  const auto ref = calib::predict_checker(test::ohta(), test::at_range_illuminant(), test::d70());
  // Only the six neutral patches: their camera values are nearly proportional to one colour.
  std::vector<bool> neutral(24, false);
  for (std::size_t p = 18; p < 24; ++p)
    neutral[p] = true;
  const auto fit = calib::fit_colour_model(ref.camera, ref.xyz, ref.white, neutral, {});
  MESSAGE("neutral-only condition number ", fit.condition_number);
  CHECK(fit.condition_number > 1000.0);
  bool warned = false;
  for (const auto& w : fit.warnings)
    warned = warned || w.find("ill-conditioned") != std::string::npos;
  CHECK(warned);
  // The full chart is well conditioned for the 3×3 (scaled condition number ≈ 9).
  const auto full =
      calib::fit_colour_model(ref.camera, ref.xyz, ref.white, std::vector<bool>(24, true), {});
  CHECK(full.condition_number < 30.0);
  CHECK(full.warnings.empty());
  // Too few patches for the model: a clear error, not a fit.
  std::vector<bool> two(24, false);
  two[0] = two[1] = true;
  CHECK_THROWS_WITH_AS(calib::fit_colour_model(ref.camera, ref.xyz, ref.white, two, {}),
                       doctest::Contains("too few usable patches"), Error);
}

}  // namespace
}  // namespace rv

#include "rv/calib/sensitivity_refinement.hpp"

namespace rv {
namespace {

TEST_CASE("sensitivity refinement learns a photon-counting camera from exact data") {
  // "Measured": exact band radiance ∫ρ E s_k λ/λ0 / (π ∫s_k) of the photon-counting D70, so
  // the catalogue curves are wrong by a tilt ∝ λ that the Legendre P1 term can represent.
  const auto& e = test::at_range_illuminant();
  const auto photon = calib::predict_checker(test::ohta(), e, test::photon_counting_d70());
  std::vector<std::array<double, 3>> measured;
  for (const auto& c : photon.camera) {
    measured.push_back({c[0] * photon.band_illuminant[0], c[1] * photon.band_illuminant[1],
                        c[2] * photon.band_illuminant[2]});
  }
  const auto r = calib::refine_sensitivities(test::ohta(), e, test::d70(), measured,
                                             std::vector<bool>(24, true));
  MESSAGE("refinement rms ", r.rms_rel_before, " -> ", r.rms_rel_after, " b1 ",
          r.perturbation[0][0], " ", r.perturbation[1][0], " ", r.perturbation[2][0]);
  CHECK(r.rms_rel_before > 0.01);  // the catalogue curves miss by ~2 %
  CHECK(r.rms_rel_after < 0.003);  // the refined ones agree to the regulariser's pull
  // λ/λ0 = exp(ln(λ/580)) ≈ exp(0.345 P1(x)) on 380–780 nm: every band tilts upwards.
  for (std::size_t k = 0; k < 3; ++k)
    CHECK(r.perturbation[k][0] > 0.05);
  // The refined responses as a file would carry them (calib checker --refined-responses):
  // a radiometric calibration on a CIE A sphere that defines its bands with them carries to
  // daylight without the catalogue's bias. Calibrated with response r on A, a spectrum S
  // reads avg_r(A) avg_true(S) / avg_true(A), against avg_r(S) in r's own bands.
  const auto refined = r.refined_responses();
  REQUIRE(refined.size() == 3);
  const auto a = spectral::load_spectrum("a");
  const auto truth = test::photon_counting_d70();
  const auto catalogue = test::d70();
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(refined[k].name() == catalogue.bands[k].name);
    CHECK(refined[k].wavelengths_nm() == catalogue.bands[k].response.wavelengths_nm());
    const auto bias = [&](const spectral::Band& band) {
      const auto avg = [](const spectral::Spectrum& s, const spectral::Band& b) {
        return spectral::band_average(s, b).value;
      };
      return avg(a, band) * avg(e, truth.bands[k]) / (avg(a, truth.bands[k]) * avg(e, band)) - 1;
    };
    const double catalogue_bias = bias(catalogue.bands[k]);
    const double refined_bias = bias(spectral::make_band(refined[k].name(), refined[k]));
    MESSAGE("band ", k, ": A-to-daylight bias, catalogue ", catalogue_bias, ", refined ",
            refined_bias);
    // The catalogue misses by 1.9–2.6 % (A is red, daylight blue, and the tilt ∝ λ weights
    // them differently within each band); the refined shape, learned under daylight alone,
    // gives ~0.1 %. 0.5 % is the bound: a quarter of the 2 % radiance budget.
    CHECK(std::abs(catalogue_bias) > 0.015);
    CHECK(std::abs(refined_bias) < 0.005);
  }
  std::vector<bool> few(24, false);
  for (std::size_t p = 0; p < 7; ++p)
    few[p] = true;
  CHECK_THROWS_AS(calib::refine_sensitivities(test::ohta(), e, test::d70(), measured, few), Error);
}

}  // namespace
}  // namespace rv
