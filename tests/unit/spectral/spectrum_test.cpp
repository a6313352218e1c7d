#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/spectral/spectrum.hpp"

using rv::spectral::Spectrum;

TEST_CASE("a spectrum rejects unusable samples with the reason") {
  CHECK_THROWS_WITH_AS(Spectrum("s", {400, 400}, {1, 2}, "1", "f.csv"),
                       doctest::Contains("increase strictly"), rv::Error);
  CHECK_THROWS_WITH_AS(Spectrum("s", {500, 400}, {1, 2}), doctest::Contains("increase strictly"),
                       rv::Error);
  CHECK_THROWS_WITH_AS(Spectrum("s", {400, 410}, {1, std::numeric_limits<double>::quiet_NaN()}),
                       doctest::Contains("not finite"), rv::Error);
  CHECK_THROWS_WITH_AS(Spectrum("s", {400}, {1}), doctest::Contains("at least two"), rv::Error);
  CHECK_THROWS_AS(Spectrum("s", {400, 410}, {1}), rv::Error);
}

TEST_CASE("interpolation is linear and refuses to extrapolate") {
  const Spectrum s("s", {400, 410, 430}, {1.0, 2.0, 0.0});
  CHECK(s.value_at(400) == 1.0);
  CHECK(s.value_at(405) == doctest::Approx(1.5).epsilon(1e-15));
  CHECK(s.value_at(420) == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(s.value_at(430) == 0.0);
  CHECK_THROWS_WITH_AS(s.value_at(399.999), doctest::Contains("outside the tabulated range"),
                       rv::Error);
  CHECK_THROWS_AS(s.value_at(430.001), rv::Error);
}

TEST_CASE("integrals are exact for piecewise-linear data") {
  const Spectrum triangle("t", {500, 510, 520}, {0.0, 1.0, 0.0});
  CHECK(triangle.integral() == doctest::Approx(10.0).epsilon(1e-15));
  CHECK(triangle.integral(505, 515) == doctest::Approx(7.5).epsilon(1e-15));
  CHECK(triangle.integral(500, 500) == 0.0);
}

TEST_CASE("products of one to three linear factors integrate exactly") {
  // f = g = h = λ − 400 on [400, 401]: ∫x² = 1/3, ∫x³ = 1/4. Misaligned knots in between.
  // (Knots at binary-exact wavelengths, so the data are exactly linear.)
  const Spectrum f("f", {400, 400.25, 401}, {0.0, 0.25, 1.0});
  const Spectrum g("g", {400, 400.625, 401}, {0.0, 0.625, 1.0});
  const Spectrum h("h", {400, 401}, {0.0, 1.0});
  const std::array<const Spectrum*, 2> two{&f, &g};
  const std::array<const Spectrum*, 3> three{&f, &g, &h};
  CHECK(rv::spectral::integrate_product(two, 400, 401) ==
        doctest::Approx(1.0 / 3.0).epsilon(1e-14));
  CHECK(rv::spectral::integrate_product(three, 400, 401) == doctest::Approx(0.25).epsilon(1e-14));
}

TEST_CASE("products of up to seven factors (sensor chains) integrate exactly") {
  const Spectrum x("x", {0, 0.5, 1}, {0.0, 0.5, 1.0});
  for (std::size_t count = 1; count <= rv::spectral::kMaxProductFactors; ++count) {
    const std::vector<const Spectrum*> factors(count, &x);
    CAPTURE(count);
    CHECK(rv::spectral::integrate_product(factors, 0, 1) ==
          doctest::Approx(1.0 / static_cast<double>(count + 1)).epsilon(1e-14));
  }
  const std::vector<const Spectrum*> too_many(rv::spectral::kMaxProductFactors + 1, &x);
  CHECK_THROWS_AS(rv::spectral::integrate_product(too_many, 0, 1), rv::Error);
}

TEST_CASE("a narrow band inside a coarse spectrum is integrated without loss") {
  // A 0.02-nm wide triangle (a laser line) on a 100-nm grid: sampling at a fixed step would
  // miss it entirely; the merged-knot integral is exact: ∫ r·s = area · s(centre).
  const Spectrum line("line", {549.99, 550.0, 550.01}, {0.0, 1.0, 0.0});
  const Spectrum broad("broad", {400, 500, 600}, {0.0, 1.0, 0.0});
  const std::array<const Spectrum*, 2> factors{&line, &broad};
  CHECK(rv::spectral::integrate_product(factors, 549.99, 550.01) ==
        doctest::Approx(0.01 * 0.5).epsilon(1e-12));
}

TEST_CASE("integration outside a factor's range is an error, not a zero") {
  const Spectrum a("a", {400, 500}, {1, 1});
  const Spectrum b("b", {450, 700}, {1, 1});
  const std::array<const Spectrum*, 2> factors{&a, &b};
  CHECK_THROWS_WITH_AS(rv::spectral::integrate_product(factors, 400, 500),
                       doctest::Contains("does not cover"), rv::Error);
  const auto range = rv::spectral::common_range(factors);
  CHECK(range.lo_nm == 450);
  CHECK(range.hi_nm == 500);
  const Spectrum c("c", {600, 700}, {1, 1});
  const std::array<const Spectrum*, 2> disjoint{&a, &c};
  CHECK_THROWS_WITH_AS(rv::spectral::common_range(disjoint), doctest::Contains("do not overlap"),
                       rv::Error);
}

TEST_CASE("resampling keeps the function and uniform grids are exact") {
  const Spectrum s("s", {400, 410, 430}, {1.0, 2.0, 0.0});
  const auto grid = rv::spectral::uniform_grid_nm(400, 430, 1);
  REQUIRE(grid.size() == 31);
  CHECK(grid[17] == 417.0);
  const Spectrum r = s.resampled(grid);
  CHECK(r.integral() == doctest::Approx(s.integral()).epsilon(1e-14));
  CHECK_THROWS_AS(rv::spectral::uniform_grid_nm(400, 430, 0), rv::Error);
}
