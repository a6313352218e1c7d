// The world's truth record: what a check of the pipeline needs to know about this world.
#include <cmath>
#include <numbers>

#include "rv/core/error.hpp"
#include "rv/sim/world.hpp"

namespace rv::sim {
namespace {

nlohmann::json vec(const Vec3& v) {
  return nlohmann::json::array({v.x, v.y, v.z});
}

double integral_w_m2(const std::vector<double>& grid, const std::vector<double>& values) {
  return spectral::Spectrum("s", grid, values).integral();
}

// Every number in the record must be finite (JSON has no NaN; a NaN here is a bug upstream).
void require_finite_json(const nlohmann::json& j, const std::string& path) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    throw Error({.field = path}, "world truth: value is not finite");
  }
  if (j.is_object()) {
    for (const auto& [key, value] : j.items())
      require_finite_json(value, path + "." + key);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      require_finite_json(j[i], path + "[" + std::to_string(i) + "]");
    }
  }
}

}  // namespace

nlohmann::json World::truth_json() const {
  using nlohmann::json;
  const auto& c = config_;
  json config = {
      {"sun_direction_enu", vec(c.sun_direction_enu)},
      {"earth_sun_distance_au", c.earth_sun_distance_au},
      {"wavelength_min_nm", c.wavelength_min_nm},
      {"wavelength_max_nm", c.wavelength_max_nm},
      {"wavelength_step_nm", c.wavelength_step_nm},
      {"atmosphere",
       {{"pressure_hpa", c.atmosphere.pressure_hpa},
        {"angstrom_beta", c.atmosphere.angstrom_beta},
        {"angstrom_alpha", c.atmosphere.angstrom_alpha},
        {"ozone_column_du", c.atmosphere.ozone_column_du},
        {"aerosol_single_scattering_albedo", c.atmosphere.aerosol_single_scattering_albedo},
        {"aerosol_asymmetry", c.atmosphere.aerosol_asymmetry}}},
      {"sky_kind", to_string(c.sky_kind)},
      {"cie_sky_type", c.cie_sky_type},
      {"sky_scale", to_string(c.sky_scale)},
      {"diffuse_horizontal_illuminance_lx", c.diffuse_horizontal_illuminance_lx},
      {"diffuse_fraction", c.diffuse_fraction},
      {"sky_colour_exponent", c.sky_colour_exponent},
      {"rig_height_m", c.rig_height_m},
      {"ground_seed", c.ground_seed},
      {"ground_texture_scale_m", c.ground_texture_scale_m},
      {"uniform_ground", c.uniform_ground_reflectance.has_value()}};

  const double azimuth_deg = std::fmod(
      std::atan2(sun_direction_.x, sun_direction_.y) * 180.0 / std::numbers::pi + 360.0, 360.0);
  json sun = {{"direction_enu", vec(sun_direction_)},
              {"elevation_deg", sun_elevation_deg_},
              {"azimuth_deg_from_north", azimuth_deg},
              {"direct_beam", sun_has_beam_},
              {"air_mass_kasten_young", air_mass_},
              {"angular_radius_deg", sun_radius_rad_ * 180.0 / std::numbers::pi},
              {"disk_solid_angle_sr", disk_solid_angle_sr_}};

  json sky = {{"kind", to_string(c.sky_kind)}};
  if (c.sky_kind == SkyKind::cie_general) {
    sky["cie_sky_type"] = c.cie_sky_type;
    sky["description"] = cie_standard_sky_description(c.cie_sky_type);
    sky["parameters"] = {{"a", cie_.a}, {"b", cie_.b}, {"c", cie_.c}, {"d", cie_.d}, {"e", cie_.e}};
    sky["luminance_sun_direction_enu"] = vec(sky_sun_direction_);
    sky["scale"] = to_string(c.sky_scale);
    sky["diffuse_horizontal_illuminance_lx"] = diffuse_illuminance_lx_;
    sky["zenith_luminance_cd_m2"] = zenith_luminance_reported_cd_m2_;
    sky["background_integral_sr"] = background_integral_sr_;
    sky["circumsolar_integral_sr"] = circumsolar_integral_sr_;
    sky["quadrature"] = {{"rule", "Gauss-Legendre in cos Z x uniform azimuth"},
                         {"relative_change_from_half_nodes", quadrature_relative_change_}};
  }

  json components = json::array();
  for (const auto& s : spectra_) {
    components.push_back({{"name", s.name()}, {"unit", s.unit()}, {"values", s.values()}});
  }
  json materials = json::array();
  for (const auto& m : ground_materials_)
    materials.push_back(m.name());

  json truth = {
      {"schema", "rv.sim.world/1"},
      {"config", config},
      {"sun", sun},
      {"sky", sky},
      {"ground", {{"materials", materials}, {"texture", "value noise, 4 octaves, SplitMix64"}}},
      {"integrated_w_m2",
       {{"direct_normal", integral_w_m2(grid_nm_, direct_normal_)},
        {"diffuse_horizontal", integral_w_m2(grid_nm_, diffuse_horizontal_)},
        {"global_horizontal", integral_w_m2(grid_nm_, global_horizontal_)}}},
      {"wavelength_nm", grid_nm_},
      {"extraterrestrial_irradiance_w_m2_nm", extraterrestrial_},
      {"direct_transmittance", transmittance_},
      {"direct_normal_irradiance_w_m2_nm", direct_normal_},
      {"diffuse_horizontal_irradiance_w_m2_nm", diffuse_horizontal_},
      {"global_horizontal_irradiance_w_m2_nm", global_horizontal_},
      {"components", components},
      {"models",
       {{"extraterrestrial", "ASTM G173-03 extraterrestrial, box-averaged to the grid, / d^2"},
        {"air_mass", "Kasten & Young 1989"},
        {"rayleigh", "Bodhaine et al. 1999 eq. 30, scaled by pressure"},
        {"aerosol", "Angstrom beta (lambda / 1000 nm)^-alpha"},
        {"ozone", "Serdyuchenko et al. 2014 cross-sections, 233 K, 10 nm bins"},
        {"limb_darkening", "Neckel 2005 analytical 5th-order polynomial in mu"},
        {"sky", "CIE general sky, ISO 15469:2004 / CIE S 011/E:2003"},
        {"sky_scale",
         c.sky_scale == SkyScale::two_stream
             ? "delta-Eddington two-stream (Joseph et al. 1976; Meador & Weaver 1980) of the "
               "world's Rayleigh + aerosol layer under its ozone, over the ground's mean "
               "albedo; twilight: IES RP-21 1984"
             : "IES RP-21 1984 diffuse illuminance, twilight 0.4 decades per degree"}}}};
  require_finite_json(truth, "truth");
  return truth;
}

}  // namespace rv::sim
