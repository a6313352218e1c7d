// The Lambertian control variate: its exact irradiance, and that it changes the noise, not
// the answer.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "rv/brdf/lambertian.hpp"
#include "rv/render/exact_irradiance.hpp"
#include "rv/render/integrator.hpp"
#include "validation_scenes.hpp"

namespace {
using rv::Vec3;
namespace render = rv::render;

render::EnvironmentLight random_field(std::size_t height, std::uint64_t seed) {
  const auto grid = rv::sphere::LatLongGrid::with_height(height);
  rv::image::RadianceImage map(grid.width(), grid.height(), {{.name = "R"}, {.name = "G"}});
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t p = 0; p < grid.pixel_count(); ++p) {
    map.plane("R")[p] = static_cast<float>(u(rng));
    map.plane("G")[p] =
        static_cast<float>(p % 7 == 0 ? 50.0 * u(rng) : 0.1 * u(rng));  // a spiky field
  }
  return render::EnvironmentLight(map, {"R", "G"});
}
}  // namespace

TEST_CASE("the blocked-moment irradiance equals the pixel-by-pixel exact sum") {
  const auto field = random_field(128, 4);
  const render::ExactIrradiance exact(field);
  const render::ProjectedSolidAngles weights(field.grid());
  std::mt19937_64 rng(8);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 12; ++trial) {
    const Vec3 n = trial == 0   ? Vec3{0, 0, 1}
                   : trial == 1 ? Vec3{0, 0, -1}
                                : rv::normalized(Vec3{g(rng), g(rng), g(rng)});
    double e[2];
    exact.irradiance(n, e);
    double brute[2] = {0, 0};
    for (std::size_t y = 0; y < field.grid().height(); ++y)
      for (std::size_t x = 0; x < field.grid().width(); ++x) {
        const double w = weights.of_pixel(x, y, n);  // the adaptive rule, pixel by pixel
        for (int b = 0; b < 2; ++b)
          brute[b] += w * double(field.pixel_radiance(y * field.grid().width() + x)[b]);
      }
    // The block moments are the same sums regrouped; the pixels the horizon cuts use an
    // 8-point rule in elevation instead of the adaptive one: measured ~3e-7 of E on a 64-row
    // map, falling as the cube of the pixel size (~4e-8 here; ~1e-10 on a bundle's 1024 rows).
    CAPTURE(trial);
    CHECK(std::abs(e[0] - brute[0]) <= 1e-7 * brute[0]);
    CHECK(std::abs(e[1] - brute[1]) <= 1e-7 * brute[1]);
  }
}

TEST_CASE(
    "with the control variate a convex Lambertian body is exact, and a concave one unbiased and "
    "quieter") {
  const double r = 0.6;
  auto box = render::detail::make_owned_scene(
      render::detail::box_mesh({-0.5, -0.5, 0.5}, {0.5, 0.5, 1.5}),
      std::make_unique<rv::brdf::LambertianBrdf>(std::vector<double>{r, r}),
      std::make_unique<render::EnvironmentLight>(random_field(32, 1)), {"R", "G"},
      {"W m-2 sr-1 nm-1", "W m-2 sr-1 nm-1"});
  const Vec3 eye{0, 8, 1.2}, target{0, 0.5, 1.0};
  const auto with =
      render::sampled_radiance(box->scene, eye, rv::normalized(target - eye), 64, 5, true);
  const auto without =
      render::sampled_radiance(box->scene, eye, rv::normalized(target - eye), 20000, 5, false);
  REQUIRE(with);
  REQUIRE(without);
  for (int b = 0; b < 2; ++b) {
    // Nothing of a convex body is blocked: no sample adds anything to (ρ/π) E(n).
    // Every sample is (ρ/π) E(n) exactly; the standard error is the cancellation of the
    // running sums alone, ~√ε of the value.
    CHECK(with->standard_error[std::size_t(b)] <= 1e-7 * with->mean[std::size_t(b)]);
    CHECK(std::abs(with->mean[std::size_t(b)] - without->mean[std::size_t(b)]) <=
          4 * without->standard_error[std::size_t(b)]);
  }
  // A concave corner: both estimators agree within their errors, the control variate's is smaller.
  auto floor = render::detail::corner_mesh();
  auto corner = render::detail::make_owned_scene(
      std::move(floor), std::make_unique<rv::brdf::LambertianBrdf>(std::vector<double>{r, r}),
      std::make_unique<render::EnvironmentLight>(random_field(32, 2)), {"R", "G"},
      {"W m-2 sr-1 nm-1", "W m-2 sr-1 nm-1"});
  const Vec3 eye2{0, -3, 3}, target2{0, 0.8, 0};
  const auto d = rv::normalized(target2 - eye2);
  const auto cv = render::sampled_radiance(corner->scene, eye2, d, 20000, 9, true);
  const auto plain = render::sampled_radiance(corner->scene, eye2, d, 20000, 9, false);
  for (std::size_t b = 0; b < 2; ++b) {
    CHECK(std::abs(cv->mean[b] - plain->mean[b]) <=
          4 * std::hypot(cv->standard_error[b], plain->standard_error[b]));
    CHECK(cv->standard_error[b] < plain->standard_error[b]);
  }
}
