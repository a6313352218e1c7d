#include "rv/calib/checker_calibration.hpp"

#include <algorithm>

#include <spdlog/fmt/fmt.h>

#include "rv/core/error.hpp"

namespace rv::calib {

std::vector<std::array<double, 3>> measured_values(const std::vector<PatchSample>& samples) {
  std::vector<std::array<double, 3>> out;
  for (const auto& s : samples)
    out.push_back(s.mean);
  return out;
}

CheckerCalibration calibrate_checker(const image::RadianceImage& image,
                                     const CheckerReference& reference,
                                     const CheckerOptions& options) {
  const ColourPlanes planes = colour_planes(image);
  CheckerCalibration out{.corners = {},
                         .detection = std::nullopt,
                         .samples = {},
                         .reference = reference,
                         .used = {},
                         .fits = {},
                         .peer = std::nullopt,
                         .illuminant = std::nullopt,
                         .warnings = {}};
  if (options.corners) {
    out.corners = *options.corners;
  } else {
    std::vector<double> luminance;
    for (const auto& xyz : reference.xyz)
      luminance.push_back(xyz.Y);
    out.detection = detect_checker(image, planes, luminance);
    if (!out.detection) {
      throw Error({.field = "chart", .expected = "a ColorChecker the mcc detector can find"},
                  "no ColorChecker found in the image: give its four corners with --corners "
                  "FILE (JSON {\"corners_px\": [[x,y] top-left, top-right, bottom-right, "
                  "bottom-left]}, docs/formats/colour-calibration.md)");
    }
    out.corners = out.detection->corners;
    if (out.detection->orientation_correlation < 0.9) {
      out.warnings.push_back(fmt::format(
          "chart orientation uncertain: sampled vs reference luminance correlate at r = {:.3f}",
          out.detection->orientation_correlation));
    }
  }
  out.samples = sample_patches(image, planes, out.corners, options.sampling);
  std::size_t usable = 0;
  if (out.detection) {
    // A detection that leaves most patches unusable or matches the reference luminances
    // poorly is a false positive (e.g. a few-pixel chart): ask for corners instead of fitting.
    const auto good = static_cast<std::size_t>(std::count_if(
        out.samples.begin(), out.samples.end(), [](const PatchSample& s) { return s.usable(); }));
    if (good < kCheckerPatches / 2 || out.detection->orientation_correlation < 0.5) {
      throw Error({.field = "chart",
                   .expected = "a ColorChecker the mcc detector can find",
                   .got = fmt::format("a detection with {} usable patches, r = {:.2f}", good,
                                      out.detection->orientation_correlation)},
                  "no usable ColorChecker found in the image: give its four corners with "
                  "--corners FILE (JSON {\"corners_px\": [[x,y] top-left, top-right, "
                  "bottom-right, bottom-left]}, docs/formats/colour-calibration.md)");
    }
  }
  for (const auto& s : out.samples) {
    out.used.push_back(s.usable());
    if (s.usable()) {
      ++usable;
    } else {
      out.warnings.push_back(fmt::format("patch {} ({}) left out: {}", s.index + 1,
                                         reference.names.at(s.index), s.flags()));
    }
  }
  const auto measured = measured_values(out.samples);
  const auto fit = [&](ColourModelKind kind, FitObjective objective) {
    out.fits.push_back(fit_colour_model(
        measured, reference.xyz, reference.white, out.used,
        {.kind = kind, .objective = objective, .condition_warning = options.condition_warning}));
  };
  fit(ColourModelKind::linear3x3, FitObjective::xyz_least_squares);
  fit(ColourModelKind::root_polynomial2, FitObjective::xyz_least_squares);
  if (options.delta_e_fits) {
    fit(ColourModelKind::linear3x3, FitObjective::ciede2000);
    fit(ColourModelKind::root_polynomial2, FitObjective::ciede2000);
  }
  if (usable >= 2 * term_count(ColourModelKind::polynomial2)) {
    fit(ColourModelKind::polynomial2, FitObjective::xyz_least_squares);
  }
  if (options.peer) {
    out.peer = fit_opencv_ccm(measured, reference.xyz, reference.white, out.used);
  }
  try {
    out.illuminant = estimate_illuminant(out.samples, reference);
  } catch (const Error& e) {
    out.warnings.push_back(std::string("no illuminant estimate: ") + e.description());
  }
  return out;
}

}  // namespace rv::calib
