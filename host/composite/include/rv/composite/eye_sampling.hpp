#pragma once
// The eye's sampling (issue 11; the seed's procedure): the photograph is resampled, and the
// vehicle rendered, at twice the eye's Nyquist rate — 240 px/deg by default, for a foveal
// cut-off near 60 cycles/deg (Campbell & Green 1965, J. Physiol. 181, 576) — composited there,
// blurred slightly with a Gaussian and decimated by two (to 120 px/deg, the rate the eye
// itself samples at).
//
// The blur: a Gaussian of σ = 0.6 fine pixels followed by the 2 × 2 mean of decimation. The
// pair's MTF at the new Nyquist frequency (0.25 cycles per fine pixel) is
// exp(−2π²σ²f²) · cos(πf) = 0.64 × 0.71 = 0.45, and zero at the fine grid's Nyquist: enough
// to stop the aliasing of a sharp rendered edge into the coarse grid, little enough that a
// one-coarse-pixel feature keeps most of its contrast (σ = 1 would leave 0.21 at 0.25 cy/px).
#include <cstddef>

#include "rv/composite/at_range_view.hpp"
#include "rv/image/radiance_image.hpp"
#include "rv/render/pinhole_camera.hpp"

namespace rv::composite {

struct EyeGrid {
  std::size_t width = 0, height = 0;
  render::PinholeCamera::Intrinsics intrinsics{};
  double pixels_per_degree = 0;
  double scale_x = 1, scale_y = 1;  // eye-grid pixels per photograph pixel
};

// The photograph's field of view on a grid of `pixels_per_degree` (at the optical axis).
// rv::Error when that grid would exceed 16384 pixels a side or have none.
EyeGrid eye_grid(const AtRangeView& view, double pixels_per_degree);
// The photograph resampled onto the grid: area mean when the grid is coarser (each eye pixel
// the mean of the photograph's pixels it covers), bilinear when it is finer. Non-finite or
// invalid pixels count as 0 and mark the eye pixels they touch invalid.
image::RadianceImage resample_photo(const image::RadianceImage& photo, const EyeGrid& grid);
// Gaussian blur of σ fine pixels (σ = 0: none), then each 2 × 2 block's mean; the invalid
// mask is carried (a coarse pixel is invalid when any of its fine pixels is). Odd sizes lose
// the last row or column.
image::RadianceImage blur_and_decimate(const image::RadianceImage& fine, double sigma_px);

}  // namespace rv::composite
