#pragma once
// Mirror assemblies shared by the optics tests: the geometry of rigs/sim.toml
// (p = 20 mm, rim 25 mm, camera 700 mm from the apex) on a small sensor so that every test
// case stays fast under sanitizers.
#include <cstddef>

#include "rv/sim/mirror_view.hpp"

namespace rv::sim::test {

inline constexpr double kFocalParameterM = 0.020;
inline constexpr double kRimRadiusM = 0.025;
inline constexpr double kCameraDistanceM = 0.700;
inline constexpr double kPixelPitchM = 7.8e-6;  // Nikon D100

inline MirrorAssemblySpec sim_rig_spec(double occluder_radius_m, bool facing_up = true,
                                       std::size_t width_px = 600, std::size_t height_px = 400) {
  MirrorAssemblySpec spec;
  spec.camera.pixel_pitch_m = kPixelPitchM;
  spec.camera.width_px = width_px;
  spec.camera.height_px = height_px;
  spec.focal_parameter_m = kFocalParameterM;
  spec.rim_radius_m = kRimRadiusM;
  spec.camera_distance_m = kCameraDistanceM;
  spec.camera.focal_length_m = focal_length_to_fit_rim_m(
      kRimRadiusM, kFocalParameterM, kCameraDistanceM, kPixelPitchM, width_px, height_px, 0.95);
  spec.facing_up = facing_up;
  spec.occluder_radius_m = occluder_radius_m;
  spec.occluder_front_m = 0.0;
  spec.occluder_back_m = 0.15;
  return spec;
}

inline MirrorView sim_rig_view(double occluder_radius_m, bool facing_up = true) {
  return make_mirror_view(sim_rig_spec(occluder_radius_m, facing_up));
}

// Bisection on the sensor along the ray from `from` towards `to` for the first position whose
// status differs from the status at `from`; returns the fraction along the segment.
template <typename Predicate>
double bisect_fraction(Predicate&& same_as_start, int iterations = 60) {
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < iterations; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (same_as_start(mid)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace rv::sim::test
