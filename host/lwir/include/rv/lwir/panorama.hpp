#pragma once
// Stitching tripod LWIR frames into a sphere map (docs/reference/lwir-panorama.md):
//   1. every output pixel is supersampled s × s at equal-area points (uniform in azimuth and
//      in sin(elevation)), so a small frame pixel is not aliased by a large map pixel near
//      the poles nor a large one smeared;
//   2. each sample takes the bilinear value of every frame that sees it, weighted by a
//      feather that falls to 0 at the frame's edges (seams without steps);
//   3. the map value is the weighted mean, its uncertainty the frames' noise through the
//      weights plus, where frames overlap, their weighted disagreement (vignetting or
//      drift between passes shows up as uncertainty, not as a hidden seam);
//   4. what no frame saw above the horizon (the zenith a tripod cannot tilt to) is filled
//      from the clear-sky angular model L(θ) = L₀ (1 − (1 − ε_z)^{1/cos θ}) fitted to the
//      measured pixels (lwir/clear_sky_angular.hpp), marked `filled`.
#include <vector>

#include "rv/image/radiance_image.hpp"
#include "rv/lwir/clear_sky_angular.hpp"
#include "rv/lwir/lwir_frame.hpp"

namespace rv::lwir {

struct PanoramaOptions {
  std::size_t height = 180;        // map rows (width 2 × height)
  std::size_t supersampling = 2;   // s × s samples per map pixel, >= 1
  double feather_fraction = 0.15;  // of the frame's half-size over which weights ramp
  bool fill_zenith = true;
  image::BandInfo band{.name = "LWIR", .unit = "W m-2 sr-1", .centre_nm = std::nullopt};
};

struct PanoramaResult {
  image::RadianceImage map{};  // rv.sphere/1 sphere map
  std::size_t measured_pixels = 0, filled_pixels = 0, invalid_pixels = 0;
  std::optional<ClearSkyFit> clear_sky{};  // when the zenith was filled
  double max_overlap_disagreement = 0;     // largest weighted spread between frames, band unit
};

// rv::Error when there is no frame, a frame is unusable (FrameProjection), or the options
// are invalid; the zenith fill's own errors (too little sky) are reported as rv::Error too,
// unless fill_zenith is false.
PanoramaResult stitch_panorama(const std::vector<LwirFrame>& frames,
                               const PanoramaOptions& options);

}  // namespace rv::lwir
