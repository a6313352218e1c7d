#pragma once
// Patch sampling on the linear, calibrated image (never on the tone-mapped view used for
// detection). For each patch the pixels whose centres lie inside its central region
// (checker_layout.hpp) give, per band, the mean and the sample standard deviation, plus the
// counts of saturated and invalid pixels. A patch is left out of the fits when
//   - any pixel of the region is saturated (a saturated value is only a lower bound), or
//   - glare or a shadow edge: the coefficient of variation of the per-pixel band sum,
//     std/mean, exceeds glare_cv_threshold (a uniform patch only shows noise, a few % for
//     the black patch at a normal exposure; a shadow edge or a specular highlight makes
//     tens of %), or
//   - fewer than min_pixels valid pixels (chart too small in the frame), or
//   - clipped without a mask: pixels at the image's largest value in a band (the clip level
//     of a file written without a saturation mask) when that value recurs in two or more
//     patches, or twice in a patch of a noisy image (a float radiance image from a real or
//     simulated sensor repeats its maximum only where it clipped). A noise-free synthetic
//     image whose brightest patch is the maximum is not flagged.
// A near-black patch (mean ≤ 0) is not divided by: its variation is reported as infinite
// only when std > 0, and it is flagged rather than producing NaN.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rv/calib/checker_layout.hpp"
#include "rv/image/radiance_image.hpp"

namespace rv::calib {

struct SamplingOptions {
  double inner_fraction = 0.5;
  double glare_cv_threshold = 0.10;
  std::size_t min_pixels = 9;
};

struct PatchSample {
  std::size_t index = 0;
  PixelPoint centre_px{};
  std::array<double, 3> mean{};  // per band (R, G, B), the image's unit
  std::array<double, 3> std_dev{};
  double variation = 0.0;  // std/mean of the per-pixel band sum
  std::size_t pixels = 0;  // valid pixels used
  std::size_t saturated_pixels = 0;
  std::size_t invalid_pixels = 0;
  std::size_t clipped_pixels = 0;  // at the image's largest value in some band, not masked
  bool saturated = false;
  bool glare = false;
  bool too_few_pixels = false;
  bool clipped = false;
  bool usable() const noexcept { return !saturated && !glare && !too_few_pixels && !clipped; }
  std::string flags() const;  // "", or e.g. "saturated;glare"
};

// The image's three colour bands as plane indices: R, G, B (or r, g, b); or R, (G1 + G2)/2, B for
// the four-plane layout of `rview apply-calib`. rv::Error listing the bands otherwise.
struct ColourPlanes {
  std::size_t r = 0, g = 0, b = 0;
  std::optional<std::size_t> g2{};
};
ColourPlanes colour_planes(const image::RadianceImage& image);

std::vector<PatchSample> sample_patches(const image::RadianceImage& image,
                                        const ColourPlanes& planes, const ChartCorners& corners,
                                        const SamplingOptions& options = {});

}  // namespace rv::calib
