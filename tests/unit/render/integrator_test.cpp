// The integrator: furnace and thermal validations, stiff cases (narrow lobes lit by the sun
// alone, grazing sun), degenerate geometry, determinism, convergence records, interreflection.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rv/brdf/lambertian.hpp"
#include "rv/brdf/microfacet_ggx.hpp"
#include "rv/brdf/sandford_robertson.hpp"
#include "rv/geometry/tank_model.hpp"
#include "rv/render/integrator.hpp"
#include "rv/render/validation.hpp"
#include "validation_scenes.hpp"

namespace {
using rv::Vec3;
namespace render = rv::render;
constexpr double kDeg = std::numbers::pi / 180.0;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

Vec3 from_zenith_azimuth(double zenith_deg, double azimuth_deg) {
  return {std::sin(zenith_deg * kDeg) * std::sin(azimuth_deg * kDeg),
          std::sin(zenith_deg * kDeg) * std::cos(azimuth_deg * kDeg), std::cos(zenith_deg * kDeg)};
}

// A horizontal facet lit by the sun alone (the map black), with the given coating.
std::unique_ptr<render::detail::OwnedScene> sun_only_facet(std::unique_ptr<rv::brdf::Brdf> coating,
                                                           const Vec3& sun_dir,
                                                           double sun_radiance) {
  auto owned = render::detail::make_owned_scene(
      render::detail::facet_mesh({0, 0, 0}, {0, 0, 1}, 4.0), std::move(coating),
      std::make_unique<render::EnvironmentLight>(render::EnvironmentLight::uniform(8, {0.0})),
      {"R"}, {"W m-2 sr-1 nm-1"});
  owned->scene.groups.front().sun = render::SunDisk{sun_dir, 0.2666 * kDeg, {sun_radiance}};
  return owned;
}

struct Comparison {
  double reference, sampled, sigma;
};

Comparison compare(const render::detail::OwnedScene& owned, const Vec3& eye, const Vec3& target,
                   std::size_t samples, std::size_t rings) {
  render::RenderSettings settings;
  settings.mode = render::RenderMode::reference;
  settings.reference_sun_rings = rings;
  const render::ReferenceQuadrature quadrature(owned.scene, settings);
  const Vec3 d = rv::normalized(target - eye);
  const auto ref = quadrature.radiance(eye, d);
  const auto mc = render::sampled_radiance(owned.scene, eye, d, samples, 21);
  REQUIRE(ref);
  REQUIRE(mc);
  return {ref->front(), mc->mean.front(), mc->standard_error.front()};
}
}  // namespace

TEST_CASE(
    "furnace: a diffuse cube in a uniform field renders R·B (reference to 1e-6, sampled within its "
    "error)") {
  render::FurnaceOptions options;
  // Under the sanitizers the sampled rows get fewer samples and a correspondingly wider
  // precision target (σ ∝ 1/√N); the reference rows are unchanged.
  options.samples = kSanitized ? 20000 : 200000;
  options.sampled_precision_target = kSanitized ? 3.5e-3 : 1e-3;
  const render::FurnaceValidation v = render::validate_furnace(options);
  REQUIRE(v.rows.size() == 16);
  for (const auto& row : v.rows) {
    CAPTURE(row.reflectance);
    CAPTURE(row.view_angle_deg);
    CHECK(row.reference_relative_error <= 1e-6);
    CHECK(std::abs(row.sampled - row.expected) <= 4 * row.sampled_standard_error);
    CHECK(row.sampled_standard_error / row.expected <= options.sampled_precision_target);
  }
  CHECK(v.image_pixels_checked > 100);
  CHECK(v.image_max_relative_error <= 1.1e-6);
  CHECK(v.passed);
}

TEST_CASE(
    "thermal: isothermal renders exactly T; a cold sky lowers apparent temperatures with the "
    "coating's sign") {
  const render::ThermalValidation v =
      render::validate_thermal({.samples = kSanitized ? 4000 : 20000});
  REQUIRE(v.rows.size() == 14);
  for (const auto& row : v.rows) {
    CAPTURE(row.coating);
    CAPTURE(row.facet);
    CAPTURE(row.physical_k);
    CHECK(std::abs(row.rendered_k - row.predicted_k) <= row.tolerance_k);
    if (row.facet == "isothermal")
      CHECK(row.rendered_k == doctest::Approx(row.physical_k).epsilon(1e-5));
    if (row.facet == "glacis 45°")
      CHECK(row.rendered_k < row.physical_k);  // the cold sky
  }
  CHECK(v.signs_as_expected);
  CHECK(v.passed);
}

