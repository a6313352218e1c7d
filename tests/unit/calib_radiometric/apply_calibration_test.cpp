// apply-calib against the virtual rig: a sphere frame that was not part of the fit (same
// sensor, fresh noise) is turned into band radiance, which must equal the certificate's band
// radiance within the stated per-photosite uncertainty; saturated photosites are masked.
#include <doctest/doctest.h>

#include <cmath>

#include "rv/calib/apply_calibration.hpp"
#include "rv/calib/flat_field.hpp"
#include "rv/calib/radiometric_json.hpp"
#include "rv/calib/sphere_fit.hpp"
#include "sphere_sim.hpp"

namespace {

using rv::calib::apply_radiometric_calibration;
using rv::calib::ApplyInput;

struct Fixture {
  rv::test::SphereSimSetup setup{};
  rv::test::SphereSim fit_series{}, check_series{};
  rv::calib::SphereFitResult fit{};
  Fixture() {
    fit_series = rv::test::simulate_sphere_series(setup, rv::test::test_sensor(3));
    fit = rv::calib::fit_sphere(fit_series.frames, fit_series.band_radiance, {.block_px = 8});
    rv::test::SphereSimSetup fresh = setup;
    fresh.seed = 977;  // new temporal noise; the sensor (PRNU, shutter errors) is the same
    fresh.frames_per_step = 1;
    check_series = rv::test::simulate_sphere_series(fresh, rv::test::test_sensor(3));
  }
  // Frame of setting s at exposure index e (the sim writes settings × exposures, in order).
  const rv::calib::SphereFrame& frame(std::size_t s, std::size_t e) const {
    return check_series.frames[s * setup.exposures_s.size() + e];
  }
};

struct ZStats {
  double mean = 0.0, rms = 0.0;
  std::size_t n = 0;
};

// z = (L − L_certificate) / u over every unmasked photosite.
ZStats z_scores(const rv::image::RadianceImage& img, const std::array<double, 3>& truth) {
  ZStats z;
  double sum = 0.0, sum2 = 0.0;
  for (const std::string band : {"R", "G1", "G2", "B"}) {
    const double l_true = band == "R" ? truth[0] : band == "B" ? truth[2] : truth[1];
    const auto& l = img.plane(band);
    const auto& u = img.extra_plane("uncertainty." + band);
    const auto& sat = img.extra_plane("saturated." + band);
    for (std::size_t i = 0; i < l.size(); ++i) {
      if (sat[i] != 0.0f)
        continue;
      const double zi = (static_cast<double>(l[i]) - l_true) / static_cast<double>(u[i]);
      sum += zi;
      sum2 += zi * zi;
      ++z.n;
    }
  }
  z.mean = sum / static_cast<double>(z.n);
  z.rms = std::sqrt(sum2 / static_cast<double>(z.n));
  return z;
}

}  // namespace

TEST_CASE("apply-calib reproduces the certificate's band radiance within the stated uncertainty") {
  const Fixture fx;
  // The noise model apply-calib uses, against the simulator's truth (PRNU 0.8 %, K = 1/9.8
  // DN/e): fitted from ~10⁵ photosite variances, each within 10 %. Before the block variances
  // were taken about a plane, the vignetting slope inflated the PRNU to 1.36 % (rms z 0.70).
  for (const auto& c : fx.fit.channels) {
    CHECK(c.noise.prnu_rel == doctest::Approx(fx.fit_series.params.prnu_sigma).epsilon(0.1));
    CHECK(c.noise.shot_dn_per_e ==
          doctest::Approx(1.0 / fx.fit_series.params.gain_e_per_dn).epsilon(0.1));
  }
  // Setting 0 at 1/15 s (≈ 19 % of the span in green) and 1/4 s (≈ 70 %): shot-noise and
  // PRNU dominated respectively.
  for (const std::size_t e : {3U, 4U}) {
    const auto& f = fx.frame(0, e);
    rv::calib::ApplySummary summary;
    const auto img = apply_radiometric_calibration(fx.fit,
                                                   {.mosaic = &f.mosaic,
                                                    .saturated = &f.saturated,
                                                    .nominal_exposure_s = f.nominal_exposure_s,
                                                    .flat_field = nullptr,
                                                    .name = f.name},
                                                   &summary);
    img.validate();  // finite everywhere
    CHECK(img.width() == 48);
    CHECK(img.bands()[0].unit == "W m-2 sr-1 nm-1");
    CHECK(summary.saturated_photosites == 0);
    const ZStats z = z_scores(img, fx.check_series.band_radiance[0]);
    INFO("exposure " << f.nominal_exposure_s << " s: mean z " << z.mean << ", rms z " << z.rms
                     << " over " << z.n);
    MESSAGE("exposure " << f.nominal_exposure_s << " s: mean z " << z.mean << ", rms z " << z.rms);
    // 6144 photosites: the sampling error of the mean z is 1/√N = 0.013 and of the rms
    // 1/√(2N) = 0.009. The calibration's own error is common to all photosites (≈ 0.1 % against
    // ≈ 1–2 % per photosite, ≤ 0.1 in z) and the noise model is fitted from block variances
    // (a few % in variance). Tolerances: |mean| < 0.15, rms within 0.9–1.1; a σ off by 15 %
    // or a 0.3 % radiance bias fails.
    CHECK(std::abs(z.mean) < 0.15);
    CHECK(z.rms > 0.9);
    CHECK(z.rms < 1.1);
  }
}

