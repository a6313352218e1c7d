// Band-integrated Planck radiance against an independent long-double quadrature, the
// Stefan–Boltzmann limit, the stiff ends (1 K, 6000 K, 3 µm) and response weighting.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "planck_quadrature.hpp"
#include "rv/core/error.hpp"
#include "rv/thermal/planck.hpp"

namespace {

using rv::thermal::WavelengthBand;
using rv::thermal::test::real;

const std::vector<WavelengthBand> kBands = {{3000, 5000},   {8000, 12000}, {3000, 14000},
                                            {10000, 10500}, {4000, 4100},  {3000, 3010},
                                            {13000, 14000}, {10000, 10001}};
const std::vector<double> kTemperatures = {1, 50, 200, 300, 1000, 6000};

// σT⁴/π from the exact SI constants, in long double: σ = 2π⁵k⁴ / (15 h³ c²).
real sigma_t4_over_pi(real temperature_k) {
  const real h = 6.62607015e-34L, c = 299792458.0L, k = 1.380649e-23L;
  const real pi = std::numbers::pi_v<real>;
  const real sigma = 2 * std::pow(pi, 5) * std::pow(k, 4) / (15 * h * h * h * c * c);
  return sigma * std::pow(temperature_k, 4) / pi;
}

}  // namespace

TEST_CASE("band radiance matches long-double quadrature to 1e-9 over 3-14 um and 1-6000 K") {
  double worst = 0.0;
  for (const WavelengthBand& band : kBands) {
    for (double t : kTemperatures) {
      if (t < 10 && !rv::thermal::test::kLongDoubleHasRange)
        continue;  // see MESSAGE below
      const real reference = rv::thermal::test::band_radiance_reference(
          static_cast<real>(band.lower_nm), static_cast<real>(band.upper_nm), t);
      REQUIRE(std::isfinite(reference));
      REQUIRE(reference > 0);
      const double log_l = rv::thermal::log_band_radiance(band, t);
      REQUIRE(std::isfinite(log_l));
      // |Δ ln L| is the relative error of L, also where L itself is below 1e-308.
      const double error =
          static_cast<double>(std::abs(static_cast<real>(log_l) - std::log(reference)));
      INFO("band " << band.lower_nm << "-" << band.upper_nm << " nm at " << t << " K: ln L "
                   << log_l << ", error " << error);
      CHECK(error < 1e-9);
      worst = std::max(worst, error);
    }
  }
  if (!rv::thermal::test::kLongDoubleHasRange)
    MESSAGE("long double cannot hold e^-4800 here: the 1 K reference cases were skipped");
  MESSAGE("worst relative error against quadrature: " << worst);
}

TEST_CASE("whole spectrum gives sigma T^4 / pi to 1e-12") {
  for (double t : {1.0, 50.0, 300.0, 6000.0}) {
    const double whole = rv::thermal::band_radiance_w_m2_sr({0.0, rv::thermal::kInfinity}, t);
    CHECK(static_cast<real>(whole) ==
          doctest::Approx(static_cast<double>(sigma_t4_over_pi(t))).epsilon(1e-12));
    // 1 nm … 1 m misses e^-48000 at the short end and (x³/3)/(π⁴/15) ≈ 2e-17 at the long
    // end at 300 K: still σT⁴/π to 1e-12, through both series.
    if (t == 300.0) {
      const double nearly = rv::thermal::band_radiance_w_m2_sr({1.0, 1e9}, t);
      CHECK(nearly == doctest::Approx(static_cast<double>(sigma_t4_over_pi(t))).epsilon(1e-12));
    }
  }
  // The CODATA 2018 value σ = 5.670374419e-8 W m⁻² K⁻⁴ (exact constants, 10 digits shown).
  const double sigma =
      rv::thermal::band_radiance_w_m2_sr({0.0, rv::thermal::kInfinity}, 1.0) * std::numbers::pi;
  CHECK(sigma == doctest::Approx(5.670374419e-8).epsilon(1e-9));
}

TEST_CASE("spectral radiance at 10 um and 300 K and the underflowing end at 1 K and 3 um") {
  const real reference = rv::thermal::test::planck_per_m(10e-6L, 300.0L) * 1e-9L;
  CHECK(rv::thermal::planck_spectral_radiance_w_m2_sr_nm(10000.0, 300.0) ==
        doctest::Approx(static_cast<double>(reference)).epsilon(1e-13));
  // 1 K, 3 µm: x = 4796, B ≈ e^-4794 W m⁻² sr⁻¹ nm⁻¹: the log is finite, the value is 0.
  const double log_b = rv::thermal::log_planck_spectral_radiance(3000.0, 1.0);
  CHECK(std::isfinite(log_b));
  CHECK(log_b < -4700.0);
  CHECK(rv::thermal::planck_spectral_radiance_w_m2_sr_nm(3000.0, 1.0) == 0.0);
  if (rv::thermal::test::kLongDoubleHasRange) {
    const real ref = rv::thermal::test::planck_per_m(3e-6L, 1.0L) * 1e-9L;
    CHECK(std::abs(static_cast<real>(log_b) - std::log(ref)) < 1e-12L * std::abs(std::log(ref)));
  }
}

