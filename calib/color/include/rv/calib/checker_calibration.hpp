#pragma once
// The whole ColorChecker calibration of one calibrated radiance image (`rview calib
// checker`): locate the chart (mcc, or the given corners), sample the patches, predict them
// from spectra, fit the colour models (3×3 and root-polynomial by XYZ least squares, both by
// ΔE00, and the degree-2 polynomial as the exposure counter-example), fit OpenCV's ccm as a
// peer, estimate the illuminant at the chart. The result serialises as rv.calib.colour/1
// (docs/formats/colour-calibration.md).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/calib/ccm_peer.hpp"
#include "rv/calib/checker_detection.hpp"
#include "rv/calib/checker_prediction.hpp"
#include "rv/calib/colour_fit.hpp"
#include "rv/calib/illuminant_estimate.hpp"
#include "rv/calib/patch_sampling.hpp"
#include "rv/image/radiance_image.hpp"

namespace rv::calib {

struct CheckerOptions {
  std::optional<ChartCorners> corners{};  // given: no detection
  SamplingOptions sampling{};
  bool peer = true;          // fit OpenCV's ccm too
  bool delta_e_fits = true;  // the ΔE00-objective fits (slower: numeric derivatives)
  double condition_warning = 1000.0;
};

struct CheckerCalibration {
  ChartCorners corners;
  std::optional<DetectionResult> detection{};
  std::vector<PatchSample> samples;
  CheckerReference reference;
  std::vector<bool> used;
  std::vector<ColourFit> fits;  // [0] is the recommended model (3×3, XYZ least squares)
  std::optional<PeerFit> peer{};
  std::optional<IlluminantEstimate> illuminant{};
  std::vector<std::string> warnings;
};

// rv::Error when the image has no RGB bands, detection fails without corners (the message
// asks for --corners), or too few patches are usable.
CheckerCalibration calibrate_checker(const image::RadianceImage& image,
                                     const CheckerReference& reference,
                                     const CheckerOptions& options = {});

// Measured band values of every patch (the sample means).
std::vector<std::array<double, 3>> measured_values(const std::vector<PatchSample>& samples);

nlohmann::json to_json(const ColourFit& fit);
nlohmann::json to_json(const PeerFit& peer);
nlohmann::json to_json(const CheckerCalibration& calibration);  // without "inputs"

}  // namespace rv::calib