TEST_CASE("stiff: a GGX α = 0.005 lobe lit by the sun disk alone converges to the reference") {
  const Vec3 sun = from_zenith_azimuth(30, 0);
  auto owned = sun_only_facet(std::make_unique<rv::brdf::MicrofacetGgxBrdf>(
                                  rv::brdf::GgxParameters{.alpha = {0.005}, .n = {1.5}}),
                              sun, 2.0e4);
  const std::size_t samples = kSanitized ? 4000 : 40000;
  // On the highlight, and 0.4° and 1.5° off it (the lobe's flank and tail).
  for (const double offset_deg : {0.0, 0.4, 1.5}) {
    CAPTURE(offset_deg);
    const Vec3 view = from_zenith_azimuth(30 + offset_deg, 180);
    const Comparison c = compare(*owned, view * 20.0, {0, 0, 0}, samples, 64);
    REQUIRE(c.reference > 0);
    // Reference: 64 rings × 256 sectors on a 0.27° disk, cells of ~0.004°, far finer than the
    // lobe (~0.6°): its error is below 0.2 %. Sampled: four standard errors.
    CHECK(std::abs(c.sampled - c.reference) <= 4 * c.sigma + 2e-3 * c.reference);
    // The stated error must describe the estimate (no heavy tail of fireflies): 8 independent
    // runs scatter as their reported σ says.
    std::vector<double> means;
    double sigma_sum = 0;
    for (std::uint64_t seed = 0; seed < 8; ++seed) {
      const auto r =
          render::sampled_radiance(owned->scene, view * 20.0, -view, samples / 8, 100 + seed);
      means.push_back(r->mean.front());
      sigma_sum += r->standard_error.front();
    }
    double mean = 0, var = 0;
    for (double m : means)
      mean += m / 8;
    for (double m : means)
      var += (m - mean) * (m - mean) / 7;
    const double ratio = std::sqrt(var) / (sigma_sum / 8);
    CHECK(ratio > 0.3);
    CHECK(ratio < 2.5);  // 7 degrees of freedom: a 99.9 % interval of s/σ is about [0.3, 2.0]
  }
}

TEST_CASE(
    "stiff: a Sandford–Robertson lobe with a very small e, sun only, converges to the reference") {
  const Vec3 sun = from_zenith_azimuth(45, 90);
  auto owned = sun_only_facet(
      std::make_unique<rv::brdf::SandfordRobertsonBrdf>(rv::brdf::SandfordRobertsonParameters{
          .rho_d = {0.05}, .epsilon = {0.85}, .b = {0.2}, .e = {1e-4}}),
      sun, 2.0e4);
  for (const double offset_deg : {0.0, 1.0}) {
    CAPTURE(offset_deg);
    const Vec3 view = from_zenith_azimuth(45 + offset_deg, 270);
    const Comparison c = compare(*owned, view * 20.0, {0, 0, 0}, kSanitized ? 4000 : 40000, 64);
    REQUIRE(c.reference > 0);
    CHECK(std::abs(c.sampled - c.reference) <= 4 * c.sigma + 2e-3 * c.reference);
  }
}

TEST_CASE("stiff: the sun on the horizon, half of its disk below a horizontal facet") {
  const double elevation_deg = 0.1;  // less than the disk's 0.27° radius
  const Vec3 sun = from_zenith_azimuth(90 - elevation_deg, 120);
  auto owned = sun_only_facet(std::make_unique<rv::brdf::LambertianBrdf>(std::vector<double>{0.5}),
                              sun, 1.0e4);
  // Independent answer: (R/π) L ∫_disk max(0, sin e) dω on a fine grid of the disk in its own
  // polar coordinates (2000 × 2000 cells).
  const double radius = 0.2666 * kDeg;
  double integral = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double r = radius * (i + 0.5) / n;
    for (int j = 0; j < n; ++j) {
      const double phi = 2 * std::numbers::pi * (j + 0.5) / n;
      const double e = elevation_deg * kDeg + r * std::sin(phi);  // small-angle: elevation offset
      integral +=
          std::max(0.0, std::sin(e)) * std::sin(r) * (radius / n) * (2 * std::numbers::pi / n);
    }
  }
  const double expected = 0.5 / std::numbers::pi * 1.0e4 * integral;
  const Comparison c = compare(*owned, {0.3, -0.2, 5.0}, {0, 0, 0}, kSanitized ? 4000 : 40000, 64);
  // The small-angle disk geometry of the independent integral is good to ~1e-5; the
  // reference's cells cut by the horizon contribute ~1/64 of a ring each: 0.5 %.
  CHECK(c.reference == doctest::Approx(expected).epsilon(5e-3));
  CHECK(std::abs(c.sampled - expected) <= 4 * c.sigma + 5e-3 * expected);
  // Below the horizon: nothing.
  auto set = sun_only_facet(std::make_unique<rv::brdf::LambertianBrdf>(std::vector<double>{0.5}),
                            from_zenith_azimuth(91, 120), 1.0e4);
  const Comparison below = compare(*set, {0.3, -0.2, 5.0}, {0, 0, 0}, 1000, 16);
  CHECK(below.reference == 0.0);
  CHECK(below.sampled == 0.0);
}

