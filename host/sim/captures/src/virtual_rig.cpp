#include "rv/sim/virtual_rig.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"
#include "rv/sim/at_range_scene.hpp"
#include "rv/spectral/spectral_library.hpp"

namespace rv::sim {
namespace {

constexpr double kMm = 1e-3;

const firmware::CameraOptics& optics_of(const firmware::CameraConfig& camera,
                                        const std::string& rig_file) {
  if (!camera.optics) {
    throw Error({.file = rig_file,
                 .field = "cameras." + camera.id + ".optics",
                 .expected = "the camera's optics table (focal length, f-number, sensor size)"},
                "the virtual rig cannot simulate a camera without its optics");
  }
  return *camera.optics;
}

const firmware::CameraSimulation& simulation_of(const firmware::CameraConfig& camera,
                                                const std::string& rig_file) {
  if (!camera.simulation) {
    throw Error({.file = rig_file,
                 .field = "cameras." + camera.id + ".simulation",
                 .expected = "the simulated sensor truth (sim cameras only)"},
                "the virtual rig cannot simulate a camera without its simulation table");
  }
  return *camera.simulation;
}

PerspectiveCamera camera_intrinsics(const firmware::CameraConfig& camera,
                                    const std::string& rig_file) {
  const auto& optics = optics_of(camera, rig_file);
  const auto& sim = simulation_of(camera, rig_file);
  PerspectiveCamera intrinsics;
  intrinsics.focal_length_m = optics.focal_length_mm * kMm;
  intrinsics.pixel_pitch_m = optics.pixel_pitch_um * 1e-6;
  intrinsics.width_px = optics.width_px;
  intrinsics.height_px = optics.height_px;
  intrinsics.k1 = sim.k1;
  intrinsics.k2 = sim.k2;
  return intrinsics;
}

MirrorView mirror_view_for(const firmware::CameraConfig& camera,
                           const firmware::MirrorConfig& mirror, bool facing_up,
                           const std::string& rig_file) {
  const auto& sim = simulation_of(camera, rig_file);
  MirrorAssemblySpec spec;
  spec.camera = camera_intrinsics(camera, rig_file);
  spec.focal_parameter_m = mirror.focal_parameter_mm * kMm;
  spec.rim_radius_m = mirror.rim_radius_mm * kMm;
  spec.camera_distance_m = mirror.camera_distance_mm * kMm;
  spec.facing_up = facing_up;
  spec.apex_position_m = {0.0, 0.0, facing_up ? kMirrorApexOffset_m : -kMirrorApexOffset_m};
  spec.occluder_radius_m = sim.occluder_radius_mm * kMm;
  spec.misalignment = {.decentre_x_m = sim.decentre_x_mm * kMm,
                       .decentre_y_m = sim.decentre_y_mm * kMm,
                       .tilt_x_rad = sim.tilt_x_deg * kRadiansPerDegree,
                       .tilt_y_rad = sim.tilt_y_deg * kRadiansPerDegree};
  MirrorView view = make_mirror_view(spec);
  if (sim.mount_arm_radius_mm > 0.0) {
    // The strut that holds the camera over the mirror: a rod on the east side, from beside
    // the camera body to just outside the mirror's rim. Seen in the mirror it hides a narrow
    // sector of the view, as the struts of a real rig do.
    const double arm_m = sim.mount_arm_radius_mm * kMm;
    const Vec3 east{1.0, 0.0, 0.0};
    const Vec3 apex = view.mirror.apex_position_m;
    const Vec3 camera_end = view.camera.position_m + (spec.occluder_radius_m + arm_m) * east;
    const Vec3 mirror_end = apex + (spec.rim_radius_m + 2.0 * arm_m) * east;
    view.mount_arm = CylinderOccluder{camera_end, mirror_end, arm_m};
  }
  return view;
}

SimulatedCamera simulated_camera(const firmware::CameraConfig& camera,
                                 const std::string& rig_file) {
  return {camera, sensor_params_for(camera, rig_file),
          static_cast<std::size_t>(simulation_of(camera, rig_file).samples_per_pixel_axis)};
}

}  // namespace

SensorParams sensor_params_for(const firmware::CameraConfig& camera, const std::string& rig_file) {
  const auto& optics = optics_of(camera, rig_file);
  const auto& sim = simulation_of(camera, rig_file);
  SensorParams params;
  params.sensitivities = spectral::load_spectra(sim.sensitivities);
  params.sensitivity_reference = sim.sensitivities;
  params.peak_quantum_efficiency = sim.peak_quantum_efficiency;
  params.full_well_e = sim.full_well_e;
  params.read_noise_e = sim.read_noise_e;
  params.dark_current_e_per_s = sim.dark_current_e_per_s;
  params.prnu_sigma = sim.prnu_sigma;
  params.serial = camera.serial.value_or(camera.id);
  params.gain_e_per_dn = sim.gain_e_per_dn;
  params.black_level_dn = sim.black_level_dn;
  params.adc_bits = optics.adc_bits;
  params.pixel_pitch_m = optics.pixel_pitch_um * 1e-6;
  params.f_number = optics.f_number;
  params.vignetting.exit_pupil_distance_m = optics.focal_length_mm * kMm;
  params.vignetting.k2 = -sim.vignetting_falloff;
  params.exposure_error.sigma_rel = sim.exposure_error_sigma;
  params.exposure_error.seed = std::hash<std::string>{}(params.serial);
  params.cfa = parse_cfa_layout(optics.cfa, "cameras." + camera.id + ".optics.cfa");
  try {
    params.validate();
  } catch (const Error& error) {
    throw Error({.file = rig_file, .field = "cameras." + camera.id + ".simulation"}, error.what());
  }
  return params;
}

VirtualRig make_virtual_rig(const firmware::RigConfig& config) {
  const std::string rig_file = config.source_file.string();
  VirtualRig rig;
  rig.config = config;
  rig.up = simulated_camera(config.camera(firmware::CameraRole::up), rig_file);
  rig.down = simulated_camera(config.camera(firmware::CameraRole::down), rig_file);
  rig.range = simulated_camera(config.camera(firmware::CameraRole::range), rig_file);
  rig.up_view = mirror_view_for(rig.up.config, config.mirror_up, true, rig_file);
  rig.down_view = mirror_view_for(rig.down.config, config.mirror_down, false, rig_file);

  // The at-range camera at the rig origin looking north (+y), tilted down by the at-range
  // scene's depression so that its targets and the horizon are in the frame: camera x
  // (right) = east, z (forward) = north pitched down by δ, y (down) = z × x.
  const double depression_rad = kAtRangeDepressionDeg * kRadiansPerDegree;
  rig.range_camera = camera_intrinsics(rig.range.config, rig_file);
  rig.range_camera.position_m = {0.0, 0.0, 0.0};
  rig.range_camera.orientation = Rotation::from_columns(
      {1.0, 0.0, 0.0}, {0.0, -std::sin(depression_rad), -std::cos(depression_rad)},
      {0.0, std::cos(depression_rad), -std::sin(depression_rad)}, "range camera");
  return rig;
}

}  // namespace rv::sim
