#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "rv/sim/astm_g173.hpp"
#include "rv/sim/gauss_legendre.hpp"
#include "rv/sim/world.hpp"
#include "world_test_support.hpp"

using rv::Vec3;
using rv::sim::SkyScale;
using rv::sim::World;
using rv::sim::WorldConfig;

namespace {

// ∫_disk Σ_sun-components w_i Φ_i(λ) dΩ through weights(): Gauss–Legendre in u = μ with
// sin θ = sin α sqrt(1 − u²), dΩ = 2π sin²α u du / cos θ (smooth in u, so 32 nodes are exact
// to rounding), at four azimuths around the sun.
std::vector<double> disk_integral(const World& world) {
  const Vec3 s = world.sun_direction_enu();
  const Vec3 e1 = rv::normalized(rv::cross(s, std::abs(s.z) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0}));
  const Vec3 e2 = rv::cross(s, e1);
  const double sin_alpha = std::sin(world.sun_angular_radius_rad());
  const auto rule = rv::sim::gauss_legendre_unit_interval(32);
  const auto& grid = world.wavelengths_nm();
  std::vector<double> result(grid.size(), 0.0);
  std::vector<float> w(world.component_count());
  const int azimuths = 4;
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
    const double u = rule.nodes[i];
    const double sin_theta = sin_alpha * std::sqrt(1.0 - u * u);
    const double cos_theta = std::sqrt(1.0 - sin_theta * sin_theta);
    const double d_omega =
        2.0 * std::numbers::pi * sin_alpha * sin_alpha * u / cos_theta * rule.weights[i] / azimuths;
    for (int a = 0; a < azimuths; ++a) {
      const double phi = 2.0 * std::numbers::pi * (a + 0.25) / azimuths;
      const Vec3 d = cos_theta * s + sin_theta * (std::cos(phi) * e1 + std::sin(phi) * e2);
      world.weights({}, d, w);
      for (std::size_t c = 0; c < w.size(); ++c) {
        if (world.component_names()[c].rfind("sun_mu", 0) != 0)
          continue;
        for (std::size_t k = 0; k < grid.size(); ++k) {
          result[k] +=
              d_omega * static_cast<double>(w[c]) * world.component_spectra()[c].values()[k];
        }
      }
    }
  }
  return result;
}

}  // namespace

TEST_CASE("the limb-darkened disk integrates back to the direct-normal irradiance") {
  for (const double distance_au : {1.0, 0.9833, 1.0167}) {
    CAPTURE(distance_au);
    WorldConfig c;
    c.sun_direction_enu = world_test::direction_from_elevation(40.0, 150.0);
    c.earth_sun_distance_au = distance_au;
    c.wavelength_max_nm = 1100.0;
    c.wavelength_step_nm = 10.0;
    const World world(c);
    const double alpha = world.sun_angular_radius_rad();
    CHECK(alpha == doctest::Approx(0.2666 * std::numbers::pi / 180.0 / distance_au).epsilon(1e-14));
    CHECK(world.sun_disk_solid_angle_sr() ==
          doctest::Approx(2.0 * std::numbers::pi * (1.0 - std::cos(alpha))).epsilon(1e-12));
    const auto integral = disk_integral(world);
    const auto dni = world.direct_normal_irradiance();
    for (std::size_t k = 0; k < integral.size(); ++k) {
      CAPTURE(dni.wavelengths_nm()[k]);
      // Float weights carry 6e-8 relative rounding; 1e-6 is the tolerance.
      CHECK(integral[k] == doctest::Approx(dni.values()[k]).epsilon(1e-6));
    }
  }
}

TEST_CASE("the direct beam scales as 1/d^2 and the disk is darker at the limb and in the blue") {
  WorldConfig c;
  c.sun_direction_enu = world_test::direction_from_elevation(60.0, 180.0);
  const World near(c);
  c.earth_sun_distance_au = 1.02;
  const World far(c);
  CHECK(near.direct_normal_irradiance().value_at(550) /
            far.direct_normal_irradiance().value_at(550) ==
        doctest::Approx(1.02 * 1.02).epsilon(1e-12));
  const Vec3 s = near.sun_direction_enu();
  const Vec3 side = rv::normalized(rv::cross(s, {0, 0, 1}));
  const double alpha = near.sun_angular_radius_rad();
  const auto at = [&](double fraction, double lambda) {
    const Vec3 d = std::cos(fraction * alpha) * s + std::sin(fraction * alpha) * side;
    return near.spectral_radiance({}, d, lambda);
  };
  CHECK(at(0.9, 450) / at(0.0, 450) < at(0.9, 700) / at(0.0, 700));
  CHECK(at(0.99, 550) < 0.6 * at(0.0, 550));
  // Just outside the disk only the sky remains: orders of magnitude darker.
  CHECK(at(1.01, 550) < 1e-3 * at(0.0, 550));
}

