#include "rv/composite/region_statistics.hpp"

#include <cmath>
#include <string>

#include "rv/core/error.hpp"

namespace rv::composite {
namespace {

std::string describe(const PixelRect& r) {
  return "[" + std::to_string(r.x0) + ", " + std::to_string(r.y0) + ", " + std::to_string(r.x1) +
         ", " + std::to_string(r.y1) + ")";
}

}  // namespace

RegionStatistics region_statistics(const image::RadianceImage& image, std::string_view band,
                                   const PixelRect& rect, std::string_view region) {
  const std::string field = "region '" + std::string(region) + "'";
  image.check_layout();  // planes and masks width × height long before indexing them
  if (rect.x0 >= rect.x1 || rect.y0 >= rect.y1 || rect.x1 > image.width() ||
      rect.y1 > image.height()) {
    throw Error({.field = field,
                 .expected = "a non-empty rectangle [x0, y0, x1, y1) inside the " +
                             std::to_string(image.width()) + " × " +
                             std::to_string(image.height()) + " image",
                 .got = describe(rect)},
                "the region does not lie inside the image");
  }
  const std::size_t band_index = image.band_index(band);
  const auto& plane = image.plane(band_index);
  // Two passes (mean, then squared deviations) rather than Σx² − n x̄², which cancels
  // catastrophically for a nearly uniform region.
  std::size_t count = 0;
  double sum = 0.0;
  for (std::size_t y = rect.y0; y < rect.y1; ++y) {
    for (std::size_t x = rect.x0; x < rect.x1; ++x) {
      const std::size_t pixel = image.index(x, y);
      if (!image.is_valid(pixel, band_index))
        continue;
      sum += static_cast<double>(plane[pixel]);
      ++count;
    }
  }
  if (count < kMinRegionPixels) {
    throw Error({.field = field,
                 .expected = "at least " + std::to_string(kMinRegionPixels) +
                             " valid pixels in band " + std::string(band),
                 .got = std::to_string(count) + " in " + describe(rect)},
                "too few valid pixels in the region");
  }
  RegionStatistics stats;
  stats.valid_pixels = count;
  stats.mean = sum / static_cast<double>(count);
  double squares = 0.0;
  for (std::size_t y = rect.y0; y < rect.y1; ++y) {
    for (std::size_t x = rect.x0; x < rect.x1; ++x) {
      const std::size_t pixel = image.index(x, y);
      if (!image.is_valid(pixel, band_index))
        continue;
      const double d = static_cast<double>(plane[pixel]) - stats.mean;
      squares += d * d;
    }
  }
  stats.standard_deviation = std::sqrt(squares / static_cast<double>(count - 1));
  stats.standard_error = stats.standard_deviation / std::sqrt(static_cast<double>(count));
  if (!std::isfinite(stats.mean) || !std::isfinite(stats.standard_deviation)) {
    throw Error({.field = field, .expected = "finite radiances", .got = describe(rect)},
                "the region's statistics overflowed");
  }
  return stats;
}

nlohmann::json to_json(const PixelRect& rect) {
  return {{"x0", rect.x0}, {"y0", rect.y0}, {"x1", rect.x1}, {"y1", rect.y1}};
}

}  // namespace rv::composite