TEST_CASE("apply-calib masks saturated photosites with 0, never NaN") {
  const Fixture fx;
  const auto& f = fx.frame(2, 4);  // the brightest setting at 1/4 s: far beyond saturation
  rv::calib::ApplySummary summary;
  const auto img = apply_radiometric_calibration(fx.fit,
                                                 {.mosaic = &f.mosaic,
                                                  .saturated = &f.saturated,
                                                  .nominal_exposure_s = f.nominal_exposure_s,
                                                  .flat_field = nullptr,
                                                  .name = f.name},
                                                 &summary);
  img.validate();
  CHECK(summary.saturated_photosites > 0);
  std::size_t masked = 0;
  for (const std::string band : {"R", "G1", "G2", "B"}) {
    const auto& sat = img.extra_plane("saturated." + band);
    for (std::size_t i = 0; i < sat.size(); ++i) {
      if (sat[i] == 0.0f)
        continue;
      ++masked;
      CHECK(img.plane(band)[i] == 0.0f);
      CHECK(img.extra_plane("uncertainty." + band)[i] == 0.0f);
      CHECK(img.saturated_mask()[i] == 1);
    }
  }
  CHECK(masked == summary.saturated_photosites);
}

TEST_CASE("apply-calib: JSON round trip, flat-field map, dark frame and refusals") {
  const Fixture fx;
  const auto& f = fx.frame(0, 4);
  const ApplyInput in{.mosaic = &f.mosaic,
                      .saturated = &f.saturated,
                      .nominal_exposure_s = f.nominal_exposure_s,
                      .flat_field = nullptr,
                      .name = f.name};
  const auto direct = apply_radiometric_calibration(fx.fit, in);
  const auto back = rv::calib::sphere_fit_from_json(
      rv::calib::to_json(fx.fit, nlohmann::json::object()), "c.json");
  const auto via_json = apply_radiometric_calibration(back, in);
  // Flat field from the fit's model, through its image form: the same V, so the same radiance.
  const auto flat = rv::calib::flat_field_from_image(
      rv::calib::flat_field_to_image(rv::calib::flat_field_from_fit(fx.fit), "c.json"), "f.exr");
  ApplyInput with_flat = in;
  with_flat.flat_field = &flat;
  const auto via_flat = apply_radiometric_calibration(fx.fit, with_flat);
  for (std::size_t i = 0; i < direct.pixel_count(); ++i) {
    const double l = static_cast<double>(direct.plane("G1")[i]);
    CHECK(static_cast<double>(via_json.plane("G1")[i]) == doctest::Approx(l).epsilon(1e-6));
    CHECK(static_cast<double>(via_flat.plane("G1")[i]) == doctest::Approx(l).epsilon(1e-6));
    // Without the R–V correlation the uncertainty changes, but only slightly: per-photosite
    // noise dominates.
    CHECK(static_cast<double>(via_flat.extra_plane("uncertainty.G1")[i]) ==
          doctest::Approx(static_cast<double>(direct.extra_plane("uncertainty.G1")[i]))
              .epsilon(0.05));
  }
  // A dark frame: zero and negative black-subtracted values stay as they are (finite, centred
  // on 0 radiance), nothing masked.
  const auto& dark = fx.fit_series.frames.back();
  REQUIRE(dark.setting == -1);
  const auto dimg =
      apply_radiometric_calibration(fx.fit, {.mosaic = &dark.mosaic,
                                             .saturated = &dark.saturated,
                                             .nominal_exposure_s = dark.nominal_exposure_s,
                                             .flat_field = nullptr,
                                             .name = dark.name});
  dimg.validate();
  CHECK(dimg.invalid_count() == 0);
  const ZStats z = z_scores(dimg, {0.0, 0.0, 0.0});
  CHECK(std::abs(z.mean) <
        0.2);  // this frame was in the fit; 1/√N = 0.013, black level fitted on it
  CHECK(z.rms == doctest::Approx(1.0).epsilon(0.15));
  // Refusals.
  ApplyInput wrong = in;
  wrong.nominal_exposure_s = 1.0 / 30;
  CHECK_THROWS_WITH(apply_radiometric_calibration(fx.fit, wrong),
                    doctest::Contains("does not cover this shutter speed"));
  rv::raw::RawMosaic small = f.mosaic;
  small.width = 48;
  small.dn.resize(48 * 64);
  wrong = in;
  wrong.mosaic = &small;
  wrong.saturated = nullptr;
  CHECK_THROWS_WITH(apply_radiometric_calibration(fx.fit, wrong),
                    doctest::Contains("calibrated sensor layout"));
  nlohmann::json bad = rv::calib::to_json(fx.fit, nlohmann::json::object());
  bad["channels"][1].erase("noise");
  CHECK_THROWS_WITH(rv::calib::sphere_fit_from_json(bad, "c.json"),
                    doctest::Contains("c.json: field 'channels[1].noise'"));
  bad = rv::calib::to_json(fx.fit, nlohmann::json::object());
  bad["schema"] = "rv.calib.ptc";
  CHECK_THROWS_WITH(rv::calib::sphere_fit_from_json(bad, "c.json"),
                    doctest::Contains("field 'schema'"));
}
