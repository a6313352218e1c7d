#pragma once
// The radiance of one band over a user-marked pixel rectangle of a radiance image: the
// measurement that each side of an aerial-perspective feature pair contributes to the fit.
#include <cstddef>
#include <string_view>

#include <nlohmann/json.hpp>

#include "rv/image/radiance_image.hpp"

namespace rv::composite {

// Pixels [x0, x1) × [y0, y1), image pixel coordinates ((0, 0) top left).
struct PixelRect {
  std::size_t x0 = 0;
  std::size_t y0 = 0;
  std::size_t x1 = 0;
  std::size_t y1 = 0;

  bool operator==(const PixelRect&) const = default;
};

inline constexpr std::size_t kMinRegionPixels = 4;

struct RegionStatistics {
  std::size_t valid_pixels = 0;     // pixels neither invalid nor saturated, finite
  double mean = 0.0;                // band radiance, W m⁻² sr⁻¹ nm⁻¹
  double standard_deviation = 0.0;  // sample standard deviation (n − 1)
  // σ / √n: the standard error of the mean for independent pixels. Neighbouring pixels of a
  // demosaiced image are correlated, so this is a lower bound; the fit's reduced χ² tells.
  double standard_error = 0.0;
};

// Statistics of `band` over `rect`, skipping pixels that RadianceImage::is_valid rejects.
// rv::Error naming `region` when the rectangle is empty or leaves the image, when the band
// is unknown, or when fewer than kMinRegionPixels pixels are valid.
RegionStatistics region_statistics(const image::RadianceImage& image, std::string_view band,
                                   const PixelRect& rect, std::string_view region);

nlohmann::json to_json(const PixelRect& rect);

}  // namespace rv::composite
