#include <doctest/doctest.h>

#include <array>
#include <cmath>

#include "rv/core/error.hpp"
#include "rv/sim/ground_materials.hpp"
#include "rv/sim/ground_texture.hpp"

using namespace rv::sim;

TEST_CASE("ground material weights are a partition of unity and cover all materials") {
  const GroundTexture texture(7, 4.0);
  std::array<double, 3> largest{0, 0, 0};
  for (int i = 0; i < 80; ++i) {
    for (int j = 0; j < 80; ++j) {
      const double x = -200.0 + 5.0 * i + 0.37;
      const double y = -200.0 + 5.0 * j - 0.11;
      const auto w = texture.material_weights(x, y);
      CHECK(w[0] + w[1] + w[2] == doctest::Approx(1.0).epsilon(1e-14));
      for (std::size_t m = 0; m < 3; ++m) {
        CHECK(w[m] >= 0.0);
        largest[m] = std::max(largest[m], w[m]);
      }
      const double n = texture.fractal_noise(0, x, y);
      CHECK(n >= 0.0);
      CHECK(n < 1.0);
    }
  }
  // Over 400 m × 400 m (10⁴ patches of 4 m) each material dominates somewhere.
  for (const double l : largest)
    CHECK(l > 0.99);
}

TEST_CASE("the texture is deterministic for a seed, different for another, finite far away") {
  const GroundTexture a(1, 4.0), b(1, 4.0), c(2, 4.0);
  int differences = 0;
  for (int i = 0; i < 100; ++i) {
    const double x = 1.7 * i, y = -2.3 * i;
    CHECK(a.material_weights(x, y) == b.material_weights(x, y));
    if (a.material_weights(x, y) != c.material_weights(x, y))
      ++differences;
  }
  CHECK(differences > 50);
  // Continuous: a step of 1 mm changes the weights by little.
  const auto w0 = a.material_weights(10.0, 10.0);
  const auto w1 = a.material_weights(10.001, 10.0);
  for (std::size_t m = 0; m < 3; ++m)
    CHECK(std::abs(w0[m] - w1[m]) < 0.01);
  for (const double far : {1e9, 1e15, -1e300}) {
    const auto w = a.material_weights(far, far);
    CHECK(std::isfinite(w[0] + w[1] + w[2]));
  }
  CHECK_THROWS_WITH_AS(GroundTexture(1, 0.0), doctest::Contains("ground_texture_scale_m"),
                       rv::Error);
}

TEST_CASE("built-in ground materials are reflectances over 300-1100 nm") {
  const auto& materials = builtin_ground_materials();
  REQUIRE(materials.size() == 3);
  CHECK(materials[0].name() == "dry_soil");
  CHECK(materials[1].name() == "grass");
  CHECK(materials[2].name() == "gravel");
  for (const auto& m : materials) {
    CHECK(m.min_nm() <= 300.0);
    CHECK(m.max_nm() >= 1100.0);
    for (const double v : m.values()) {
      CHECK(v >= 0.0);
      CHECK(v <= 1.0);
    }
  }
  // Vegetation: green peak above the red, and the red edge.
  CHECK(materials[1].value_at(550) > 2.0 * materials[1].value_at(670));
  CHECK(materials[1].value_at(800) > 5.0 * materials[1].value_at(670));
}
