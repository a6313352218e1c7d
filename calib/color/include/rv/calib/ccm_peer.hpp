#pragma once
// Peer comparison: OpenCV contrib's colour-correction model (cv::ccm::ColorCorrectionModel,
// opencv2/mcc/ccm.hpp, OpenCV 4.6) fitted on the same usable patches as our fits.
//
// Set-up: 3×3 CCM, no linearisation (our inputs are linear band radiance), CIEDE2000
// distance, least-squares initial guess, target colour space sRGB; the inputs are divided by
// one common scale so that the brightest usable value is 0.9 (OpenCV masks inputs outside
// its saturation thresholds [0, 0.98]). OpenCV's reference colours must name a CIE white: the
// patches' Lab relative to the chart's illuminant white W are handed over labelled
// "Lab D65 2°". OpenCV turns them into XYZ with its D65 white W65 (component-wise
// XYZ' = XYZ · W65/W) and into linear sRGB; its output, linear sRGB, goes back to XYZ with
// the sRGB matrix (IEC 61966-2-1) and then XYZ = XYZ' · W/W65, so both tables compare the
// same quantity (Lab relative to W). The residual difference between OpenCV's D65
// (x, y) = (0.31271, 0.32902) and the sRGB white (0.3127, 0.3290) is below 1e-4 in XYZ.
#include <array>
#include <string>
#include <vector>

#include "rv/calib/colour_fit.hpp"
#include "rv/color/color_spaces.hpp"

namespace rv::calib {

struct PeerFit {
  std::string name = "opencv-ccm-3x3-ciede2000";
  std::vector<PatchFitError> patches{};  // ΔE*ab and ΔE00 for every patch (training)
  ErrorSummary train_ab{}, train_00{}, loo_ab{}, loo_00{};
  double opencv_loss = 0.0;                    // OpenCV's own loss (mean ΔE00 in its frame)
  std::array<std::array<double, 3>, 3> ccm{};  // OpenCV's matrix (row = input channel)
};

// rv::Error when fewer than 3 usable patches or OpenCV fails (its message is kept).
PeerFit fit_opencv_ccm(const std::vector<std::array<double, 3>>& measured,
                       const std::vector<color::XYZ>& reference, const color::XYZ& white,
                       const std::vector<bool>& used, bool leave_one_out = true);

}  // namespace rv::calib
