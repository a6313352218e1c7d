// The LWIR panorama against a sky the fill model does not share: a layered atmosphere with a
// temperature lapse and an exponential water-vapour profile, integrated along slant paths
// (radiative transfer, not the 1/cosθ grey-slab form the zenith fill fits).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/lwir/panorama.hpp"
#include "rv/sphere/sphere_map.hpp"

namespace rv::lwir {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

// Band radiance 8–12 µm of a blackbody, W m⁻² sr⁻¹ (Simpson, 400 intervals: the test's own).
double planck_band(double t_k) {
  constexpr double h = 6.62607015e-34, c = 2.99792458e8, k = 1.380649e-23;
  const auto b = [&](double lambda_m) {
    return 2 * h * c * c / std::pow(lambda_m, 5) / std::expm1(h * c / (lambda_m * k * t_k));
  };
  const double a = 8e-6, e = 12e-6;
  const int n = 400;
  const double dx = (e - a) / n;
  double sum = b(a) + b(e);
  for (int i = 1; i < n; ++i)
    sum += (i % 2 == 1 ? 4 : 2) * b(a + i * dx);
  return sum * dx / 3;
}

// The truth: L(θ) = ∫ B(T(z)) d(e^{−τ(z)/μ}) with T(z) = 288 K − 6.5 K/km z (217 K above
// 11 km) and κ(z) = κ₀ e^{−z/2 km}, zenith optical depth 1.1; 8-m layers to 24 km. Planck
// is tabulated per layer once, and L(θ) on 4001 zenith angles (interpolated linearly: the
// curve is smooth, the table error is below 1e-6 relative).
double sky_truth_exact(double zenith_rad) {
  static const std::vector<double> layer_planck = [] {
    std::vector<double> b;
    for (int i = 0; i < 3000; ++i)
      b.push_back(planck_band(std::max(217.0, 288.0 - 6.5e-3 * (i + 0.5) * 8.0)));
    return b;
  }();
  const double mu = std::cos(zenith_rad), scale_m = 2000, tau0 = 1.1;
  double l = 0, prev = 1;
  for (int i = 0; i < 3000; ++i) {
    const double trans = std::exp(-tau0 * (1 - std::exp(-(i + 1) * 8.0 / scale_m)) / mu);
    l += layer_planck[static_cast<std::size_t>(i)] * (prev - trans);
    prev = trans;
  }
  return l;
}

double sky_truth(double zenith_rad) {
  constexpr int n = 4000;
  static const std::vector<double> table = [] {
    std::vector<double> t;
    for (int k = 0; k <= n; ++k)
      t.push_back(sky_truth_exact(std::min(0.5 * kPi * k / n, 0.5 * kPi - 1e-6)));
    return t;
  }();
  const double x = std::clamp(zenith_rad / (0.5 * kPi), 0.0, 1.0) * n;
  const auto k = std::min(static_cast<std::size_t>(x), static_cast<std::size_t>(n - 1));
  const double f = x - static_cast<double>(k);
  return (1 - f) * table[k] + f * table[k + 1];
}

struct Scene {
  double ground = 0.96 * planck_band(295.0);
  double radiance(const sphere::Direction& d) const {
    const double e = std::asin(std::clamp(d[2], -1.0, 1.0));
    return e < 0 ? ground : sky_truth(0.5 * kPi - e);
  }
};

// Renders a frame of the scene with the imager convention of docs/reference/lwir-panorama.md
// (written out here independently of FrameProjection).
LwirFrame render_frame(const Scene& scene, double az_deg, double el_deg, double noise,
                       std::mt19937& rng) {
  LwirFrame f;
  f.name = "az" + std::to_string(static_cast<int>(az_deg)) + "-el" +
           std::to_string(static_cast<int>(el_deg));
  f.geometry = {.width_px = 64, .height_px = 48, .horizontal_fov_deg = 48};
  f.pointing = {.azimuth_deg = az_deg, .elevation_deg = el_deg, .roll_deg = 0};
  f.noise_sigma = noise;
  const double a = az_deg * kDeg, e = el_deg * kDeg;
  const sphere::Direction fwd = {std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e)};
  const sphere::Direction right = {std::cos(a), -std::sin(a), 0};
  const sphere::Direction up = {-std::sin(e) * std::sin(a), -std::sin(e) * std::cos(a),
                                std::cos(e)};
  const double focal = 32 / std::tan(24 * kDeg);
  std::normal_distribution<double> n(0, 1);
  for (std::size_t j = 0; j < 48; ++j)
    for (std::size_t i = 0; i < 64; ++i) {
      const double x = (static_cast<double>(i) + 0.5 - 32) / focal,
                   y = -(static_cast<double>(j) + 0.5 - 24) / focal;
      sphere::Direction d{};
      for (std::size_t k = 0; k < 3; ++k)
        d[k] = fwd[k] + x * right[k] + y * up[k];
      const double norm = std::hypot(d[0], d[1], d[2]);
      for (auto& c : d)
        c /= norm;
      f.radiance.push_back(static_cast<float>(scene.radiance(d) + noise * n(rng)));
    }
  return f;
}

