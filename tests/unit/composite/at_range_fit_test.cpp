// Issue 11's test: compositing on virtual-rig captures with known atmosphere — the
// aerial-perspective fit on the virtual rig's at-range boards recovers τ and the path
// radiance within 2 %. The at-range image is rendered here, only where the boards are, with
// the sim's perspective camera and the AtRangeScene's weights (what the at-range camera
// integrates), band-averaged with nikon-d200 responses; truth comes from the scene's truth
// JSON (slant ranges, horizon radiance, visibility), not from the fit's model.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "normal_deviates.hpp"
#include "rv/composite/atmosphere_fit.hpp"
#include "rv/image/radiance_image.hpp"
#include "rv/sim/at_range_scene.hpp"
#include "rv/sim/perspective_camera.hpp"
#include "rv/sim/world.hpp"
#include "rv/spectral/band.hpp"
#include "rv/spectral/band_average.hpp"

using namespace rv::composite;
namespace sim = rv::sim;
namespace spectral = rv::spectral;
using rv::Vec3;

namespace {

// The demo bundle's at-range image: 752 × 500 superpixels of the 1504 × 1000 photosites
// (15.6 µm: the virtual rig's scale 0.5 keeps the field of view) behind 300 mm, at the rig
// origin looking north, tilted down kAtRangeDepressionDeg (host/sim/captures/src/
// virtual_rig.cpp). Pinhole: the lens distortion does not matter to region means.
sim::PerspectiveCamera at_range_superpixel_camera() {
  const double depression = sim::kAtRangeDepressionDeg * std::numbers::pi / 180.0;
  sim::PerspectiveCamera camera;
  camera.focal_length_m = 0.3;
  camera.pixel_pitch_m = 31.2e-6;
  camera.width_px = 752;
  camera.height_px = 500;
  camera.position_m = {0.0, 0.0, 0.0};
  camera.orientation = sim::Rotation::from_columns(
      {1.0, 0.0, 0.0}, {0.0, -std::sin(depression), -std::cos(depression)},
      {0.0, std::cos(depression), -std::sin(depression)}, "range camera");
  return camera;
}

// Pixel rectangle of the part [across0, across1] (fractions of the width, left to right) of a
// target's face, shrunk by `margin` pixels so that no edge pixel mixes in the background.
PixelRect face_rect(const sim::PerspectiveCamera& camera, const sim::VerticalTarget& t,
                    double rig_height_m, double across0, double across1, double margin) {
  const double range = std::hypot(t.east_m, t.north_m);
  const Vec3 tangent{t.north_m / range, -t.east_m / range, 0.0};  // the rig's right
  const Vec3 bottom{t.east_m, t.north_m, -rig_height_m + t.bottom_above_ground_m};
  double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
  for (const double across : {across0, across1}) {
    for (const double up : {0.0, t.height_m}) {
      const auto p =
          sim::project(camera, bottom + (across - 0.5) * t.width_m * tangent + Vec3{0.0, 0.0, up});
      REQUIRE(p.has_value());
      u0 = std::min(u0, p->u_px);
      u1 = std::max(u1, p->u_px);
      v0 = std::min(v0, p->v_px);
      v1 = std::max(v1, p->v_px);
    }
  }
  const auto lo = [&](double v) { return static_cast<std::size_t>(std::ceil(v + margin)); };
  const auto hi = [&](double v) { return static_cast<std::size_t>(std::floor(v - margin)); };
  return {lo(u0), lo(v0), hi(u1), hi(v1)};
}

}  // namespace

