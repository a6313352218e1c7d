#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "rv/core/error.hpp"
#include "rv/sim/gauss_legendre.hpp"
#include "rv/sim/hemisphere_quadrature.hpp"

using namespace rv::sim;

TEST_CASE("Gauss-Legendre on [0, 1] is exact to degree 2n - 1") {
  for (std::size_t n : {1u, 2u, 5u, 24u, 96u}) {
    CAPTURE(n);
    const auto rule = gauss_legendre_unit_interval(n);
    for (std::size_t degree = 0; degree <= 2 * n - 1 && degree <= 40; ++degree) {
      double sum = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        sum += rule.weights[i] * std::pow(rule.nodes[i], static_cast<double>(degree));
      }
      CHECK(sum == doctest::Approx(1.0 / static_cast<double>(degree + 1)).epsilon(1e-13));
    }
    for (std::size_t i = 1; i < n; ++i)
      CHECK(rule.nodes[i] > rule.nodes[i - 1]);
  }
  CHECK_THROWS_AS(gauss_legendre_unit_interval(0), rv::Error);
}

TEST_CASE("the hemisphere rule integrates a uniform sky to pi exactly") {
  for (const auto& [polar, azimuth] :
       {std::pair<std::size_t, std::size_t>{1, 1}, {7, 3}, {96, 192}}) {
    const HemisphereQuadrature q(polar, azimuth);
    // ∫ 1 · cos Z dω = π; the μ-integrand is linear, so any rule is exact up to rounding.
    CHECK(q.integrate([](const rv::Vec3&) { return 1.0; }) ==
          doctest::Approx(std::numbers::pi).epsilon(1e-13));
  }
  const HemisphereQuadrature q(8, 8);
  // ∫ cos Z · cos Z dω = 2π/3 and ∫ x² cos Z dω = ∫(1 − μ²) μ dμ ∫cos²φ dφ = π/4.
  CHECK(q.integrate([](const rv::Vec3& d) { return d.z; }) ==
        doctest::Approx(2.0 * std::numbers::pi / 3.0).epsilon(1e-13));
  CHECK(q.integrate([](const rv::Vec3& d) { return d.x * d.x; }) ==
        doctest::Approx(std::numbers::pi / 4.0).epsilon(1e-13));
  for (const auto& node : q.nodes()) {
    CHECK(node.direction.z > 0.0);
    CHECK(rv::norm(node.direction) == doctest::Approx(1.0).epsilon(1e-15));
  }
  CHECK_THROWS_AS(HemisphereQuadrature(0, 4), rv::Error);
  CHECK_THROWS_AS(HemisphereQuadrature(4, 0), rv::Error);
}