std::vector<LwirFrame> tripod_passes(const Scene& scene, double noise) {
  std::mt19937 rng(11);
  std::vector<LwirFrame> frames;
  for (const double el : {-20.0, 10.0, 40.0})
    for (int k = 0; k < 12; ++k)
      frames.push_back(render_frame(scene, 30.0 * k + (el > 0 ? 0 : 15), el, noise, rng));
  return frames;
}

TEST_CASE(
    "tripod passes stitch to the truth, the zenith is filled from the fitted clear-sky model") {
  const Scene scene;
  const double noise = 0.02;  // W m⁻² sr⁻¹, ~0.1 % of the sky: a good microbolometer's NETD scale
  const auto frames = tripod_passes(scene, noise);
  const PanoramaResult r = stitch_panorama(frames, {.height = 90});
  const auto grid = sphere::check_sphere_map(r.map, "panorama");
  const auto stats = sphere::sphere_statistics(r.map);
  double total = 0;
  for (const double o : stats.solid_angle_sr)
    total += o;
  CHECK(std::abs(total / (4 * kPi) - 1) < 1e-12);
  CHECK(r.filled_pixels > 0);
  REQUIRE(r.clear_sky);
  MESSAGE("clear sky: L0 " << r.clear_sky->l0 << " eps_z " << r.clear_sky->zenith_emissivity
                           << " rms " << r.clear_sky->rms_residual);
  double worst_measured = 0, worst_filled = 0, zenith_filled = 0;
  for (std::size_t y = 0; y < grid.height(); ++y)
    for (std::size_t x = 0; x < grid.width(); ++x) {
      const std::size_t i = r.map.index(x, y);
      const auto p = sphere::provenance_at(r.map, i);
      if (p == sphere::Provenance::invalid)
        continue;
      const double e = grid.elevation_rad(y);
      // Rows that straddle the horizon mix sky and ground within the pixel: not compared.
      if (std::abs(e) < 2.5 * kDeg)
        continue;
      const double truth = scene.radiance(grid.direction(x, y));
      const double rel = std::abs(static_cast<double>(r.map.plane(0)[i]) / truth - 1);
      if (p == sphere::Provenance::measured)
        worst_measured = std::max(worst_measured, rel);
      if (p == sphere::Provenance::filled) {
        worst_filled = std::max(worst_filled, rel);
        if (y == 0)
          zenith_filled = rel;
      }
    }
  MESSAGE("worst relative error: measured " << worst_measured << ", filled " << worst_filled
                                            << ", zenith row " << zenith_filled);
  // Measured: noise (0.1 %) and bilinear interpolation of a smooth sky: below 1 %.
  CHECK(worst_measured < 0.01);
  // Filled: the grey-slab form against a lapse-rate atmosphere, extrapolated from 58° to the
  // zenith: within 3 %.
  CHECK(worst_filled < 0.03);
  CHECK(stats.upper_invalid_projected_sr == 0.0);  // nothing left unfilled above the horizon
}