TEST_CASE("no NaN or Inf at 1 K or 6000 K or 3 um and documented underflow to zero") {
  for (double t : {0.01, 1.0, 6000.0, 1e6}) {
    for (const WavelengthBand& band :
         {WavelengthBand{3000, 3001}, WavelengthBand{3000, 14000}, WavelengthBand{0, 3000},
          WavelengthBand{14000, rv::thermal::kInfinity}}) {
      const double log_l = rv::thermal::log_band_radiance(band, t);
      const double l = rv::thermal::band_radiance_w_m2_sr(band, t);
      CHECK(std::isfinite(log_l));
      CHECK(std::isfinite(l));
      CHECK(l >= 0.0);
      if (log_l < -745.2)
        CHECK(l == 0.0);  // below the smallest subnormal: exactly zero
    }
  }
  // 3–5 µm at 1 K is e^-2873 W m⁻² sr⁻¹ (x = 2878 at 5 µm dominates): zero as a double,
  // finite in log form (its accuracy is checked against quadrature above).
  CHECK(rv::thermal::band_radiance_w_m2_sr({3000, 5000}, 1.0) == 0.0);
  CHECK(rv::thermal::log_band_radiance({3000, 5000}, 1.0) ==
        doctest::Approx(-2873.36).epsilon(1e-5));
}

TEST_CASE("response-weighted radiance: a box equals the band and a triangle matches quadrature") {
  const rv::spectral::Spectrum box("box", {8000.0, 12000.0}, {1.0, 1.0});
  CHECK(
      rv::thermal::response_weighted_radiance_w_m2_sr(box, 300.0) ==
      doctest::Approx(rv::thermal::band_radiance_w_m2_sr({8000.0, 12000.0}, 300.0)).epsilon(1e-13));
  // A triangle 7.5–10–12.5 µm with a zero end: ∫ r B dλ in long double.
  const rv::spectral::Spectrum triangle("triangle", {7500.0, 10000.0, 12500.0}, {0.0, 1.0, 0.0});
  for (double t : {50.0, 300.0, 6000.0}) {
    const auto r = [](real l_m) {
      const real nm = l_m * 1e9L;
      return nm < 10000 ? (nm - 7500) / 2500 : (12500 - nm) / 2500;
    };
    const real lower = rv::thermal::test::integrate(
        [&](real l) { return r(l) * rv::thermal::test::planck_per_m(l, t); }, 7500e-9L, 10000e-9L);
    const real upper = rv::thermal::test::integrate(
        [&](real l) { return r(l) * rv::thermal::test::planck_per_m(l, t); }, 10000e-9L, 12500e-9L);
    const double log_weighted = rv::thermal::log_response_weighted_radiance(triangle, t);
    INFO("T = " << t);
    CHECK(std::abs(static_cast<real>(log_weighted) - std::log(lower + upper)) < 1e-9L);
  }
  const rv::spectral::Spectrum negative("neg", {8000.0, 9000.0}, {1.0, -0.1});
  CHECK_THROWS_AS((void)rv::thermal::log_response_weighted_radiance(negative, 300.0), rv::Error);
}

TEST_CASE("band radiance rejects bad temperatures and bands") {
  CHECK_THROWS_AS((void)rv::thermal::log_band_radiance({8000, 12000}, 0.0), rv::Error);
  CHECK_THROWS_AS((void)rv::thermal::log_band_radiance({8000, 12000}, -5.0), rv::Error);
  CHECK_THROWS_AS((void)rv::thermal::log_band_radiance({8000, 12000}, std::nan("")), rv::Error);
  CHECK_THROWS_AS((void)rv::thermal::log_band_radiance({12000, 8000}, 300.0), rv::Error);
  CHECK_THROWS_AS((void)rv::thermal::log_band_radiance({8000, 8000}, 300.0), rv::Error);
  CHECK_THROWS_AS((void)rv::thermal::log_band_radiance({-1, 8000}, 300.0), rv::Error);
  CHECK_THROWS_AS((void)rv::thermal::log_planck_integral(1.0, 2.0, 4), rv::Error);
}
