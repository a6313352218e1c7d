#pragma once
// The numbers a perception study reads off a composite (composite_job.cpp): the vehicle's
// angular size (its coverage's bounding box and equivalent area) and its contrast with the
// background around it, per band, on the final grid, without the added noise.
#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/image/radiance_image.hpp"

namespace rv::composite {

// The pixels the contrast averages, on the final grid: the vehicle's (coverage ≥ 0.5) and the
// background's (coverage < 0.01 within the vehicle's box grown by its own size on each side).
// Empty (`defined` false) when no pixel is half covered.
struct ContrastRegions {
  bool defined = false;
  std::size_t x_lo = 0, y_lo = 0, x_hi = 0, y_hi = 0;  // the vehicle's box, [lo, hi)
  std::vector<std::size_t> vehicle{}, background{};    // pixel indices, row-major
};
ContrastRegions contrast_regions(const std::vector<float>& coverage, std::size_t width,
                                 std::size_t height);

// Contrast C = (L_vehicle − L_background) / L_background (Weber), the means over the regions
// above.
nlohmann::json composite_metrics(const image::RadianceImage& image,
                                 const std::vector<float>& coverage, double px_per_deg,
                                 double range_m);

}  // namespace rv::composite