TEST_CASE("sun exactly on the horizon: finite everywhere, a weak direct beam") {
  WorldConfig c;
  c.sun_direction_enu = world_test::direction_from_elevation(0.0, 270.0);
  const World world(c);
  const auto truth = world.truth_json();  // throws on any non-finite number
  CHECK(truth["sun"]["air_mass_kasten_young"].get<double>() ==
        doctest::Approx(37.92).epsilon(1e-3));
  const auto dni = world.direct_normal_irradiance();
  CHECK(dni.integral() > 0.0);
  CHECK(dni.integral() < 0.1 * rv::sim::astm_g173().extraterrestrial.integral(380, 780));
  // The upper half of the disk is above the horizon and visible; the lower half is ground.
  const Vec3 s = world.sun_direction_enu();
  const double alpha = world.sun_angular_radius_rad();
  const Vec3 up = std::cos(0.5 * alpha) * s + std::sin(0.5 * alpha) * Vec3{0, 0, 1};
  const Vec3 down = std::cos(0.5 * alpha) * s - std::sin(0.5 * alpha) * Vec3{0, 0, 1};
  CHECK(world.spectral_radiance({}, up, 650) > 10.0 * world.spectral_radiance({}, down, 650));
  CHECK(std::isfinite(world.spectral_radiance({}, {0, 0, 1}, 400)));
  CHECK(world.diffuse_horizontal_irradiance().integral() > 0.0);
  // Direct horizontal is zero: the global equals the diffuse.
  CHECK(world.global_horizontal_irradiance().value_at(500) ==
        doctest::Approx(world.diffuse_horizontal_irradiance().value_at(500)).epsilon(1e-12));
}

TEST_CASE("sun below the horizon: no direct beam, a twilight sky, nothing non-finite") {
  for (const double elevation : {-0.01, -5.0, -18.0, -90.0}) {
    CAPTURE(elevation);
    WorldConfig c;
    c.sun_direction_enu = world_test::direction_from_elevation(elevation, 90.0);
    const World world(c);
    CHECK(world.truth_json()["sun"]["direct_beam"].get<bool>() == false);
    const auto dni = world.direct_normal_irradiance();  // (a named copy: a range-for over a
    for (const double v : dni.values())
      CHECK(v == 0.0);  // temporary's member would dangle)
    for (std::size_t i = 0; i < world.component_count(); ++i) {
      if (world.component_names()[i].rfind("sun_mu", 0) == 0) {
        for (const double v : world.component_spectra()[i].values())
          CHECK(v == 0.0);
      }
    }
    // IES twilight: type 12 counts as clear, 800 lx at the horizon, × 10^(0.4 h) below.
    CHECK(world_test::luminance(world.diffuse_horizontal_irradiance()) ==
          doctest::Approx(800.0 * std::pow(10.0, 0.4 * elevation)).epsilon(1e-9));
    CHECK(std::isfinite(world.spectral_radiance({}, {0.3, 0.1, 0.2}, 500)));
  }
  // With the sky tied to the direct beam the sky goes dark, finitely.
  WorldConfig c;
  c.sun_direction_enu = world_test::direction_from_elevation(-5.0, 90.0);
  c.sky_scale = SkyScale::diffuse_fraction;
  const World dark(c);
  CHECK(dark.diffuse_horizontal_irradiance().integral() == 0.0);
  CHECK(dark.spectral_radiance({}, {0, 0, 1}, 550) == 0.0);
}

TEST_CASE("sky scale modes: IES daylight at high sun, and the diffuse fraction") {
  WorldConfig c;
  c.sun_direction_enu = {0, 0, 1};
  for (const auto& [type, expected_lx] :
       {std::pair<int, double>{12, 16300.0}, {1, 21300.0}, {8, 45300.0}}) {
    c.cie_sky_type = type;
    const World world(c);
    CHECK(world_test::luminance(world.diffuse_horizontal_irradiance()) ==
          doctest::Approx(expected_lx).epsilon(1e-9));
  }
  c.cie_sky_type = 12;
  c.sun_direction_enu = world_test::direction_from_elevation(25.0, 100.0);
  c.sky_scale = SkyScale::diffuse_fraction;
  c.diffuse_fraction = 0.2;
  const World world(c);
  const double diffuse = world_test::luminance(world.diffuse_horizontal_irradiance());
  const double global = world_test::luminance(world.global_horizontal_irradiance());
  CHECK(diffuse / global == doctest::Approx(0.2).epsilon(1e-9));
}

TEST_CASE("against ASTM G173 direct normal at air mass 1.5 (outside check of the transmittance)") {
  // G173 conditions: AM 1.5 (Z = 48.19°), 1013.25 hPa, 0.34 atm-cm ozone, aerosol optical
  // depth 0.084 at 500 nm (rural). With α = 1.3, β = 0.084 / 2^1.3.
  WorldConfig c;
  c.sun_direction_enu = world_test::direction_from_elevation(90.0 - 48.19, 180.0);
  c.atmosphere.ozone_column_du = 340.0;
  c.atmosphere.angstrom_alpha = 1.3;
  c.atmosphere.angstrom_beta = 0.084 / std::pow(2.0, 1.3);
  c.wavelength_min_nm = 400.0;
  c.wavelength_max_nm = 700.0;
  const World world(c);
  const double ours = world.direct_normal_irradiance().integral(450, 650);
  const double astm = rv::sim::astm_g173().direct_normal.integral(450, 650);
  MESSAGE("450-650 nm direct normal: world " << ours << " W/m2, ASTM G173 " << astm << " W/m2");
  // G173's direct includes 2.5° of circumsolar light and SMARTS's water vapour and aerosol
  // model; they differ by 1.3 %, and 2 % would not hide a wrong optical depth (an error of 0.02
  // in τ at m = 1.5 moves the beam by 3 %).
  CHECK(ours == doctest::Approx(astm).epsilon(0.02));
}
