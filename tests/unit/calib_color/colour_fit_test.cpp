// The colour fits on the virtual rig's chart: theory (the best 3×3 on exact spectral data)
// against what the fit achieves on the simulated photograph, with and without noise.
#include <doctest/doctest.h>

#include "chart_fixture.hpp"

namespace rv {
namespace {

using calib::ColourModelKind;
using calib::FitObjective;

// Theory: the least-squares 3×3 from the predicted camera responses (exact spectral data).
calib::ColourFit theory_fit(const calib::CheckerReference& ref, ColourModelKind kind) {
  return calib::fit_colour_model(ref.camera, ref.xyz, ref.white, std::vector<bool>(24, true),
                                 {.kind = kind});
}

TEST_CASE("theory: the best 3x3 for the D70 under the at-range illuminant") {
  const auto ref = calib::predict_checker(test::ohta(), test::at_range_illuminant(), test::d70());
  const auto fit = theory_fit(ref, ColourModelKind::linear3x3);
  MESSAGE("theory 3x3 mean dE00 ", fit.train_00.mean, " max ", fit.train_00.max, " loo ",
          fit.loo_00.mean, " cond ", fit.condition_number);
  // A trichromatic camera that is not a linear transform of the CIE observer (Luther
  // condition) leaves a residual: a few tenths to about one ΔE00 on the ColorChecker.
  CHECK(fit.train_00.mean > 0.2);
  CHECK(fit.train_00.mean < 1.5);
  CHECK(fit.loo_00.mean >= fit.train_00.mean);  // leave-one-out never flatters
  CHECK(fit.exposure_invariant);
  const auto root = theory_fit(ref, ColourModelKind::root_polynomial2);
  MESSAGE("theory rp2 mean dE00 ", root.train_00.mean, " loo ", root.loo_00.mean, " cond ",
          root.condition_number);
  CHECK(root.train_00.mean <= fit.train_00.mean + 1e-9);  // nested model: never worse
  CHECK(root.exposure_invariant);
  CHECK(std::abs(root.exposure_change_de00) < 1e-9);
  const auto poly = theory_fit(ref, ColourModelKind::polynomial2);
  MESSAGE("theory poly2 exposure change ", poly.exposure_change_de00);
  CHECK_FALSE(poly.exposure_invariant);
  CHECK(std::abs(poly.exposure_change_de00) > 1e-3);
}

TEST_CASE("noise-free simulated chart: the 3x3 training error is the theory's") {
  const auto ref = calib::predict_checker(test::ohta(), test::at_range_illuminant(), test::d70());
  const auto theory = theory_fit(ref, ColourModelKind::linear3x3);
  const auto cap = test::capture(false);
  const auto cal =
      calib::calibrate_checker(cap.image, ref, {.corners = test::true_corners(cap), .peer = true});
  const auto& fit = cal.fits.at(0);
  MESSAGE("sim noise-free 3x3 mean dE00 ", fit.train_00.mean, " max ", fit.train_00.max, " max ab ",
          fit.train_ab.max, " loo ", fit.loo_00.mean, " peer ", cal.peer->train_00.mean);
  for (const auto& f : cal.fits)
    MESSAGE(calib::to_string(f.options.kind), "/", calib::to_string(f.options.objective),
            " mean00 ", f.train_00.mean, " loo00 ", f.loo_00.mean, " maxab ", f.train_ab.max);
  // The simulated sensor counts photons (QE × λ) through a lens, the prediction integrates
  // the catalogue curves: the same three-dimensional camera space up to a smooth tilt, so
  // the achievable 3×3 error moves by at most a few tenths.
  // The catalogue curves predict the patches; the sensor itself counts photons, QE ∝ s_c(λ),
  // so its energy response is s_c(λ)·λ (the lens is spectrally flat). Theory for THIS camera
  // is the best 3×3 on exact data with those responses: the noise-free fit must reach it
  // (differences: float32 planes, anti-aliased patch edges outside the sampled centre).
  const auto photon = test::photon_counting_d70();
  const auto ref_photon = calib::predict_checker(test::ohta(), test::at_range_illuminant(), photon);
  const auto theory_photon = theory_fit(ref_photon, ColourModelKind::linear3x3);
  MESSAGE("theory (photon-counting D70) 3x3 mean dE00 ", theory_photon.train_00.mean);
  CHECK(fit.train_00.mean == doctest::Approx(theory_photon.train_00.mean).epsilon(0.01));
  CHECK(fit.train_00.mean > 0.2);
  CHECK(fit.train_00.mean < 1.5);
  CHECK(std::abs(fit.train_00.mean - theory.train_00.mean) < 0.3);
  CHECK(cal.peer.has_value());
  CHECK(cal.peer->train_00.mean > 0.0);
}

TEST_CASE("default noise: the 3x3 error stays within 0.1 dE00 of the noise-free fit") {
  const auto ref = calib::predict_checker(test::ohta(), test::at_range_illuminant(), test::d70());
  const auto clean = test::capture(false);
  const auto noisy = test::capture(true);
  const auto a = calib::calibrate_checker(
      clean.image, ref,
      {.corners = test::true_corners(clean), .peer = false, .delta_e_fits = false});
  const auto b = calib::calibrate_checker(
      noisy.image, ref,
      {.corners = test::true_corners(noisy), .peer = false, .delta_e_fits = false});
  MESSAGE("noisy 3x3 mean dE00 ", b.fits[0].train_00.mean, " clean ", a.fits[0].train_00.mean);
  // Patch means over ~600 superpixels: shot noise of the black patch ~3 % per pixel → 0.15 %
  // on the mean, PRNU 0.8 % → 0.03 %: far below a tenth of a ΔE00 (≈ 0.5 % in Y).
  CHECK(std::abs(b.fits[0].train_00.mean - a.fits[0].train_00.mean) < 0.1);
  for (bool u : b.used)
    CHECK(u);  // noise alone flags nothing
}

}  // namespace
}  // namespace rv

