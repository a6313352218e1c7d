#pragma once
// Test helper: a Hoffman-sphere series from the virtual rig's sensor simulator, in memory,
// with the truth the tests compare the fit against (the fit itself never sees it).
#include <array>
#include <cstdint>
#include <vector>

#include "rv/calib/sphere_blocks.hpp"
#include "rv/sim/sensor_params.hpp"
#include "rv/spectral/spectrum.hpp"

namespace rv::test {

struct SphereSimSetup {
  int width = 96, height = 64;
  std::uint64_t seed = 1;
  // Green signal at the longest exposure of the dimmest setting, as a fraction of the span;
  // each further setting is `level_step` times brighter.
  double first_level_fraction = 0.7;
  double level_step = 4.0;
  int settings = 3;
  std::vector<double> exposures_s{1.0 / 1000, 1.0 / 250, 1.0 / 60, 1.0 / 15, 1.0 / 4};
  int frames_per_step = 2;
  bool dark_frames = true;
  int hot_pixels = 0;
  double hot_pixel_dn_per_s = 0.0;
};

struct SphereSim {
  sim::SensorParams params;
  std::vector<calib::SphereFrame> frames;
  std::vector<spectral::Spectrum> certificate;  // spectral radiance per setting (the lab's)
  std::vector<std::array<double, 3>> band_radiance;
  std::array<double, 3> responsivity_true{};  // DN/s per band radiance, on axis, true time
  std::vector<double> exposures_s;            // ascending
  std::vector<double> actual_over_nominal;    // per exposure (truth)
};

// Default test sensor: strong vignetting with a decentred axis (cos⁴ of a short exit pupil
// times 1 − 0.08 ρ² + 0.01 ρ⁴, centre offset (3, −2) px), 0.5 % shutter errors, PRNU 0.8 %.
sim::SensorParams test_sensor(std::uint64_t seed);

SphereSim simulate_sphere_series(const SphereSimSetup& setup, sim::SensorParams params);

// The truth in the fit's gauge: responsivity × (actual/nominal of the gauge speed).
double gauge_ratio(const SphereSim& sim, double gauge_exposure_s);

}  // namespace rv::test
