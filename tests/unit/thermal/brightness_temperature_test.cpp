// Brightness temperature: the round trip T → L → T to 1e-9 K over 3–14 µm and 1–6000 K
// (in log form where L underflows), and clear errors for radiances no temperature emits.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/thermal/planck.hpp"

using rv::thermal::WavelengthBand;

TEST_CASE("round trip T -> L -> T within 1e-9 K") {
  const std::vector<WavelengthBand> bands = {{3000, 5000},
                                             {8000, 12000},
                                             {3000, 14000},
                                             {10000, 10500},
                                             {3000, 3010},
                                             {0, 3000},
                                             {14000, rv::thermal::kInfinity}};
  double worst_k = 0.0;
  for (const WavelengthBand& band : bands) {
    for (double t : {1.0, 1.5, 50.0, 77.0, 200.0, 300.0, 1000.0, 2500.0, 6000.0}) {
      const double log_l = rv::thermal::log_band_radiance(band, t);
      const double back = rv::thermal::brightness_temperature_from_log_k(band, log_l);
      INFO("band " << band.lower_nm << "-" << band.upper_nm << " nm, T = " << t << " K, back "
                   << back);
      CHECK(std::abs(back - t) < 1e-9);
      worst_k = std::max(worst_k, std::abs(back - t));
      const double l = std::exp(log_l);
      if (l > 1e-300) {  // the linear form where L is a normal double
        CHECK(std::abs(rv::thermal::brightness_temperature_k(band, l) - t) < 1e-9);
      }
    }
  }
  MESSAGE("worst round-trip error " << worst_k << " K");
}

TEST_CASE("brightness temperature of 8-12 um radiance at 300 K") {
  const WavelengthBand band{8000, 12000};
  const double l = rv::thermal::band_radiance_w_m2_sr(band, 300.0);
  // 38.50 W m⁻² sr⁻¹ (a midpoint-rule estimate with 20000 panels gives 38.5004; about
  // 26 % of σT⁴/π = 146.2).
  CHECK(l == doctest::Approx(38.5004).epsilon(1e-5));
  CHECK(rv::thermal::brightness_temperature_k(band, l) == doctest::Approx(300.0).epsilon(1e-14));
  // A 1 % brighter scene is about 0.6 K warmer at 300 K in this band.
  const double warmer = rv::thermal::brightness_temperature_k(band, 1.01 * l);
  CHECK(warmer - 300.0 == doctest::Approx(0.6).epsilon(0.1));
}

TEST_CASE("brightness temperature rejects radiances no temperature in range emits") {
  const WavelengthBand band{8000, 12000};
  CHECK_THROWS_AS((void)rv::thermal::brightness_temperature_k(band, 0.0), rv::Error);
  CHECK_THROWS_AS((void)rv::thermal::brightness_temperature_k(band, -1.0), rv::Error);
  CHECK_THROWS_AS((void)rv::thermal::brightness_temperature_k(band, std::nan("")), rv::Error);
  CHECK_THROWS_AS((void)rv::thermal::brightness_temperature_k(band, 1e30), rv::Error);
  CHECK_THROWS_AS((void)rv::thermal::brightness_temperature_from_log_k(band, -1e9), rv::Error);
  try {
    (void)rv::thermal::brightness_temperature_k(band, 1e30);
  } catch (const rv::Error& e) {
    CHECK(std::string(e.what()).find("radiance_w_m2_sr") != std::string::npos);
  }
}
