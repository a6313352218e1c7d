#include <doctest/doctest.h>

#include <functional>
#include <limits>
#include <string>

#include "rv/core/error.hpp"
#include "rv/sim/world.hpp"

using rv::sim::SkyKind;
using rv::sim::World;
using rv::sim::WorldConfig;
using rv::spectral::Spectrum;

TEST_CASE("non-finite or out-of-range configuration is an error naming the field") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    const char* field;
    std::function<void(WorldConfig&)> spoil;
  };
  const Case cases[] = {
      {"sun_direction_enu",
       [&](WorldConfig& c) {
         c.sun_direction_enu = {nan, 0, 1};
       }},
      {"sun_direction_enu",
       [](WorldConfig& c) {
         c.sun_direction_enu = {0, 0, 0};
       }},
      {"earth_sun_distance_au", [](WorldConfig& c) { c.earth_sun_distance_au = 1.2; }},
      {"earth_sun_distance_au", [&](WorldConfig& c) { c.earth_sun_distance_au = inf; }},
      {"wavelength_min_nm", [](WorldConfig& c) { c.wavelength_min_nm = 300; }},
      {"wavelength_max_nm", [](WorldConfig& c) { c.wavelength_max_nm = 1200; }},
      {"wavelength_max_nm", [](WorldConfig& c) { c.wavelength_max_nm = 382; }},
      {"wavelength_step_nm", [](WorldConfig& c) { c.wavelength_step_nm = 0; }},
      {"atmosphere.pressure_hpa", [](WorldConfig& c) { c.atmosphere.pressure_hpa = 100; }},
      {"atmosphere.angstrom_beta", [](WorldConfig& c) { c.atmosphere.angstrom_beta = -0.1; }},
      {"atmosphere.angstrom_alpha", [&](WorldConfig& c) { c.atmosphere.angstrom_alpha = nan; }},
      {"atmosphere.ozone_column_du", [](WorldConfig& c) { c.atmosphere.ozone_column_du = 5000; }},
      {"cie_sky_type", [](WorldConfig& c) { c.cie_sky_type = 0; }},
      {"cie_sky_type", [](WorldConfig& c) { c.cie_sky_type = 16; }},
      {"diffuse_horizontal_illuminance_lx",
       [](WorldConfig& c) { c.diffuse_horizontal_illuminance_lx = -1; }},
      {"diffuse_fraction", [](WorldConfig& c) { c.diffuse_fraction = 1.0; }},
      {"sky_colour_exponent", [](WorldConfig& c) { c.sky_colour_exponent = 9; }},
      {"uniform_sky_radiance", [](WorldConfig& c) { c.sky_kind = SkyKind::uniform; }},
      {"uniform_sky_radiance",
       [](WorldConfig& c) {
         c.sky_kind = SkyKind::uniform;
         c.uniform_sky_radiance = Spectrum("B", {400, 700}, {1, 1});  // does not cover 380–780
       }},
      {"uniform_sky_radiance",
       [](WorldConfig& c) {
         c.sky_kind = SkyKind::uniform;
         c.uniform_sky_radiance = Spectrum("B", {360, 1100}, {1, -1});
       }},
      {"rig_height_m", [](WorldConfig& c) { c.rig_height_m = 0; }},
      {"rig_height_m", [&](WorldConfig& c) { c.rig_height_m = nan; }},
      {"ground_texture_scale_m", [](WorldConfig& c) { c.ground_texture_scale_m = 0; }},
      {"uniform_ground_reflectance",
       [](WorldConfig& c) {
         c.uniform_ground_reflectance = Spectrum("r", {360, 1100}, {0.5, 1.5});
       }},
  };
  for (const auto& test : cases) {
    CAPTURE(test.field);
    WorldConfig config;
    test.spoil(config);
    bool thrown = false;
    try {
      const World world(config);
    } catch (const rv::Error& e) {
      thrown = true;
      CHECK(e.context().field == test.field);
      CHECK(std::string(e.what()).find(test.field) != std::string::npos);
    }
    CHECK(thrown);
  }
}

TEST_CASE("the truth record describes the world") {
  WorldConfig config;
  config.cie_sky_type = 13;
  const World world(config);
  const auto truth = world.truth_json();
  CHECK(truth["schema"] == "rv.sim.world/1");
  CHECK(truth["config"]["cie_sky_type"] == 13);
  CHECK(truth["sky"]["parameters"]["c"] == 16.0);
  CHECK(truth["sun"]["elevation_deg"].get<double>() == doctest::Approx(45.0).epsilon(1e-12));
  CHECK(truth["sun"]["azimuth_deg_from_north"].get<double>() ==
        doctest::Approx(180.0).epsilon(1e-12));
  CHECK(truth["components"].size() == world.component_count());
  CHECK(truth["wavelength_nm"].size() == world.wavelengths_nm().size());
  const double dni = truth["integrated_w_m2"]["direct_normal"].get<double>();
  const double dhi = truth["integrated_w_m2"]["diffuse_horizontal"].get<double>();
  const double ghi = truth["integrated_w_m2"]["global_horizontal"].get<double>();
  CHECK(ghi == doctest::Approx(dni * std::sqrt(0.5) + dhi).epsilon(1e-12));
  // A clear sky at 45°: a plausible visible (380–780 nm) direct beam and a bluish sky.
  CHECK(dni > 300.0);
  CHECK(dni < 800.0);
  const auto dhi_spectrum = world.diffuse_horizontal_irradiance();
  const auto dni_spectrum = world.direct_normal_irradiance();
  CHECK(dhi_spectrum.value_at(450) / dhi_spectrum.value_at(650) >
        dni_spectrum.value_at(450) / dni_spectrum.value_at(650));
}
