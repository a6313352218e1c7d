#include "camera_model_config.hpp"

#include <algorithm>
#include <array>
#include <string>

namespace rv::firmware::detail {

using rv::NumberRange;

CameraOptics read_camera_optics(const TomlTable& table) {
  CameraOptics optics;
  optics.focal_length_mm =
      table.required_double("focal_length_mm", NumberRange::positive(5000, "mm"));
  optics.f_number = table.required_double("f_number", NumberRange::closed(0.5, 128, ""));
  optics.width_px = static_cast<std::size_t>(table.required_int("width_px", 2, 100000));
  optics.height_px = static_cast<std::size_t>(table.required_int("height_px", 2, 100000));
  if (optics.width_px % 2 != 0 || optics.height_px % 2 != 0) {
    table.fail(optics.width_px % 2 != 0 ? "width_px" : "height_px", "odd sensor size",
               "an even number of pixels (whole 2×2 CFA tiles)");
  }
  optics.pixel_pitch_um = table.required_double("pixel_pitch_um", NumberRange::positive(100, "µm"));
  optics.cfa = table.optional_choice("cfa", "RGGB", {"RGGB", "BGGR", "GRBG", "GBRG"});
  optics.adc_bits = static_cast<int>(table.optional_int("adc_bits", 12, 8, 16));
  return optics;
}

CameraSimulation read_camera_simulation(const TomlTable& table) {
  CameraSimulation sim;
  sim.sensitivities = table.optional<std::string>("sensitivities", sim.sensitivities);
  sim.peak_quantum_efficiency = table.optional_double(
      "peak_quantum_efficiency", sim.peak_quantum_efficiency, NumberRange::closed(0.01, 1, ""));
  sim.full_well_e =
      table.optional_double("full_well_e", sim.full_well_e, NumberRange::closed(100, 1e7, "e-"));
  sim.read_noise_e =
      table.optional_double("read_noise_e", sim.read_noise_e, NumberRange::closed(0, 1000, "e-"));
  sim.dark_current_e_per_s = table.optional_double("dark_current_e_per_s", sim.dark_current_e_per_s,
                                                   NumberRange::closed(0, 1e5, "e-/s"));
  sim.prnu_sigma =
      table.optional_double("prnu_sigma", sim.prnu_sigma, NumberRange::closed(0, 0.2, ""));
  sim.gain_e_per_dn = table.optional_double("gain_e_per_dn", sim.gain_e_per_dn,
                                            NumberRange::closed(0.01, 1000, "e-/DN"));
  sim.black_level_dn = table.optional_double("black_level_dn", sim.black_level_dn,
                                             NumberRange::closed(0, 60000, "DN"));
  sim.exposure_error_sigma = table.optional_double("exposure_error_sigma", sim.exposure_error_sigma,
                                                   NumberRange::closed(0, 0.3, ""));
  sim.vignetting_falloff = table.optional_double("vignetting_falloff", sim.vignetting_falloff,
                                                 NumberRange::closed(0, 0.9, ""));
  sim.decentre_x_mm =
      table.optional_double("decentre_x_mm", 0.0, NumberRange::closed(-50, 50, "mm"));
  sim.decentre_y_mm =
      table.optional_double("decentre_y_mm", 0.0, NumberRange::closed(-50, 50, "mm"));
  sim.tilt_x_deg = table.optional_double("tilt_x_deg", 0.0, NumberRange::closed(-10, 10, "deg"));
  sim.tilt_y_deg = table.optional_double("tilt_y_deg", 0.0, NumberRange::closed(-10, 10, "deg"));
  sim.k1 = table.optional_double("k1", 0.0, NumberRange::closed(-1, 1, ""));
  sim.k2 = table.optional_double("k2", 0.0, NumberRange::closed(-1, 1, ""));
  sim.occluder_radius_mm = table.optional_double("occluder_radius_mm", sim.occluder_radius_mm,
                                                 NumberRange::closed(0, 1000, "mm"));
  sim.mount_arm_radius_mm =
      table.optional_double("mount_arm_radius_mm", 0.0, NumberRange::closed(0, 100, "mm"));
  sim.samples_per_pixel_axis =
      static_cast<int>(table.optional_int("samples_per_pixel_axis", 2, 1, 16));
  return sim;
}

nlohmann::json to_json(const CameraOptics& optics) {
  return {{"focal_length_mm", optics.focal_length_mm},
          {"f_number", optics.f_number},
          {"width_px", optics.width_px},
          {"height_px", optics.height_px},
          {"pixel_pitch_um", optics.pixel_pitch_um},
          {"cfa", optics.cfa},
          {"adc_bits", optics.adc_bits}};
}

nlohmann::json to_json(const CameraSimulation& sim) {
  return {{"sensitivities", sim.sensitivities},
          {"peak_quantum_efficiency", sim.peak_quantum_efficiency},
          {"full_well_e", sim.full_well_e},
          {"read_noise_e", sim.read_noise_e},
          {"dark_current_e_per_s", sim.dark_current_e_per_s},
          {"prnu_sigma", sim.prnu_sigma},
          {"gain_e_per_dn", sim.gain_e_per_dn},
          {"black_level_dn", sim.black_level_dn},
          {"exposure_error_sigma", sim.exposure_error_sigma},
          {"vignetting_falloff", sim.vignetting_falloff},
          {"decentre_x_mm", sim.decentre_x_mm},
          {"decentre_y_mm", sim.decentre_y_mm},
          {"tilt_x_deg", sim.tilt_x_deg},
          {"tilt_y_deg", sim.tilt_y_deg},
          {"k1", sim.k1},
          {"k2", sim.k2},
          {"occluder_radius_mm", sim.occluder_radius_mm},
          {"mount_arm_radius_mm", sim.mount_arm_radius_mm},
          {"samples_per_pixel_axis", sim.samples_per_pixel_axis}};
}

}  // namespace rv::firmware::detail
