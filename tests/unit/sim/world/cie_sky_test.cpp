#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "rv/core/error.hpp"
#include "rv/sim/cie_sky.hpp"

using namespace rv::sim;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

TEST_CASE("CIE standard sky parameters: the types the world uses") {
  const auto clear = cie_standard_sky(12);
  CHECK(clear.a == -1.0);
  CHECK(clear.b == -0.32);
  CHECK(clear.c == 10.0);
  CHECK(clear.d == -3.0);
  CHECK(clear.e == 0.45);
  const auto polluted = cie_standard_sky(13);
  CHECK(polluted.c == 16.0);
  CHECK(polluted.e == 0.30);
  const auto overcast = cie_standard_sky(1);
  CHECK(overcast.a == 4.0);
  CHECK(overcast.b == -0.70);
  CHECK(overcast.c == 0.0);
  const auto turbid = cie_standard_sky(15);
  CHECK(turbid.b == -0.15);
  CHECK(turbid.c == 24.0);
  CHECK(turbid.d == -2.8);
  CHECK_THROWS_WITH_AS(cie_standard_sky(0), doctest::Contains("cie_sky_type"), rv::Error);
  CHECK_THROWS_AS(cie_standard_sky(16), rv::Error);
}

TEST_CASE("CIE relative luminance: 1 at the zenith and hand values of the standard's formula") {
  for (int type = 1; type <= 15; ++type) {
    CAPTURE(type);
    const auto p = cie_standard_sky(type);
    for (const double sun_zenith_deg : {0.0, 30.0, 60.0, 89.0, 90.0}) {
      // At the zenith χ = Z_s, so f(χ)φ(0) / (f(Z_s)φ(0)) = 1.
      CHECK(cie_relative_luminance(p, 0.0, sun_zenith_deg * kDeg, sun_zenith_deg * kDeg) ==
            doctest::Approx(1.0).epsilon(1e-14));
    }
  }
  // Type 12, sun at Z_s = 30°, element at Z = 60°, χ = 90°, by hand:
  //   φ(60°) = 1 − exp(−0.32 / 0.5) = 0.472708,  φ(0) = 1 − exp(−0.32) = 0.273851,
  //   f(90°) = 1,  f(30°) = 1 + 10 (exp(−π/2) − exp(−3π/2)) + 0.45 · 0.75 = 3.326463,
  //   L / L_z = 0.472708 / (3.326463 · 0.273851) = 0.518914.
  const auto p12 = cie_standard_sky(12);
  CHECK(cie_relative_luminance(p12, 60 * kDeg, 90 * kDeg, 30 * kDeg) ==
        doctest::Approx(0.518914).epsilon(2e-6));
  // Same sky, element 10° from the sun at Z = 40°:
  //   φ(40°) = 1 − exp(−0.32 / 0.766044) = 0.341460,
  //   f(10°) = 1 + 10 (exp(−0.523599) − 0.0089833) + 0.45 cos²10° = 7.270446,
  //   L / L_z = 7.270446 · 0.341460 / (3.326463 · 0.273851) = 2.725237.
  CHECK(cie_relative_luminance(p12, 40 * kDeg, 10 * kDeg, 30 * kDeg) ==
        doctest::Approx(2.725237).epsilon(2e-6));
  // Type 1 is the classical overcast sky: (1 + 4 exp(−0.7 / cos Z)) / (1 + 4 exp(−0.7)),
  // within 0.3 % of Moon & Spencer's (1 + 2 cos Z) / 3 at Z = 60°.
  const auto p1 = cie_standard_sky(1);
  const double overcast = cie_relative_luminance(p1, 60 * kDeg, 0.7, 0.3);
  CHECK(overcast ==
        doctest::Approx((1 + 4 * std::exp(-1.4)) / (1 + 4 * std::exp(-0.7))).epsilon(1e-14));
  CHECK(overcast == doctest::Approx(2.0 / 3.0).epsilon(3e-3));
  // Type 5 is uniform.
  CHECK(cie_relative_luminance(cie_standard_sky(5), 80 * kDeg, 2.0, 0.4) ==
        doctest::Approx(1.0).epsilon(1e-14));
}

TEST_CASE("the horizon is finite and the indicatrix split adds up") {
  const auto p = cie_standard_sky(13);
  CHECK(cie_gradation(p, 0.0) == 1.0);
  CHECK(cie_gradation(p, -0.2) == 1.0);
  CHECK(cie_gradation(p, 1e-300) == 1.0);
  CHECK(std::isfinite(cie_relative_luminance(p, 90 * kDeg, 0.0, 90 * kDeg)));
  for (int type = 1; type <= 15; ++type) {
    const auto q = cie_standard_sky(type);
    for (double chi = 0.0; chi <= std::numbers::pi; chi += 0.1) {
      const double circumsolar = cie_indicatrix_circumsolar(q, chi);
      const double background = cie_indicatrix(q, chi) - circumsolar;
      CHECK(circumsolar >= 0.0);
      CHECK(background > 0.0);
    }
  }
  CHECK_THROWS_AS(cie_relative_luminance(p, 0.0, 0.0, 91 * kDeg), rv::Error);
}