TEST_CASE("virtual rig: the fit on the at-range boards recovers τ and L_path within 2 %") {
  const sim::World world{sim::WorldConfig{}};
  const sim::AtRangeScene scene(world, sim::default_at_range_layout());
  const auto truth = scene.truth_json();
  const auto& targets = scene.config().targets;
  REQUIRE(targets.at(0).name == "feature-board-near");
  REQUIRE(targets.at(1).name == "feature-board-far");
  const double rig_height_m = world.config().rig_height_m;
  const auto bands = spectral::load_band_set("nikon-d200");
  const std::size_t n_bands = bands.bands.size();

  // Each component's band average: the pixel's band radiance is then Σ w_i ⟨Φ_i⟩_k, the same
  // linear map the spectral camera applies before noise.
  const std::size_t n_components = scene.component_count();
  std::vector<std::vector<double>> component_band(n_components);
  for (std::size_t i = 0; i < n_components; ++i) {
    for (const auto& band : bands.bands) {
      component_band[i].push_back(spectral::band_average(scene.component_spectra()[i], band).value);
    }
  }
  std::vector<rv::image::BandInfo> infos;
  for (const auto& band : bands.bands)
    infos.push_back({.name = band.name});
  const auto camera = at_range_superpixel_camera();
  rv::image::RadianceImage image(camera.width_px, camera.height_px, infos);
  std::fill(image.invalid_mask().begin(), image.invalid_mask().end(), std::uint8_t{1});

  // Render each board's pixels (plus a pixel around) with one ray through each centre, with
  // 1 % Gaussian noise per pixel (about the shot noise of a well-exposed superpixel), so
  // that the regions' standard errors and York's weights are those of a real image.
  constexpr double kPixelNoise = 0.01;
  rv::test::NormalDeviates normal(2026);
  std::array<float, 64> w{};
  for (std::size_t b = 0; b < 2; ++b) {
    const auto box = face_rect(camera, targets[b], rig_height_m, 0.0, 1.0, -1.0);
    for (std::size_t y = box.y0; y < box.y1; ++y) {
      for (std::size_t x = box.x0; x < box.x1; ++x) {
        const auto ray =
            sim::pixel_ray(camera, static_cast<double>(x) + 0.5, static_cast<double>(y) + 0.5);
        scene.weights(ray.origin_m, ray.direction, std::span<float>(w.data(), n_components));
        for (std::size_t k = 0; k < n_bands; ++k) {
          double radiance = 0.0;
          for (std::size_t i = 0; i < n_components; ++i) {
            radiance += static_cast<double>(w[i]) * component_band[i][k];
          }
          image.plane(k)[image.index(x, y)] =
              static_cast<float>(radiance * (1.0 + kPixelNoise * normal()));
        }
        image.invalid_mask()[image.index(x, y)] = 0;
      }
    }
  }

  // Three pairs: the same column of the near and the far board, at their slant ranges.
  const double near_range_m = truth["targets"][0]["slant_range_m"].get<double>();
  const double far_range_m = truth["targets"][1]["slant_range_m"].get<double>();
  std::vector<FeaturePair> pairs;
  for (int c = 0; c < 3; ++c) {
    const double a0 = c / 3.0, a1 = (c + 1) / 3.0;
    pairs.push_back({.name = targets[0].reflectances[static_cast<std::size_t>(c)].name(),
                     .near_region = face_rect(camera, targets[0], rig_height_m, a0, a1, 2.0),
                     .near_range_m = near_range_m,
                     .far_region = face_rect(camera, targets[1], rig_height_m, a0, a1, 2.0),
                     .far_range_m = far_range_m});
  }
  const AtmosphereFit fit = fit_aerial_perspective(image, pairs);
  REQUIRE(fit.bands.size() == n_bands);
  CHECK(fit.path_length_m == doctest::Approx(far_range_m - near_range_m).epsilon(1e-12));

  // Truth: τ = e^{−3.912 Δs / V} (spectrally flat), L_path = L_h (1 − τ) with L_h the
  // horizon radiance in the boards' (common) direction, band-averaged like the image.
  const double visibility_m = truth["atmosphere"]["visibility_m"].get<double>();
  const double tau_true = std::exp(-3.912 * (far_range_m - near_range_m) / visibility_m);
  const spectral::Spectrum horizon(
      "horizon", truth["wavelength_nm"].get<std::vector<double>>(),
      truth["targets"][1]["horizon_radiance_w_m2_sr_nm"].get<std::vector<double>>(),
      "W m-2 sr-1 nm-1", "truth");
  for (std::size_t k = 0; k < n_bands; ++k) {
    const auto& band = bands.bands[k];
    const auto& f = fit.bands[k];
    CAPTURE(band.name);
    // The fit's premise, checked on the truth rather than assumed: the pairs' surfaces are
    // equally lit at both ranges (the layout puts the boards where the textured ground
    // lights them alike). Were they not, τ would come out scaled by E_far / E_near.
    const double e_near = spectral::band_average(scene.face_irradiance(0), band).value;
    const double e_far = spectral::band_average(scene.face_irradiance(1), band).value;
    CHECK(e_far / e_near == doctest::Approx(1.0).epsilon(1e-3));
    // Each region holds plenty of pixels (the far board's columns are ~16 × 12 px).
    for (const auto& p : f.pairs) {
      CHECK(p.near_pixels >= 100);
      CHECK(p.far_pixels >= 50);
    }
    const double path_true = spectral::band_average(horizon, band).value * (1.0 - tau_true);
    MESSAGE(band.name << ": tau " << f.transmittance << " ± " << f.sigma_transmittance << " (true "
                      << tau_true << ", rel. err " << f.transmittance / tau_true - 1.0
                      << "), L_path " << f.path_radiance << " (true " << path_true << ", rel. err "
                      << f.path_radiance / path_true - 1.0 << "), chi2/nu "
                      << f.reduced_chi_square);
    // Issue 11's tolerance: 2 %.
    CHECK(f.transmittance == doctest::Approx(tau_true).epsilon(0.02));
    CHECK(f.path_radiance == doctest::Approx(path_true).epsilon(0.02));
    // And within 4 of the fit's own (Birge-scaled) standard errors: the pixel noise, not the
    // scene, sets the error (the noise-free fit is within 0.03 %), so the σ must cover it.
    CHECK(std::abs(f.transmittance - tau_true) < 4.0 * f.uncertainty_scale * f.sigma_transmittance);
    CHECK(std::abs(f.path_radiance - path_true) <
          4.0 * f.uncertainty_scale * f.sigma_path_radiance);
    // The homogeneous-path model: β = 3.912 / V, L_h = the horizon radiance. β is −ln τ/Δs,
    // so its relative error is that of τ over |ln τ| = 0.21: 1 % of τ is 5 % of β.
    CHECK(f.model.extinction_resolved);
    CHECK(f.model.extinction_per_m == doctest::Approx(3.912 / visibility_m).epsilon(0.05));
    CHECK(f.model.horizon_radiance ==
          doctest::Approx(spectral::band_average(horizon, band).value).epsilon(0.05));
  }

  // The JSON carries every band and pair, all numbers finite (a NaN would be written null).
  const auto json = fit.to_json();
  REQUIRE(json["bands"].size() == n_bands);
  for (const auto& b : json["bands"]) {
    CHECK(b["transmittance"].is_number());
    CHECK(b["horizon_radiance_w_m2_sr_nm"].is_number());
    CHECK(b["pairs"].size() == 3);
    for (const auto& p : b["pairs"])
      CHECK(p["residual_w_m2_sr_nm"].is_number());
  }
  CHECK(json["feature_pairs"].size() == 3);
}

