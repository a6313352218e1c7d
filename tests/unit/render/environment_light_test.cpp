// The measured field as a light: its sampling density, coarsening and the sun's removal.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "rv/render/environment_light.hpp"
#include "rv/render/sampling.hpp"

namespace {
using rv::Vec3;
constexpr double kDeg = std::numbers::pi / 180.0;

rv::image::RadianceImage gradient_map(std::size_t height) {
  const auto grid = rv::sphere::LatLongGrid::with_height(height);
  rv::image::RadianceImage map(grid.width(), grid.height(),
                               {{.name = "R"}, {.name = "LWIR", .unit = "W m-2 sr-1"}});
  for (std::size_t y = 0; y < grid.height(); ++y)
    for (std::size_t x = 0; x < grid.width(); ++x) {
      map.plane("R")[y * grid.width() + x] = static_cast<float>(1.0 + double(x) + 10.0 * double(y));
      map.plane("LWIR")[y * grid.width() + x] = static_cast<float>(30.0 + double(y));
    }
  return map;
}
}  // namespace

TEST_CASE("the map's sampling density is the one it samples with and integrates to one") {
  const auto map = gradient_map(16);
  const rv::render::EnvironmentLight light(map, {"R", "LWIR"});
  double total = 0;
  for (std::size_t y = 0; y < 16; ++y)
    for (std::size_t x = 0; x < 32; ++x) {
      const auto c = light.grid().direction(x, y);
      total += light.pdf_sr({c[0], c[1], c[2]}) * light.grid().solid_angle_sr(y);
    }
  CHECK(total == doctest::Approx(1.0).epsilon(1e-12));
  rv::render::RandomStream random(1, 2, 3);
  for (int i = 0; i < 1000; ++i) {
    const auto s = light.sample(random.uniform(), random.uniform());
    REQUIRE(s.pdf_sr > 0);
    CHECK(rv::norm(s.direction) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(s.pdf_sr == doctest::Approx(light.pdf_sr(s.direction)).epsilon(1e-9));
  }
}

TEST_CASE("a black field has no samples, and coarsening keeps the field's integral") {
  const auto black = rv::render::EnvironmentLight::uniform(8, {0.0});
  CHECK(black.sample(0.3, 0.7).pdf_sr == 0.0);
  const auto map = gradient_map(32);
  const rv::render::EnvironmentLight fine(map, {"R", "LWIR"});
  const auto coarse = fine.coarsened(8);
  CHECK_THROWS_AS(fine.coarsened(7), rv::Error);
  for (std::size_t b = 0; b < 2; ++b) {
    double a = 0, c = 0;
    for (std::size_t p = 0; p < fine.grid().pixel_count(); ++p)
      a += double(fine.pixel_radiance(p)[b]) * fine.grid().solid_angle_sr(p / fine.grid().width());
    for (std::size_t p = 0; p < coarse.grid().pixel_count(); ++p)
      c += double(coarse.pixel_radiance(p)[b]) *
           coarse.grid().solid_angle_sr(p / coarse.grid().width());
    CHECK(c == doctest::Approx(a).epsilon(1e-6));  // float storage of the coarse pixels
  }
}

TEST_CASE("taking the sun disk out of a map removes its irradiance and keeps the sky") {
  const auto grid =
      rv::sphere::LatLongGrid::with_height(512);  // 0.35° pixels: the disk spans a few
  rv::image::RadianceImage map(grid.width(), grid.height(), {{.name = "R"}});
  for (auto& v : map.plane("R"))
    v = 0.1f;
  const Vec3 sun_dir{std::sin(50 * kDeg) * std::sin(200 * kDeg),
                     std::sin(50 * kDeg) * std::cos(200 * kDeg), std::cos(50 * kDeg)};
  const rv::render::SunDisk sun{sun_dir, 0.2666 * kDeg, {1.0e4}};
  // Paint the disk (the same subsampling in reverse), then take it out.
  rv::render::SunDisk negative = sun;
  negative.radiance = {-1.0e4};
  rv::image::RadianceImage painted = map;
  rv::render::remove_sun_disk(painted, {"R"}, negative);
  double painted_irradiance = 0;
  for (std::size_t p = 0; p < grid.pixel_count(); ++p)
    painted_irradiance +=
        (double(painted.plane("R")[p]) - 0.1) * grid.solid_angle_sr(p / grid.width());
  // Subsample cells of 1/32 of the disk radius: the disk's area is found to ~0.5 %.
  CHECK(painted_irradiance == doctest::Approx(1.0e4 * sun.solid_angle_sr()).epsilon(0.02));
  const auto removal = rv::render::remove_sun_disk(painted, {"R"}, sun);
  CHECK(removal.pixels_touched > 0);
  CHECK(removal.pixels_clamped == 0);
  CHECK(removal.removed_normal_irradiance[0] == doctest::Approx(painted_irradiance).epsilon(1e-5));
  for (std::size_t p = 0; p < grid.pixel_count(); ++p)
    REQUIRE(painted.plane("R")[p] == doctest::Approx(0.1).epsilon(1e-3));
}

TEST_CASE("uniform cone samples stay inside the sun and 1 − cos stays exact for tiny angles") {
  const Vec3 axis = rv::normalized(Vec3{0.2, -0.4, 0.9});
  const rv::render::SunDisk sun{axis, 0.2666 * kDeg, {1.0}};
  rv::render::RandomStream random(9, 9, 9);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 d = rv::render::sample_uniform_cone(axis, sun.one_minus_cos_radius(),
                                                   random.uniform(), random.uniform());
    CHECK(rv::norm(d) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(std::acos(std::min(1.0, rv::dot(d, axis))) <= 0.2666 * kDeg * (1 + 1e-6));
  }
  CHECK(rv::render::one_minus_cos(1e-6) == doctest::Approx(0.5e-12).epsilon(1e-9));
  CHECK(sun.solid_angle_sr() == doctest::Approx(6.8e-5).epsilon(0.01));
}
