// SPECTRL2 and its inputs at the stiff ends: grazing sun, sun below the horizon, a dry and
// a clean atmosphere, tilted planes, bad input; and the air-mass and water-vapour formulas.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "rv/atmosphere/air_mass.hpp"
#include "rv/atmosphere/spectrl2.hpp"
#include "rv/core/error.hpp"

namespace {

using rv::atmosphere::Spectrl2Input;
using rv::atmosphere::Spectrl2Spectra;

void check_all_finite_non_negative(const Spectrl2Spectra& s) {
  for (const auto* v : {&s.extraterrestrial, &s.direct_normal, &s.diffuse_horizontal,
                        &s.global_horizontal, &s.direct_on_plane, &s.sky_diffuse_on_plane,
                        &s.ground_diffuse_on_plane, &s.global_on_plane}) {
    REQUIRE(v->size() == 122);
    for (double x : *v) {
      CHECK(std::isfinite(x));
      CHECK(x >= 0.0);
    }
  }
}

double sum(const std::vector<double>& v) {
  double total = 0.0;
  for (double x : v)
    total += x;
  return total;
}

}  // namespace

TEST_CASE("kasten-young air mass overhead and at 60 degrees and grazing") {
  // m(0) = 1 / (1 + 0.50572 · 96.07995^−1.6364) = 0.99972 (the formula's value at zenith).
  CHECK(rv::atmosphere::kasten_young_1989_air_mass(0.0) == doctest::Approx(0.999714).epsilon(1e-5));
  // Kasten & Young (1989) Table: 60° → 1.995 (close to sec z = 2).
  CHECK(rv::atmosphere::kasten_young_1989_air_mass(60.0) == doctest::Approx(1.9942).epsilon(5e-4));
  // Near the horizon the air mass stays finite: eq. 3 by hand at 89°,
  // 1 / (0.0174524 + 0.50572 · 7.07995^−1.6364) = 26.3106.
  const double m89 = rv::atmosphere::kasten_young_1989_air_mass(89.0);
  CHECK(m89 == doctest::Approx(26.3106).epsilon(1e-5));
  CHECK_THROWS_AS(rv::atmosphere::kasten_young_1989_air_mass(90.0), rv::Error);
  CHECK_THROWS_AS(rv::atmosphere::kasten_young_1989_air_mass(std::nan("")), rv::Error);
}

TEST_CASE("earth-sun distance factor: perihelion and aphelion") {
  // Spencer's series: about 1.0335 in early January, 0.9666 in early July (±3.4 %).
  CHECK(rv::atmosphere::earth_sun_distance_factor(3) == doctest::Approx(1.0344).epsilon(1e-3));
  CHECK(rv::atmosphere::earth_sun_distance_factor(185) == doctest::Approx(0.9666).epsilon(1e-3));
  CHECK_THROWS_AS(rv::atmosphere::earth_sun_distance_factor(0), rv::Error);
  CHECK_THROWS_AS(rv::atmosphere::earth_sun_distance_factor(367), rv::Error);
}

TEST_CASE("gueymard94 precipitable water against pvlib's published test values") {
  // pvlib tests/test_atmosphere.py::test_gueymard94_pw (its values, 8 digits).
  CHECK(rv::atmosphere::precipitable_water_gueymard94_cm(0, 30) ==
        doctest::Approx(0.33702061).epsilon(1e-7));
  CHECK(rv::atmosphere::precipitable_water_gueymard94_cm(0, 100) ==
        doctest::Approx(1.12340202).epsilon(1e-7));
  CHECK(rv::atmosphere::precipitable_water_gueymard94_cm(20, 30) ==
        doctest::Approx(1.12040963).epsilon(1e-7));
  CHECK(rv::atmosphere::precipitable_water_gueymard94_cm(20, 100) ==
        doctest::Approx(3.73469877).epsilon(1e-7));
  CHECK(rv::atmosphere::precipitable_water_gueymard94_cm(40, 30) ==
        doctest::Approx(3.44859767).epsilon(1e-7));
  CHECK(rv::atmosphere::precipitable_water_gueymard94_cm(40, 100) ==
        doctest::Approx(11.49532557).epsilon(1e-7));
  // Dry air: the documented floor of 0.1 cm.
  CHECK(rv::atmosphere::precipitable_water_gueymard94_cm(20, 0) == 0.1);
  CHECK_THROWS_AS(rv::atmosphere::precipitable_water_gueymard94_cm(20, 101), rv::Error);
  CHECK_THROWS_AS(rv::atmosphere::precipitable_water_gueymard94_cm(80, 50), rv::Error);
}