TEST_CASE("degenerate triangles are counted, never hit, and leave no NaN in the image") {
  auto mesh = render::detail::box_mesh({-0.5, -0.5, 0.5}, {0.5, 0.5, 1.5});
  mesh.triangles.push_back({0, 0, 1});  // zero area
  mesh.triangles.push_back({1, 2, 1});
  mesh.triangle_material.resize(mesh.triangles.size(), 0);
  auto owned = render::detail::make_owned_scene(
      std::move(mesh), std::make_unique<rv::brdf::LambertianBrdf>(std::vector<double>{0.4}),
      std::make_unique<render::EnvironmentLight>(render::EnvironmentLight::uniform(16, {1.0})),
      {"R"}, {"W m-2 sr-1 nm-1"});
  CHECK(owned->rays->degenerate_triangle_count() == 2);
  const render::PinholeCamera camera({3, -3, 2.5}, {0, 0, 1}, {0, 0, 1}, 40, 24, 24);
  render::RenderSettings settings;
  settings.max_spp = 4;
  const auto result = render::render(owned->scene, camera, settings);
  for (const float v : result.image.plane(std::size_t{0})) {
    REQUIRE(std::isfinite(v));
    REQUIRE(v >= 0.0f);
  }
}

TEST_CASE("the image does not depend on the thread count, and the convergence record is honest") {
  auto owned = render::detail::make_owned_scene(
      render::detail::box_mesh({-0.5, -0.5, 0.5}, {0.5, 0.5, 1.5}),
      std::make_unique<rv::brdf::MicrofacetGgxBrdf>(
          rv::brdf::GgxParameters{.alpha = {0.3}, .n = {1.5}, .rho_d = {0.3}}),
      std::make_unique<render::EnvironmentLight>(render::EnvironmentLight::uniform(16, {1.0})),
      {"R"}, {"W m-2 sr-1 nm-1"});
  owned->scene.groups.front().sun =
      render::SunDisk{from_zenith_azimuth(40, 200), 0.2666 * kDeg, {3000.0}};
  const render::PinholeCamera camera({3, -3, 2.5}, {0, 0, 1}, {0, 0, 1}, 40, 20, 20);
  render::RenderSettings settings;
  settings.max_spp = 16;
  settings.threads = 1;
  const auto one = render::render(owned->scene, camera, settings);
  settings.threads = 2;
  const auto two = render::render(owned->scene, camera, settings);
  CHECK(one.image.plane(std::size_t{0}) == two.image.plane(std::size_t{0}));
  REQUIRE(one.convergence.size() == 4);  // 2, 4, 8, 16: both halves of a pixel always full
  CHECK(one.convergence.back().spp == 16);
  CHECK(one.stop_reason == "sample count reached");
  // Error ∝ 1/√spp: from 4 to 16 samples it halves (within the estimate's own scatter).
  const double ratio = one.convergence[3].relative_error[0] / one.convergence[1].relative_error[0];
  CHECK(ratio > 0.35);
  CHECK(ratio < 0.7);
  settings.target_error = one.convergence[2].relative_error[0] * 1.0001;
  const auto stopped = render::render(owned->scene, camera, settings);
  CHECK(stopped.stop_reason == "target error reached");
  CHECK(stopped.spp == 8);
}

TEST_CASE("the stated error matches the scatter of independent seeds within ±20 % (issue 21)") {
  // Diffuse (the control variate), Sandford–Robertson, GGX α = 0.005 under the tiny bright
  // sun, and LWIR, at 8 and 32 spp: 8 seeds each (the jackknife puts the measurement itself
  // within ~2–5 %).
  const render::ErrorCalibration v = render::validate_error_estimate();
  REQUIRE(v.rows.size() == 8);
  for (const auto& r : v.rows) {
    INFO(r.scene << " at " << r.spp << " spp: predicted " << r.predicted << ", measured "
                 << r.measured << " ± " << r.measured_sigma);
    CHECK(r.ratio >= 0.8);
    CHECK(r.ratio <= 1.2);
    // The independent-sample formula overstated it (the issue's 1.9–2.6×) on these scenes too.
    CHECK(r.independent_predicted > 1.1 * r.measured);
  }
  CHECK(v.passed);
}

