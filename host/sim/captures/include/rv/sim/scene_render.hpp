#pragma once
// Rendering the virtual rig's views into electron rates: for every pixel, n × n stratified
// rays are traced through the optics into the world, the world's radiance components are
// weighted, and the pixel's own CFA channel converts them to photo-electrons per second
// (before vignetting, PRNU and noise, which the sensor adds).
//
// The pixel value is the exact expectation of the radiance over the pixel's area estimated by
// stratified sampling; the spectral integrals inside each conversion are exact (rv_spectral).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rv/sim/at_range_scene.hpp"
#include "rv/sim/chessboard_scene.hpp"
#include "rv/sim/mirror_view.hpp"
#include "rv/sim/perspective_camera.hpp"
#include "rv/sim/sensor_params.hpp"
#include "rv/sim/world.hpp"

namespace rv::sim {

struct RenderStats {
  std::size_t rays = 0;
  std::size_t rays_to_world = 0;     // reflected into the sky or onto the ground
  std::size_t rays_outside_rim = 0;  // the pixel sees past the mirror (the black mount plate)
  std::size_t rays_on_camera = 0;    // the blind spot: the camera sees itself (black body)
  std::size_t rays_on_mount = 0;
  std::size_t rays_missed_mirror = 0;
  double seconds = 0.0;
};

struct ElectronRateImage {
  std::size_t width = 0;
  std::size_t height = 0;
  std::vector<float> rate_e_per_s;  // row-major; each pixel in its own CFA channel
  RenderStats stats;
};

struct RenderOptions {
  std::size_t samples_per_axis = 2;
  std::uint64_t seed = 1;
  unsigned threads = 2;
  // Aluminium's reflectance depends on the angle of incidence; the conversion is tabulated at
  // this many angles in [0°, 90°] and interpolated linearly per ray.
  std::size_t incidence_table_size = 19;
};

// The sky or ground mirror view. The mirror's spectral reflectance (Rakić aluminium, at the
// ray's incidence angle) is part of each ray's conversion.
ElectronRateImage render_mirror_view(const MirrorView& view, const World& world,
                                     const SensorParams& sensor, const RenderOptions& options);
// The same for the calibration chessboard seen through the mirror.
ElectronRateImage render_mirror_view(const MirrorView& view, const ChessboardScene& scene,
                                     const SensorParams& sensor, const RenderOptions& options);

// A plain perspective view of the world (the at-range camera).
ElectronRateImage render_camera_view(const PerspectiveCamera& camera, const World& world,
                                     const SensorParams& sensor, const RenderOptions& options);
// The at-range camera's scene: terrain through the atmosphere, with its targets.
ElectronRateImage render_camera_view(const PerspectiveCamera& camera, const AtRangeScene& scene,
                                     const SensorParams& sensor, const RenderOptions& options);

// A uniform source filling the field (the integrating sphere's port): every pixel's rate is
// the conversion of `radiance` through the lens, the same for all pixels of a channel.
ElectronRateImage render_uniform_source(const spectral::Spectrum& radiance,
                                        const SensorParams& sensor, std::size_t width,
                                        std::size_t height);

}  // namespace rv::sim
