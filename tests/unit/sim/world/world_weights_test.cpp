#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/sim/world.hpp"
#include "world_test_support.hpp"

using rv::Vec3;
using rv::sim::World;
using rv::sim::WorldConfig;

TEST_CASE("the component layout of the CIE world") {
  const World world(WorldConfig{});
  const std::vector<std::string> expected{
      "sun_mu0", "sun_mu1",     "sun_mu2",         "sun_mu3",      "sun_mu4",      "sun_mu5",
      "sky",     "sky_aureole", "ground_dry_soil", "ground_grass", "ground_gravel"};
  CHECK(world.component_names() == expected);
  CHECK(world.component_count() == expected.size());
  CHECK(world.component_spectra().size() == expected.size());
  CHECK(world.component_index("sky_aureole") == 7u);
  CHECK_FALSE(world.component_index("moon").has_value());
  for (const auto& s : world.component_spectra()) {
    CHECK(s.wavelengths_nm() == world.wavelengths_nm());
    CHECK(s.unit() == "W m-2 sr-1 nm-1");
  }
  CHECK(world.wavelengths_nm().front() == 380.0);
  CHECK(world.wavelengths_nm().back() == 780.0);
  CHECK(world.wavelengths_nm().size() == 81);
}

TEST_CASE("weights() reproduces spectral_radiance() for random rays, in and out of the sun") {
  WorldConfig c;
  c.sun_direction_enu = world_test::direction_from_elevation(33.0, 215.0);
  c.cie_sky_type = 13;
  const World world(c);
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const Vec3 s = world.sun_direction_enu();
  const double alpha = world.sun_angular_radius_rad();
  int in_sun = 0;
  for (int i = 0; i < 400; ++i) {
    Vec3 d{gauss(rng), gauss(rng), gauss(rng)};
    if (i % 4 == 0) {
      // A quarter of the rays inside (or just around) the disk.
      d = rv::normalized(s +
                         1.2 * alpha * Vec3{gauss(rng), gauss(rng), gauss(rng)} / std::sqrt(3.0));
    }
    const Vec3 origin{uniform(rng) - 0.5, uniform(rng) - 0.5, uniform(rng) - 0.5};
    // Knots and points between them.
    const double lambda =
        (i % 2 == 0) ? 380.0 + 5.0 * static_cast<double>(i % 81) : 380.0 + 400.0 * uniform(rng);
    const double direct = world.spectral_radiance(origin, d, lambda);
    const double fast = world_test::radiance_from_weights(world, origin, d, lambda);
    CAPTURE(i);
    CAPTURE(lambda);
    REQUIRE(std::isfinite(direct));
    REQUIRE(direct > 0.0);
    // Float weights round each term to 6e-8 relative; the terms are all positive, so the sum
    // is within 1e-7 relative — 1e-6 is the tolerance.
    CHECK(fast == doctest::Approx(direct).epsilon(1e-6));
    std::vector<float> w(world.component_count());
    world.weights(origin, d, w);
    if (w[0] > 0.0f)
      ++in_sun;
  }
  CHECK(in_sun > 40);
}

TEST_CASE("weights are cheap lookups: exact values at the zenith, the horizon and below") {
  const World world(WorldConfig{});
  std::vector<float> w(world.component_count());
  world.weights({}, {0, 0, 1}, w);
  CHECK(static_cast<double>(w[6]) + static_cast<double>(w[7]) ==
        doctest::Approx(1.0).epsilon(1e-7));
  for (std::size_t i = 0; i < 6; ++i)
    CHECK(w[i] == 0.0f);
  // z = 0 exactly is sky; a tiny negative z is ground, far away but finite.
  world.weights({}, {1, 0, 0}, w);
  CHECK(w[6] > 0.0f);
  CHECK(w[8] + w[9] + w[10] == 0.0f);
  world.weights({}, {1, 0, -1e-300}, w);
  CHECK(static_cast<double>(w[8] + w[9] + w[10]) == doctest::Approx(1.0).epsilon(1e-6));
  CHECK(w[6] == 0.0f);
  // Non-unit directions are normalised.
  std::vector<float> w2(world.component_count());
  world.weights({}, {0, 3, 4}, w);
  world.weights({}, {0, 0.6, 0.8}, w2);
  CHECK(w == w2);
}

TEST_CASE("the ground is deterministic for a seed and different for another") {
  WorldConfig c;
  const World a(c), b(c);
  c.ground_seed = 2;
  const World other(c);
  std::vector<float> wa(a.component_count()), wb(a.component_count()), wo(a.component_count());
  int differences = 0;
  for (int i = 0; i < 200; ++i) {
    const Vec3 d{std::cos(0.1 * i), std::sin(0.1 * i), -0.05 - 0.004 * i};
    a.weights({}, d, wa);
    b.weights({}, d, wb);
    other.weights({}, d, wo);
    CHECK(wa == wb);
    if (wa != wo)
      ++differences;
  }
  CHECK(differences > 100);
  CHECK(a.truth_json() == b.truth_json());
}

TEST_CASE("bad queries are refused naming what was wrong") {
  const World world(WorldConfig{});
  std::vector<float> w(world.component_count());
  std::vector<float> short_buffer(3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(world.weights({}, {0, 0, 1}, short_buffer), doctest::Contains("field 'out'"),
                       rv::Error);
  CHECK_THROWS_WITH_AS(world.weights({}, {0, 0, 0}, w), doctest::Contains("view_direction"),
                       rv::Error);
  CHECK_THROWS_AS(world.weights({}, {nan, 0, 1}, w), rv::Error);
  CHECK_THROWS_WITH_AS(world.weights({0, 0, -1.5}, {0, 0, 1}, w), doctest::Contains("origin_m"),
                       rv::Error);
  CHECK_THROWS_AS(world.weights({nan, 0, 0}, {0, 0, 1}, w), rv::Error);
  CHECK_THROWS_WITH_AS(world.spectral_radiance({}, {0, 0, 1}, 379.9),
                       doctest::Contains("wavelength_nm"), rv::Error);
  CHECK_THROWS_AS(world.spectral_radiance({}, {0, 0, 1}, nan), rv::Error);
}