TEST_CASE("spectrl2 at 89 degrees zenith is finite and strongly reddened") {
  Spectrl2Input in;
  in.apparent_zenith_deg = 89.0;
  in.incidence_deg = 89.0;
  in.day_of_year = 172;
  const Spectrl2Spectra s = rv::atmosphere::spectrl2(in);
  check_all_finite_non_negative(s);
  CHECK_FALSE(s.sun_below_horizon);
  CHECK(s.relative_air_mass == doctest::Approx(26.3106).epsilon(1e-5));
  // Rayleigh optical depth at 300 nm is about 1.2, so m = 26 leaves e^-32 of the beam.
  CHECK(s.direct_normal[0] < 1e-12);
  // The blue beam is gone while the near infrared still passes (1040 nm, index 63).
  CHECK(s.direct_normal[63] > 0.05 * s.extraterrestrial[63]);
  CHECK(s.direct_normal[20] < 1e-3 * s.extraterrestrial[20]);
}

TEST_CASE("spectrl2 with the sun below the horizon gives zero surface irradiance") {
  for (double zenith : {90.0, 95.0, 180.0}) {
    Spectrl2Input in;
    in.apparent_zenith_deg = zenith;
    in.incidence_deg = 90.0;
    const Spectrl2Spectra s = rv::atmosphere::spectrl2(in);
    check_all_finite_non_negative(s);
    CHECK(s.sun_below_horizon);
    CHECK(sum(s.direct_normal) == 0.0);
    CHECK(sum(s.diffuse_horizontal) == 0.0);
    CHECK(sum(s.global_on_plane) == 0.0);
    CHECK(sum(s.extraterrestrial) > 1.0);  // the top of the atmosphere is still lit
  }
}

TEST_CASE("spectrl2 without water or ozone or aerosol leaves only Rayleigh and mixed gases") {
  Spectrl2Input in;
  in.apparent_zenith_deg = 0.0;
  in.incidence_deg = 0.0;
  in.precipitable_water_cm = 0.0;
  in.ozone_atm_cm = 0.0;
  in.aerosol_turbidity_500nm = 0.0;
  in.pressure_pa = 101300.0;
  in.relative_air_mass = 1.0;
  const Spectrl2Spectra s = rv::atmosphere::spectrl2(in);
  check_all_finite_non_negative(s);
  // At 1100 nm (index 65) there is no mixed-gas absorption: T = T_r alone, eq. 2-4 with
  // λ = 1.1 µm: exp(−1 / (1.1⁴ (115.6406 − 1.3366 / 1.21))) = exp(−0.005945).
  const double expected =
      s.extraterrestrial[65] * std::exp(-1.0 / (std::pow(1.1, 4) * (115.6406 - 1.3366 / 1.21)));
  CHECK(s.direct_normal[65] == doctest::Approx(expected).epsilon(1e-12));
  // No aerosol: the aerosol diffuse term vanishes, only Rayleigh and reflections remain,
  // so the diffuse is far below the direct in the near infrared.
  CHECK(s.diffuse_horizontal[65] < 0.01 * s.direct_normal[65]);
}

TEST_CASE("spectrl2 on a vertical wall facing the sun and facing away") {
  Spectrl2Input in;
  in.apparent_zenith_deg = 60.0;
  in.tilt_deg = 90.0;
  in.ground_albedo = 0.3;
  in.incidence_deg = 30.0;  // facing the sun
  const Spectrl2Spectra toward = rv::atmosphere::spectrl2(in);
  in.incidence_deg = 150.0;  // facing away: no beam, no circumsolar
  const Spectrl2Spectra away = rv::atmosphere::spectrl2(in);
  check_all_finite_non_negative(toward);
  check_all_finite_non_negative(away);
  CHECK(sum(away.direct_on_plane) == 0.0);
  for (std::size_t i = 0; i < 122; ++i) {
    // Eq. 3-18 for a vertical plane: ground term is half the albedo times the global.
    CHECK(toward.ground_diffuse_on_plane[i] ==
          doctest::Approx(0.5 * 0.3 * toward.global_horizontal[i]).epsilon(1e-12));
    CHECK(toward.global_on_plane[i] >= away.global_on_plane[i]);
  }
}

TEST_CASE("spectrl2 rejects bad input naming the field") {
  const auto message = [](Spectrl2Input in) {
    try {
      (void)rv::atmosphere::spectrl2(in);
    } catch (const rv::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Spectrl2Input in;
  in.pressure_pa = 1013.0;  // hPa given where Pa is expected
  CHECK(message(in).find("pressure_pa") != std::string::npos);
  in = {};
  in.ground_albedo = 1.5;
  CHECK(message(in).find("ground_albedo") != std::string::npos);
  in = {};
  in.precipitable_water_cm = std::nan("");
  CHECK(message(in).find("precipitable_water_cm") != std::string::npos);
  in = {};
  in.day_of_year = 0;
  CHECK(message(in).find("day_of_year") != std::string::npos);
  in = {};
  in.relative_air_mass = 0.5;
  CHECK(message(in).find("relative_air_mass") != std::string::npos);
}