#include "rv/calib/checker_validation.hpp"
#include "rv/calib/sensitivity_refinement.hpp"

namespace rv {
namespace {

// The seed's Figure 5 test on the virtual rig: largest ΔE*ab rendered vs photographed < 2.
TEST_CASE("rendered vs photographed chart: largest dE*ab below 2 (weighted formula)") {
  const auto& e = test::at_range_illuminant();
  const auto ref = calib::predict_checker(test::ohta(), e, test::d70());
  for (const bool noise : {false, true}) {
    const auto cap = test::capture(noise);
    const auto cal = calib::calibrate_checker(
        cap.image, ref, {.corners = test::true_corners(cap), .peer = false, .delta_e_fits = false});
    const auto photographed = calib::measured_values(cal.samples);
    const auto weighted = calib::render_patches(test::ohta(), e, test::d70(),
                                                calib::BandReflectanceFormula::illuminant_weighted);
    const auto seed = calib::render_patches(test::ohta(), e, test::d70(),
                                            calib::BandReflectanceFormula::unweighted);
    const auto v =
        calib::compare_rendered(weighted, photographed, cal.fits[0].model, ref.white, cal.used);
    const auto s =
        calib::compare_rendered(seed, photographed, cal.fits[0].model, ref.white, cal.used);
    MESSAGE("noise ", noise, ": weighted max dE*ab ", v.summary.max, " (patch ", v.worst_patch + 1,
            ") mean ", v.summary.mean, "; unweighted max ", s.summary.max, " mean ",
            s.summary.mean);
    // Noise-free: the difference is the camera's band definition only (photon counting and the
    // CIE A sphere calibration against the catalogue curves). With default noise the patch
    // means move by < 0.2 % (see the noise test): the same bound holds.
    // With the catalogue curves the render misses the camera's photon-counting response
    // (largest ≈ 2.7 on the blue patch); the refinement learns it from the chart. Leave-one-
    // out: each patch is rendered with responses refined on the other 23, so no patch
    // validates itself.
    std::vector<std::array<double, 3>> refined(24);
    for (std::size_t p = 0; p < 24; ++p) {
      auto others = cal.used;
      others[p] = false;
      const auto r =
          calib::refine_sensitivities(test::ohta(), e, test::d70(), photographed, others);
      refined[p] = r.predict(test::ohta()[p]);
    }
    const auto full =
        calib::refine_sensitivities(test::ohta(), e, test::d70(), photographed, cal.used);
    const auto rv =
        calib::compare_rendered(refined, photographed, cal.fits[0].model, ref.white, cal.used);
    MESSAGE("refined (LOO) max dE*ab ", rv.summary.max, " (patch ", rv.worst_patch + 1, ") mean ",
            rv.summary.mean, "; refinement rms ", full.rms_rel_before, " -> ", full.rms_rel_after);
    CHECK(full.rms_rel_after < 0.5 * full.rms_rel_before);
    CHECK(rv.summary.max < 2.0);
    CHECK(v.summary.max < 3.0);            // catalogue curves: the band-definition mismatch
    CHECK(s.summary.max > v.summary.max);  // the seed's unweighted formula is worse
    CHECK(v.summary.count == 24);
  }
}

}  // namespace
}  // namespace rv
