#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "rv/core/error.hpp"
#include "rv/sim/atmosphere.hpp"

using namespace rv::sim;

TEST_CASE("Kasten-Young air mass: zenith, 60 degrees and the horizon") {
  // Hand values of Kasten & Young (1989) eq. (3): 1/(cos Z + 0.50572 (96.07995 − Z)^−1.6364).
  CHECK(kasten_young_air_mass(0.0) == doctest::Approx(0.999712).epsilon(1e-6));
  CHECK(kasten_young_air_mass(60.0) == doctest::Approx(1.994290).epsilon(1e-5));
  // The paper's Table: 37.92 at the horizon; finite, no NaN.
  CHECK(kasten_young_air_mass(90.0) == doctest::Approx(37.92).epsilon(1e-3));
  CHECK_THROWS_WITH_AS(kasten_young_air_mass(90.001), doctest::Contains("zenith_deg"), rv::Error);
  CHECK_THROWS_AS(kasten_young_air_mass(-0.1), rv::Error);
  CHECK_THROWS_AS(kasten_young_air_mass(std::numeric_limits<double>::quiet_NaN()), rv::Error);
}

TEST_CASE("Rayleigh optical depth follows Bodhaine et al. (1999) and scales with pressure") {
  // Eq. (30) evaluated by hand (it reproduces the paper's full calculation to 0.01 %
  // over 250–850 nm): a transcription check of every coefficient.
  CHECK(rayleigh_optical_depth(400, 1013.25) == doctest::Approx(0.360213).epsilon(1e-5));
  CHECK(rayleigh_optical_depth(550, 1013.25) == doctest::Approx(0.0970652).epsilon(1e-5));
  CHECK(rayleigh_optical_depth(700, 1013.25) == doctest::Approx(0.0364209).epsilon(1e-5));
  // Close to λ^−4.08 (the dispersion of air's refractive index adds the 0.08).
  const double exponent =
      std::log(rayleigh_optical_depth(400, 1013.25) / rayleigh_optical_depth(800, 1013.25)) /
      std::log(2.0);
  CHECK(exponent == doctest::Approx(4.08).epsilon(0.01));
  CHECK(rayleigh_optical_depth(550, 506.625) ==
        doctest::Approx(0.5 * rayleigh_optical_depth(550, 1013.25)).epsilon(1e-14));
  CHECK_THROWS_AS(rayleigh_optical_depth(0.0, 1013.25), rv::Error);
}

TEST_CASE("Angstrom aerosol and ozone optical depths") {
  CHECK(aerosol_optical_depth(1000, 0.1, 1.3) == doctest::Approx(0.1).epsilon(1e-15));
  CHECK(aerosol_optical_depth(500, 0.1, 1.3) == doctest::Approx(0.1 * std::pow(2.0, 1.3)));
  // The Chappuis peak bin 600–610 nm: σ = 5.019e-25 m²; 300 DU = 8.061e22 molecules m⁻².
  CHECK(ozone_cross_section_m2(605) == doctest::Approx(5.019e-25).epsilon(1e-12));
  CHECK(ozone_optical_depth(605, 300) ==
        doctest::Approx(5.019e-25 * 300 * 2.687e20).epsilon(1e-12));
  CHECK(ozone_optical_depth(605, 300) == doctest::Approx(0.0405).epsilon(1e-2));
  // Held below the first bin centre, tapered to zero by 900 nm.
  CHECK(ozone_cross_section_m2(360) == ozone_cross_section_m2(365));
  CHECK(ozone_cross_section_m2(900) == 0.0);
  CHECK(ozone_cross_section_m2(1100) == 0.0);
  CHECK(ozone_cross_section_m2(867.5) == doctest::Approx(0.5 * 7.105e-27).epsilon(1e-12));
}

TEST_CASE("direct transmittance is a Beer-Lambert product of the three depths") {
  const AtmosphereParameters atmosphere{};
  const double tau = rayleigh_optical_depth(500, 1013.25) + aerosol_optical_depth(500, 0.05, 1.3) +
                     ozone_optical_depth(500, 300);
  CHECK(direct_transmittance(500, 2.0, atmosphere) ==
        doctest::Approx(std::exp(-2.0 * tau)).epsilon(1e-14));
  CHECK(direct_transmittance(500, 0.0, atmosphere) == 1.0);
  // At the horizon (m ≈ 38) the beam is weak but finite and positive.
  const double horizon = direct_transmittance(400, kasten_young_air_mass(90), atmosphere);
  CHECK(horizon > 0.0);
  CHECK(horizon < 1e-5);
}
