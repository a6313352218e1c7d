#pragma once
// The numbers a perception study reads off a composite (composite_job.cpp): the vehicle's
// angular size (its coverage's bounding box and equivalent area) and its contrast with the
// background around it, per band, on the final grid, without the added noise.
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/image/radiance_image.hpp"

namespace rv::composite {

// Contrast C = (L_vehicle − L_background) / L_background (Weber), L_vehicle the mean over
// pixels at least half covered, L_background the mean over the uncovered (< 1 %) pixels of
// the vehicle's box grown by its own size on each side.
nlohmann::json composite_metrics(const image::RadianceImage& image, const std::vector<float>& coverage,
                                 double px_per_deg, double range_m);

}  // namespace rv::composite
