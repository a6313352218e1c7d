#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "rv/sim/world.hpp"
#include "world_test_support.hpp"

using rv::Vec3;
using rv::sim::SkyKind;
using rv::sim::SkyScale;
using rv::sim::World;
using rv::sim::WorldConfig;
using rv::spectral::Spectrum;

namespace {

WorldConfig furnace(double reflectance) {
  WorldConfig c;
  c.sky_kind = SkyKind::uniform;
  // A sloped, non-grey B(λ) so that a wavelength mix-up would show.
  c.uniform_sky_radiance = Spectrum("B", {360, 1100}, {0.05, 0.05 + 1e-4 * 740});
  c.uniform_ground_reflectance = Spectrum("rho", {360, 1100}, {reflectance, reflectance});
  return c;
}

}  // namespace

TEST_CASE("furnace: a white Lambertian ground under a uniform sky of radiance B gives B") {
  const World world(furnace(1.0));
  CHECK(world.component_names() == std::vector<std::string>{"sky", "ground"});
  const Spectrum& b = *world.config().uniform_sky_radiance;
  // Downward, grazing and upward views, on and between grid knots.
  for (const Vec3 d : {Vec3{0, 0, -1}, Vec3{0.3, -0.2, -0.9}, Vec3{1, 0, -1e-6}, Vec3{0, 0, 1},
                       Vec3{0.5, 0.5, 0.1}}) {
    for (const double lambda : {380.0, 432.5, 550.0, 777.7, 780.0}) {
      CAPTURE(lambda);
      // E = π B exactly by the quadrature, so L = ρ E / π = B to rounding; 1e-6 is the
      // issue's tolerance, the float weights are exact here (1 and 0).
      CHECK(world.spectral_radiance({0.1, -0.2, 0.3}, d, lambda) ==
            doctest::Approx(b.value_at(lambda)).epsilon(1e-6));
      CHECK(world_test::radiance_from_weights(world, {0, 0, 0}, d, lambda) ==
            doctest::Approx(b.value_at(lambda)).epsilon(1e-6));
    }
  }
}

TEST_CASE("furnace: the sky irradiance of a uniform sky is pi B, a grey ground reflects rho B") {
  const World world(furnace(0.3));
  const auto dhi = world.diffuse_horizontal_irradiance();
  const Spectrum& b = *world.config().uniform_sky_radiance;
  for (std::size_t k = 0; k < dhi.size(); ++k) {
    const double lambda = dhi.wavelengths_nm()[k];
    CHECK(dhi.values()[k] == doctest::Approx(std::numbers::pi * b.value_at(lambda)).epsilon(1e-9));
  }
  CHECK(world.direct_normal_irradiance().integral() == 0.0);
  CHECK(world.spectral_radiance({}, {0, 0, -1}, 600.0) ==
        doctest::Approx(0.3 * b.value_at(600.0)).epsilon(1e-9));
}

TEST_CASE("CIE sky: the diffuse illuminance and zenith luminance are what was asked for") {
  WorldConfig c;
  c.sun_direction_enu = world_test::direction_from_elevation(35.0, 200.0);
  c.sky_scale = SkyScale::diffuse_illuminance;
  c.diffuse_horizontal_illuminance_lx = 20000.0;
  const World world(c);
  // Both colours are normalised to unit luminance with the same exact integrals, so the
  // luminance of the diffuse irradiance is the target to rounding.
  CHECK(world_test::luminance(world.diffuse_horizontal_irradiance()) ==
        doctest::Approx(20000.0).epsilon(1e-9));
  // At the zenith the CIE parts add to 1: the zenith luminance.
  const auto truth = world.truth_json();
  std::vector<double> zenith;
  for (const double lambda : world.wavelengths_nm()) {
    zenith.push_back(world.spectral_radiance({}, {0, 0, 1}, lambda));
  }
  CHECK(world_test::luminance(Spectrum("zenith", world.wavelengths_nm(), zenith)) ==
        doctest::Approx(truth["sky"]["zenith_luminance_cd_m2"].get<double>()).epsilon(1e-9));
  // The quadrature's estimated error is small.
  CHECK(truth["sky"]["quadrature"]["relative_change_from_half_nodes"].get<double>() < 1e-4);
}

TEST_CASE("CIE sky: an independent midpoint integration of the radiance gives the irradiance") {
  WorldConfig c;
  c.sun_direction_enu = world_test::direction_from_elevation(50.0, 120.0);
  c.cie_sky_type = 13;
  const World world(c);
  // Midpoint rule in (Z, φ), 90 × 180 cells, through the fast interface; sky components only
  // (the sun disk is the direct beam, counted apart). Its error is O(h²) ≈ 1e-4 here.
  const auto names = world.component_names();
  std::vector<float> w(world.component_count());
  const double lambda = 550.0;
  double irradiance = 0.0;
  const int nz = 90, nphi = 180;
  const double dz = (std::numbers::pi / 2) / nz, dphi = 2 * std::numbers::pi / nphi;
  for (int i = 0; i < nz; ++i) {
    const double z = (i + 0.5) * dz;
    for (int j = 0; j < nphi; ++j) {
      const double phi = (j + 0.5) * dphi;
      world.weights({}, {std::sin(z) * std::cos(phi), std::sin(z) * std::sin(phi), std::cos(z)}, w);
      double radiance = 0.0;
      for (std::size_t k = 0; k < w.size(); ++k) {
        if (names[k].rfind("sky", 0) == 0) {
          radiance += static_cast<double>(w[k]) * world.component_spectra()[k].value_at(lambda);
        }
      }
      irradiance += radiance * std::cos(z) * std::sin(z) * dz * dphi;
    }
  }
  CHECK(irradiance ==
        doctest::Approx(world.diffuse_horizontal_irradiance().value_at(lambda)).epsilon(1e-3));
}

TEST_CASE("a uniform ground under sun and sky has radiance rho (E_dn sin h + E_d) / pi") {
  WorldConfig c;
  c.sun_direction_enu = world_test::direction_from_elevation(30.0, 180.0);
  c.uniform_ground_reflectance = Spectrum("rho", {360, 1100}, {0.5, 0.5});
  const World world(c);
  const double lambda = 555.0;
  const double expected = 0.5 *
                          (world.direct_normal_irradiance().value_at(lambda) * 0.5 +
                           world.diffuse_horizontal_irradiance().value_at(lambda)) /
                          std::numbers::pi;
  CHECK(world.global_horizontal_irradiance().value_at(lambda) ==
        doctest::Approx(expected * std::numbers::pi / 0.5).epsilon(1e-12));
  CHECK(world.spectral_radiance({}, {0.2, 0.1, -0.8}, lambda) ==
        doctest::Approx(expected).epsilon(1e-12));
}