TEST_CASE("virtual rig: the boards' grass pads light them alike whatever the ground's seed") {
  // A capture's world takes a seed derived from the capture (the demo's was
  // 5355785570781487993): without the pads, its textured ground lit the far board 3.5 % less
  // than the near one in nikon-d200 R and 1.1 % more in B, and the pair fit's τ came out
  // scaled by that ratio. With them, the ground beyond 25 m is ~2–3 % of the ground's share
  // (at_range_scene.cpp), so the faces agree to ~0.1 %; 3e-3 leaves room for that.
  const auto bands = spectral::load_band_set("nikon-d200");
  for (const std::uint64_t seed :
       {std::uint64_t{5355785570781487993ULL}, std::uint64_t{2}, std::uint64_t{77}}) {
    CAPTURE(seed);
    sim::WorldConfig config;
    config.ground_seed = seed;
    const sim::World world{config};
    const sim::AtRangeScene scene(world, sim::default_at_range_layout());
    for (const auto& band : bands.bands) {
      CAPTURE(band.name);
      const double e_near = spectral::band_average(scene.face_irradiance(0), band).value;
      const double e_far = spectral::band_average(scene.face_irradiance(1), band).value;
      CHECK(e_far / e_near == doctest::Approx(1.0).epsilon(3e-3));
    }
  }
  // The pad replaces the texture where the ground is seen too: a ray from the rig to the
  // ground 10 m in front of the near board sees grass alone (before the air's share).
  const sim::World world{sim::WorldConfig{}};
  const auto layout = sim::default_at_range_layout();
  const sim::AtRangeScene scene(world, layout);
  const auto& names = world.component_names();
  const auto grass = static_cast<std::size_t>(
      std::find(names.begin(), names.end(), "ground_grass") - names.begin());
  REQUIRE(grass < names.size());
  const Vec3 ground{layout.targets[0].east_m, layout.targets[0].north_m - 10.0,
                    -world.config().rig_height_m};
  std::vector<float> w(scene.component_count());
  scene.weights({0.0, 0.0, 0.0}, ground, w);
  const double tau = scene.transmittance(rv::norm(ground));
  CHECK(w[grass] > 0.99 * tau);
  for (const auto& other : {"ground_dry_soil", "ground_gravel"}) {
    const auto i =
        static_cast<std::size_t>(std::find(names.begin(), names.end(), other) - names.begin());
    REQUIRE(i < names.size());
    CHECK(w[i] < 0.01);  // only the horizon's share, which holds no ground
  }
}
