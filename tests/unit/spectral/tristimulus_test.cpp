#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "rv/spectral/spectral_library.hpp"
#include "rv/spectral/tristimulus.hpp"

using namespace rv::spectral;

TEST_CASE("the D65 white point has the CIE chromaticity") {
  const auto observer = cie1931_observer();
  const Spectrum d65 = load_spectrum("d65");
  const auto white = white_point_xyz(d65, observer, 380, 780);
  const double sum = white[0] + white[1] + white[2];
  CHECK(white[1] == doctest::Approx(1.0).epsilon(1e-14));
  // CIE 15:2004 Table T.3: x = 0.31272, y = 0.32903 (summation at 5 nm); our exact integral
  // of the interpolants agrees to the table's last digit.
  CHECK(white[0] / sum == doctest::Approx(0.31272).epsilon(2e-4));
  CHECK(white[1] / sum == doctest::Approx(0.32903).epsilon(2e-4));
}

TEST_CASE("illuminant A white point") {
  const auto observer = cie1931_observer();
  const auto white = white_point_xyz(load_spectrum("a"), observer, 380, 780);
  const double sum = white[0] + white[1] + white[2];
  // CIE 15:2004: x = 0.44757, y = 0.40745.
  CHECK(white[0] / sum == doctest::Approx(0.44757).epsilon(2e-4));
  CHECK(white[1] / sum == doctest::Approx(0.40745).epsilon(2e-4));
}

TEST_CASE("ColorChecker neutral patches have the luminance factors of their densities") {
  const auto observer = cie1931_observer();
  const Spectrum d65 = load_spectrum("d65");
  // Y of the neutral series: 10^(−D) for the nominal densities 0.05 … 1.5 (the names carry
  // them); the measured charts deviate by a few per cent from nominal.
  const std::pair<const char*, double> neutrals[] = {
      {"white_9.5_(.05_D)", 0.05}, {"neutral_5_(.70_D)", 0.70}, {"black_2_(1.5_D)", 1.5}};
  for (const auto& [name, density] : neutrals) {
    CAPTURE(name);
    const auto xyz =
        tristimulus_xyz(load_spectrum(std::string("colorchecker-ohta/") + name), d65, observer);
    CHECK(xyz[1] == doctest::Approx(std::pow(10.0, -density)).epsilon(0.12));
  }
}
