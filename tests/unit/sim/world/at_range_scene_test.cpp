#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "rv/core/error.hpp"
#include "rv/sim/at_range_scene.hpp"
#include "rv/sim/world.hpp"

using namespace rv::sim;
using rv::Vec3;
using rv::spectral::Spectrum;

namespace {

constexpr double kB = 0.05;  // W m⁻² sr⁻¹ nm⁻¹

// The furnace: uniform sky B and a white Lambertian ground, which then also has radiance B.
World furnace() {
  WorldConfig config;
  config.sky_kind = SkyKind::uniform;
  config.uniform_sky_radiance = Spectrum("B", {380, 780}, {kB, kB}, "W m-2 sr-1 nm-1", "test");
  config.uniform_ground_reflectance = Spectrum("white", {380, 780}, {1.0, 1.0});
  return World(config);
}

VerticalTarget grey_board(double north_m, double reflectance) {
  return {.name = "grey",
          .east_m = 0.0,
          .north_m = north_m,
          .bottom_above_ground_m = 0.0,
          .width_m = 4.0,
          .height_m = 4.0,
          .columns = 1,
          .rows = 1,
          .reflectances = {Spectrum("grey", {380, 780}, {reflectance, reflectance})},
          .pad_radius_m = 0.0,
          .pad_material = {}};
}

double radiance_at(const AtRangeScene& scene, const Vec3& origin, const Vec3& d, double nm) {
  std::array<float, 64> w{};
  scene.weights(origin, d, std::span<float>(w.data(), scene.component_count()));
  double sum = 0.0;
  for (std::size_t i = 0; i < scene.component_count(); ++i) {
    sum += static_cast<double>(w[i]) * scene.component_spectra()[i].value_at(nm);
  }
  return sum;
}

}  // namespace

TEST_CASE("a vertical board in the furnace receives πB and returns ρB") {
  const World world = furnace();
  const AtRangeScene scene(world, {.visibility_m = 1e9, .targets = {grey_board(50.0, 0.4)}});
  // Half the face's hemisphere is sky, half is ground, both of radiance B: E = πB exactly
  // (Gauss–Legendre in μ is exact for a uniform field).
  for (const double nm : {400.0, 550.0, 700.0}) {
    CAPTURE(nm);
    CHECK(scene.face_irradiance(0).value_at(nm) ==
          doctest::Approx(std::numbers::pi * kB).epsilon(1e-9));
  }
  const std::size_t patch = world.component_count();  // first target component
  CHECK(scene.component_spectra()[patch].value_at(550) == doctest::Approx(0.4 * kB).epsilon(1e-9));
}

TEST_CASE("Koschmieder: a board at range is seen as τ·L₀ + (1 − τ)·L_horizon") {
  const World world = furnace();
  const double visibility_m = 5000.0;
  const double range_m = 2000.0;
  const AtRangeScene scene(world,
                           {.visibility_m = visibility_m, .targets = {grey_board(range_m, 0.2)}});
  const double tau = std::exp(-3.912 * range_m / visibility_m);
  CHECK(scene.transmittance(range_m) == doctest::Approx(tau).epsilon(1e-15));
  // A level ray at the board's middle height (the rig origin is 1.5 m above the ground).
  const Vec3 origin{0.0, 0.0, 0.0};
  const Vec3 d = rv::normalized(Vec3{0.0, range_m, 0.5});
  const double distance = range_m / d.y;
  const double expected =
      scene.transmittance(distance) * 0.2 * kB + (1.0 - scene.transmittance(distance)) * kB;
  CHECK(radiance_at(scene, origin, d, 550.0) == doctest::Approx(expected).epsilon(1e-6));
  // Beside the board the ray reaches the ground far away: almost the horizon radiance.
  const Vec3 beside = rv::normalized(Vec3{100.0, range_m, -1.0});
  CHECK(radiance_at(scene, origin, beside, 550.0) == doctest::Approx(kB).epsilon(1e-5));
  // A sky ray is left as the world gives it.
  CHECK(radiance_at(scene, origin, {0.0, 0.0, 1.0}, 550.0) == doctest::Approx(kB).epsilon(1e-6));
}

