#pragma once
// The sky and ground hemispheres (each a sphere map from resample_hemisphere) merged into one
// sphere in the world frame (issue 8; docs/reference/unwarping.md, "Seam").
//
// Seam: each mirror sees past the horizon (to 12.7° below it for a 25 mm rim on a p = 20 mm
// paraboloid), so near the horizon both have the pixel. Above +δ the sky mirror's value is
// used, below −δ the ground mirror's, and in between a linear cross-fade in elevation,
//   w_sky = (e + δ) / (2 δ),  L = w_sky L_sky + (1 − w_sky) L_ground,
// with σ combined with the same weights (the two cameras' calibration errors are taken as
// correlated: an upper bound). A pixel that only one mirror has keeps that value whatever
// its elevation (e.g. where the other's mount hides it). A pixel with a saturated
// contributor of weight > 0 stays saturated. The overlap also measures how well the two
// calibrations agree: the mean relative difference (sky − ground)/mean per band over the
// pixels both have from the horizon up to overlap_report_deg, reported as a closure number.
// Only sky: the mirrors sit a few centimetres apart, so nearby ground below the horizon is
// seen with parallax (0.7° for ground 8 m away with 10 cm between the mirrors) and its
// texture would dominate the difference.
#include <string>
#include <vector>

#include "rv/image/radiance_image.hpp"

namespace rv::unwarp {

struct MergeOptions {
  double seam_half_width_deg = 2.0;  // δ
  double overlap_report_deg = 10.0;  // elevations used for the agreement statistic
};

struct SeamAgreement {
  std::string band;
  std::size_t pixels = 0;
  double mean_relative_difference = 0;  // (sky − ground) / ((sky + ground)/2), mean
  double rms_relative_difference = 0;
};

struct MergeSummary {
  std::size_t from_sky = 0, from_ground = 0, blended = 0, saturated = 0, unseen = 0;
  std::vector<SeamAgreement> agreement;
};

// rv::Error naming the maps when they are not sphere maps of the same grid and bands, or an
// option is out of range (0 < δ ≤ 15°, overlap ≥ 0).
image::RadianceImage merge_hemispheres(const image::RadianceImage& sky, const std::string& sky_name,
                                       const image::RadianceImage& ground,
                                       const std::string& ground_name, const MergeOptions& options,
                                       MergeSummary* summary = nullptr);

}  // namespace rv::unwarp