TEST_CASE(
    "no negative radiance: pixel means the control variate pushed below zero are clamped and "
    "counted") {
  // A floor against a wall, Lambertian, in a uniform field, at 2 spp: the exact unoccluded
  // term minus a two-sample estimate of the light the wall blocks goes negative in some pixels.
  auto owned = render::detail::make_owned_scene(
      render::detail::corner_mesh(),
      std::make_unique<rv::brdf::LambertianBrdf>(std::vector<double>{0.8}),
      std::make_unique<render::EnvironmentLight>(render::EnvironmentLight::uniform(16, {1.0})),
      {"R"}, {"W m-2 sr-1 nm-1"});
  const render::PinholeCamera camera({0, -3, 3}, {0, 0.5, 0}, {0, 0, 1}, 50, 64, 64);
  render::RenderSettings settings;
  settings.max_spp = 2;
  const auto result = render::render(owned->scene, camera, settings);
  CHECK(result.negative_means_clamped > 0);
  const auto& plane = result.image.plane(std::size_t{0});
  CHECK(*std::min_element(plane.begin(), plane.end()) >= 0.0f);
  // Without the control variate nothing is subtracted, so nothing is clamped.
  settings.control_variate = false;
  CHECK(render::render(owned->scene, camera, settings).negative_means_clamped == 0);
}

TEST_CASE("interreflection adds light in a concave corner and never more than the field allows") {
  // A floor and a wall meeting at a right angle, white-ish, in a uniform field.
  auto floor = render::detail::corner_mesh();
  const double r = 0.8, field = 1.0;
  auto owned = render::detail::make_owned_scene(
      std::move(floor), std::make_unique<rv::brdf::LambertianBrdf>(std::vector<double>{r}),
      std::make_unique<render::EnvironmentLight>(render::EnvironmentLight::uniform(16, {field})),
      {"R"}, {"W m-2 sr-1 nm-1"});
  const Vec3 target{0, 0.8, 0};  // on the floor, 0.2 m from the wall
  const Vec3 eye{0, -3, 3};
  const std::size_t samples = kSanitized ? 4000 : 40000;
  const auto off =
      render::sampled_radiance(owned->scene, eye, rv::normalized(target - eye), samples, 3);
  owned->scene.interreflection = true;
  const auto on =
      render::sampled_radiance(owned->scene, eye, rv::normalized(target - eye), samples, 3);
  REQUIRE(off);
  REQUIRE(on);
  // Without the bounce the wall only blocks the field: L < R·B.
  CHECK(off->mean[0] < r * field * 0.9);
  // The bounce returns part of it: the wall (seen from here with a view factor ~0.4) sends
  // back about R·B·(its own unblocked share).
  CHECK(on->mean[0] > off->mean[0] + 10 * (on->standard_error[0] + off->standard_error[0]));
  CHECK(on->mean[0] < r * field);
}

TEST_CASE("a 10-million-triangle vehicle loads and renders (release builds only)") {
  if (kSanitized)
    return;  // minutes under the sanitizers; the geometry suite covers the BVH there
  auto mesh = rv::geometry::make_tank_model(
      {.subdivisions = rv::geometry::tank_subdivisions_for(10'000'000)});
  REQUIRE(mesh.triangle_count() >= 10'000'000);
  auto owned = render::detail::make_owned_scene(
      std::move(mesh), std::make_unique<rv::brdf::LambertianBrdf>(std::vector<double>{0.3}),
      std::make_unique<render::EnvironmentLight>(render::EnvironmentLight::uniform(32, {0.05})),
      {"R"}, {"W m-2 sr-1 nm-1"});
  owned->scene.groups.front().sun =
      render::SunDisk{from_zenith_azimuth(40, 120), 0.2666 * kDeg, {2.0e4}};
  const render::PinholeCamera camera({-14, -24, 5}, {0, 0, 1.1}, {0, 0, 1}, 20, 32, 32);
  render::RenderSettings settings;
  settings.max_spp = 2;
  const auto result = render::render(owned->scene, camera, settings);
  double covered = 0;
  for (const float c : result.image.extra_plane("coverage"))
    covered += double(c);
  CHECK(covered > 50);  // the tank fills a good part of the frame
  for (const float v : result.image.plane(std::size_t{0}))
    REQUIRE(std::isfinite(v));
}
