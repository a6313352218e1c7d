#pragma once
// Automatic location of the ColorChecker with OpenCV contrib's mcc detector
// (cv::mcc::CCheckerDetector, chart type MCC24; E. Marrero Fernández et al., "MCC: a
// Macbeth ColorChecker detector", OpenCV contrib 4.x). The detector works on 8-bit BGR, so
// it is given a tone-mapped view of the linear image: each band scaled so that the 99th
// percentile of the valid pixels maps to 0.9, sRGB-encoded (IEC 61966-2-1), 8 bits. Only the
// geometry comes from that view; every number is then sampled on the linear data.
//
// The mcc box is the patch grid's outline in an order of its own; the orientation is fixed
// here by trying the four cyclic orders of its corners and both mirrorings and keeping the
// one whose sampled luminances best correlate with the chart's reference luminances (the grey
// ramp and the saturated row make a wrong orientation obvious).
#include <optional>
#include <vector>

#include "rv/calib/checker_layout.hpp"
#include "rv/calib/patch_sampling.hpp"
#include "rv/image/radiance_image.hpp"

namespace rv::calib {

struct DetectionResult {
  ChartCorners corners;
  double orientation_correlation = 0.0;  // Pearson r of sampled vs reference luminance
  double detector_cost = 0.0;            // mcc's cost (lower is better)
};

// The tone-mapped 8-bit BGR view the detector sees (rows × cols, CV_8UC3), as bytes.
std::vector<unsigned char> tone_mapped_bgr8(const image::RadianceImage& image,
                                            const ColourPlanes& planes);

// Empty when mcc finds no chart. reference_luminance: the 24 reference Y values (any
// scale) for the orientation test.
std::optional<DetectionResult> detect_checker(const image::RadianceImage& image,
                                              const ColourPlanes& planes,
                                              const std::vector<double>& reference_luminance);

// Pearson r of the sampled patch luminance (the band sum of each sample's mean) against the
// reference luminance: near 1 for a chart in the right orientation, near 0 or negative for an
// image without one; −1 when either side does not vary.
double luminance_correlation(const std::vector<PatchSample>& samples,
                             const std::vector<double>& reference_luminance);

// Picks the corner order (4 rotations × 2 mirrorings of `box`) whose sampled luminance best
// correlates with the reference; exposed for tests and for sidecar corners given in an
// unknown order.
DetectionResult orient_corners(const image::RadianceImage& image, const ColourPlanes& planes,
                               const std::array<PixelPoint, 4>& box,
                               const std::vector<double>& reference_luminance);

}  // namespace rv::calib