TEST_CASE("the ColorChecker's patches are addressed row by row as the rig sees them") {
  const World world = furnace();
  AtRangeConfig config = default_at_range_layout();
  config.visibility_m = 1e12;  // no haze: the patch radiance itself
  const AtRangeScene scene(world, config);
  const auto& chart = config.targets.at(2);
  REQUIRE(chart.name == "colorchecker");
  // The centre of the top-left patch (dark skin) and the bottom-right one (black).
  const Vec3 bottom{chart.east_m, chart.north_m, -1.5 + chart.bottom_above_ground_m};
  const auto patch_centre = [&](int column, int row) {
    return bottom + Vec3{(column + 0.5) / 6.0 * chart.width_m - 0.5 * chart.width_m, 0.0,
                         chart.height_m * (1.0 - (row + 0.5) / 4.0)};
  };
  const Vec3 origin{0.0, 0.0, 0.0};
  const double dark_skin = radiance_at(scene, origin, rv::normalized(patch_centre(0, 0)), 600.0);
  const double black = radiance_at(scene, origin, rv::normalized(patch_centre(5, 3)), 600.0);
  CHECK(dark_skin == doctest::Approx(chart.reflectances[0].value_at(600.0) * kB).epsilon(1e-5));
  CHECK(black == doctest::Approx(chart.reflectances[23].value_at(600.0) * kB).epsilon(1e-5));
}

TEST_CASE("bad at-range configurations are refused with the field") {
  const World world = furnace();
  CHECK_THROWS_WITH_AS(AtRangeScene(world, {.visibility_m = 0.0, .targets = {}}),
                       doctest::Contains("visibility_m"), rv::Error);
  VerticalTarget target = grey_board(50.0, 0.5);
  target.columns = 2;  // two patches, one reflectance
  CHECK_THROWS_WITH_AS(AtRangeScene(world, {.visibility_m = 1e4, .targets = {target}}),
                       doctest::Contains("targets[0] (grey)"), rv::Error);
}

TEST_CASE("the default layout: two three-material boards on one bearing, truth to rebuild a ray") {
  const World world{WorldConfig{}};
  const AtRangeScene scene(world, default_at_range_layout());
  const auto& targets = scene.config().targets;
  REQUIRE(targets.size() == 3);
  // The aerial-perspective fit needs ≥ 2 pairs of distinct radiance: three columns of three
  // materials, the same near and far, on one bearing (faces lit alike).
  for (std::size_t b = 0; b < 2; ++b) {
    CAPTURE(targets[b].name);
    CHECK(targets[b].columns == 3);
    CHECK(targets[b].rows == 1);
    for (std::size_t c = 0; c < 3; ++c) {
      CHECK(targets[b].reflectances[c].name() == targets[0].reflectances[c].name());
    }
  }
  CHECK(targets[0].reflectances[0].name() != targets[0].reflectances[1].name());
  CHECK(targets[0].east_m / targets[0].north_m ==
        doctest::Approx(targets[1].east_m / targets[1].north_m).epsilon(1e-12));
  // Rebuild the radiance of the ray to each target's face centre from the truth alone:
  // L = τ(s) L₀ + (1 − τ(s)) L_h with s the slant range and L_h the horizon radiance listed.
  const auto truth = scene.truth_json();
  const auto& grid = truth["wavelength_nm"];
  const std::size_t k = grid.size() / 2;  // any wavelength knot
  const double nm = grid[k].get<double>();
  const Vec3 origin{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& t = truth["targets"][i];
    CAPTURE(t["name"].get<std::string>());
    const Vec3 centre = scene.face_centre_m(i);
    CHECK(t["slant_range_m"].get<double>() == doctest::Approx(rv::norm(centre)).epsilon(1e-12));
    const double tau = t["transmittance_at_slant_range"].get<double>();
    CHECK(tau == doctest::Approx(std::exp(-3.912 * rv::norm(centre) / 20000.0)).epsilon(1e-12));
    // The middle column (dry soil) is hit by the centre ray.
    const double l0 = t["patches"][1]["radiance_w_m2_sr_nm"][k].get<double>();
    const double lh = t["horizon_radiance_w_m2_sr_nm"][k].get<double>();
    // 1e-5: the weights are floats.
    CHECK(radiance_at(scene, origin, rv::normalized(centre), nm) ==
          doctest::Approx(tau * l0 + (1.0 - tau) * lh).epsilon(1e-5));
  }
  // In the furnace the horizon is B everywhere.
  const World f = furnace();
  const AtRangeScene uniform(f, {.visibility_m = 1e4, .targets = {grey_board(50.0, 0.3)}});
  const auto horizon = uniform.horizon_radiance(origin, {0.3, 1.0, -0.01});
  CHECK(horizon.value_at(550.0) == doctest::Approx(kB).epsilon(1e-6));
  CHECK(uniform.truth_json()["targets"][0]["horizon_radiance_w_m2_sr_nm"][0].get<double>() ==
        doctest::Approx(kB).epsilon(1e-6));
}