TEST_CASE(
    "a uniform scene stitches uniform, seams leave no disagreement, no zenith fill means invalid "
    "zenith") {
  std::vector<LwirFrame> frames;
  std::mt19937 rng(3);
  for (const double el : {0.0, 35.0})
    for (int k = 0; k < 10; ++k) {
      LwirFrame f;
      f.name = "flat";
      f.geometry = {.width_px = 40, .height_px = 30, .horizontal_fov_deg = 50};
      f.pointing = {.azimuth_deg = 36.0 * k, .elevation_deg = el, .roll_deg = 7};
      f.radiance.assign(40 * 30, 30.0F);
      frames.push_back(f);
    }
  const PanoramaResult r = stitch_panorama(frames, {.height = 60, .fill_zenith = false});
  CHECK(r.filled_pixels == 0);
  CHECK(r.max_overlap_disagreement < 1e-5);
  for (std::size_t i = 0; i < r.map.pixel_count(); ++i)
    if (sphere::provenance_at(r.map, i) == sphere::Provenance::measured)
      CHECK(r.map.plane(0)[i] == doctest::Approx(30.0));
  CHECK(sphere::provenance_at(r.map, 0) == sphere::Provenance::invalid);  // the zenith row
}

TEST_CASE("looking straight up and rolled frames project without NaN, bad input is refused") {
  LwirFrame up;
  up.name = "zenith";
  up.geometry = {.width_px = 16, .height_px = 16, .horizontal_fov_deg = 60};
  up.pointing = {.azimuth_deg = 0, .elevation_deg = 90, .roll_deg = 33};
  up.radiance.assign(256, 5.0F);
  const FrameProjection p(up);
  const auto centre = p.project({0, 0, 1});
  REQUIRE(centre);
  CHECK(centre->u == doctest::Approx(8.0));
  CHECK(centre->v == doctest::Approx(8.0));
  CHECK_FALSE(p.project({0, 0, -1}));
  CHECK_FALSE(p.project({1, 0, 0}));

  LwirFrame bad = up;
  bad.radiance.pop_back();
  CHECK_THROWS_WITH_AS((void)FrameProjection(bad), doctest::Contains("zenith"), Error);
  bad = up;
  bad.geometry.horizontal_fov_deg = 0;
  CHECK_THROWS_AS((void)FrameProjection(bad), Error);
  CHECK_THROWS_AS((void)stitch_panorama({}, {}), Error);
  // A sky seen only at one elevation cannot be extrapolated to the zenith: said, not guessed.
  LwirFrame flat = up;
  flat.pointing = {.azimuth_deg = 0, .elevation_deg = 5, .roll_deg = 0};
  flat.geometry.horizontal_fov_deg = 2;
  CHECK_THROWS_WITH_AS((void)stitch_panorama({flat}, {.height = 90}),
                       doctest::Contains("clear-sky"), Error);
}

TEST_CASE("the clear-sky fit recovers its own model and refuses a sky brighter at the zenith") {
  std::vector<ClearSkySample> s;
  for (int k = 0; k < 30; ++k) {
    const double th = (5 + 2.8 * k) * kDeg;
    s.push_back({th, 30.0 * (1 - std::pow(1 - 0.7, 1 / std::cos(th))), 1.0});
  }
  const ClearSkyFit fit = fit_clear_sky(s);
  CHECK(fit.l0 == doctest::Approx(30.0).epsilon(1e-8));
  CHECK(fit.zenith_emissivity == doctest::Approx(0.7).epsilon(1e-8));
  for (auto& p : s)
    p.radiance = 20.0 + 20.0 * std::cos(p.zenith_rad);  // brightest overhead: a cloud
  CHECK_THROWS_WITH_AS((void)fit_clear_sky(s), doctest::Contains("brighter"), Error);
}

}  // namespace
}  // namespace rv::lwir
