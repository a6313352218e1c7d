#pragma once
// The virtual rig built from a rig file: for each camera its sensor truth and its optics
// (the two mirror assemblies and the at-range telephoto), placed in the rig frame (ENU,
// metres, origin at the rig's reference point rig_height_m above the ground).
#include <cstddef>

#include "rv/firmware/rig_config.hpp"
#include "rv/sim/mirror_view.hpp"
#include "rv/sim/perspective_camera.hpp"
#include "rv/sim/sensor_params.hpp"

namespace rv::sim {

struct SimulatedCamera {
  firmware::CameraConfig config;  // the rig file's camera (with optics and simulation tables)
  SensorParams sensor;            // the truth simulated for it
  std::size_t samples_per_axis = 2;
};

struct VirtualRig {
  firmware::RigConfig config;
  SimulatedCamera up;
  SimulatedCamera down;
  SimulatedCamera range;
  MirrorView up_view;              // the sky mirror seen by the up camera
  MirrorView down_view;            // the ground mirror seen by the down camera
  PerspectiveCamera range_camera;  // at the rig origin, looking north, 0.8° down
  double rig_height_m = 1.5;
};

// Vertical offset of each mirror apex from the rig origin: the two assemblies sit one above
// the other, back to back.
inline constexpr double kMirrorApexOffset_m = 0.05;

// rv::Error naming the rig file and the camera when a camera lacks its
// [cameras.NAME.optics] or [cameras.NAME.simulation] table.
VirtualRig make_virtual_rig(const firmware::RigConfig& config);

SensorParams sensor_params_for(const firmware::CameraConfig& camera, const std::string& rig_file);

}  // namespace rv::sim
