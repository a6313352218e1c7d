#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "rv/core/error.hpp"
#include "rv/sim/aluminium_reflectance.hpp"

using rv::sim::aluminium_reflectance;
using rv::sim::aluminium_refractive_index;

namespace {
double normal_reflectance(double n, double k) {
  // ((n − 1)² + k²)/((n + 1)² + k²): Born & Wolf §14.2, eq. 14.2.16.
  return ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
}
}  // namespace

TEST_CASE("bare aluminium reflects about 0.92 in the visible with the dip near 826 nm") {
  // Cross-check against independently measured optical constants: H.-J. Hagemann,
  // W. Gudat and C. Kunz, DESY report SR-74/7 (1974), Table 3 (n, k at 413, 496, 620 and
  // 827 nm). Different films and a different method: agreement to 0.02 is what the two
  // sources allow (the dip depth varies with film preparation).
  struct Measured {
    double wavelength_nm;
    double n;
    double k;
  };
  for (const Measured m : {Measured{413.3, 0.548, 5.00}, Measured{495.9, 0.771, 5.91},
                           Measured{619.9, 1.292, 7.28}, Measured{826.6, 2.829, 7.75}}) {
    CAPTURE(m.wavelength_nm);
    CHECK(std::abs(aluminium_reflectance(m.wavelength_nm) - normal_reflectance(m.n, m.k)) < 0.02);
  }
  CHECK(aluminium_reflectance(550.0) == doctest::Approx(0.915).epsilon(0.005));
  // The minimum of the curve sits in the interband dip, 800–850 nm, below 0.88.
  double minimum = 1.0;
  double at_nm = 0.0;
  for (double wavelength_nm = 400.0; wavelength_nm <= 1000.0; wavelength_nm += 1.0) {
    const double r = aluminium_reflectance(wavelength_nm);
    if (r < minimum) {
      minimum = r;
      at_nm = wavelength_nm;
    }
  }
  CHECK(at_nm > 800.0);
  CHECK(at_nm < 850.0);
  CHECK(minimum > 0.85);
  CHECK(minimum < 0.88);
}

TEST_CASE("Fresnel reflectance is consistent with the index and ends at 1 at grazing") {
  for (const double wavelength_nm : {300.0, 550.0, 826.0, 2000.0}) {
    const rv::sim::ComplexIndex index = aluminium_refractive_index(wavelength_nm);
    CHECK(index.n > 0.0);
    CHECK(index.k > 0.0);
    CHECK(aluminium_reflectance(wavelength_nm, 0.0) ==
          doctest::Approx(normal_reflectance(index.n, index.k)).epsilon(1e-13));
    CHECK(aluminium_reflectance(wavelength_nm, std::numbers::pi / 2) ==
          doctest::Approx(1.0).epsilon(1e-12));
    // A metal's unpolarised reflectance hardly moves up to 60° (the mirror's incidence
    // angles stay below about 55° inside the rim).
    CHECK(std::abs(aluminium_reflectance(wavelength_nm, 1.0) -
                   aluminium_reflectance(wavelength_nm, 0.0)) < 0.02);
  }
}

TEST_CASE("the tabulated spectrum covers the camera range and stays in [0, 1]") {
  const rv::spectral::Spectrum s = rv::sim::aluminium_reflectance_spectrum();
  CHECK(s.name() == "aluminium-rakic1998");
  CHECK(s.min_nm() == 300.0);
  CHECK(s.max_nm() == 1100.0);
  CHECK(s.size() == 161);
  for (const double value : s.values()) {
    CHECK(value > 0.8);
    CHECK(value < 1.0);
  }
  CHECK(s.value_at(550.0) == doctest::Approx(aluminium_reflectance(550.0)).epsilon(1e-15));
}

TEST_CASE("wavelengths and angles outside the model are errors") {
  CHECK_THROWS_WITH_AS(aluminium_reflectance(200.0), doctest::Contains("wavelength_nm"), rv::Error);
  CHECK_THROWS_AS(aluminium_reflectance(3000.0), rv::Error);
  CHECK_THROWS_WITH_AS(aluminium_reflectance(550.0, 1.6), doctest::Contains("incidence_rad"),
                       rv::Error);
  CHECK_THROWS_AS(aluminium_reflectance(550.0, -0.1), rv::Error);
}
