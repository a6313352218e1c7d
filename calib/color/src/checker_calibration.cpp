#include "rv/calib/checker_calibration.hpp"

#include <algorithm>
#include <limits>

#include <spdlog/fmt/fmt.h>

#include "rv/core/error.hpp"

namespace rv::calib {
namespace {

// Mean ΔE00 above which a fit describes no chart: a ColorChecker under the right illuminant
// fits to 1–3 (docs/validation/colorchecker.md); 10 is a colour difference anyone sees.
constexpr double kNoChartDeltaE00 = 10.0;
constexpr std::size_t kFirstNeutral = 18;  // patches 19–24: white … black
// Below this many usable patches the models' leave-one-out has nothing to say and a 3×3 fit
// (nine parameters, three values per patch) is hardly determined.
constexpr std::size_t kMinUsablePatches = 6;

// The grey row darkens from white to black (reflectance 0.9, 0.59, 0.36, 0.19, 0.09, 0.03:
// each step at least 1.6×, which neither noise nor flare reverses); an image without a chart
// orders six regions so with probability 1/720.
void check_grey_row(const std::vector<PatchSample>& samples) {
  double previous = std::numeric_limits<double>::infinity();
  std::size_t previous_patch = 0;
  for (std::size_t p = kFirstNeutral; p < samples.size() && p < kCheckerPatches; ++p) {
    if (!samples[p].usable())
      continue;
    const double luminance = samples[p].mean[0] + samples[p].mean[1] + samples[p].mean[2];
    if (!(luminance < previous)) {
      throw Error(
          {.field = "chart",
           .expected = "a grey row (patches 19–24) that darkens from white to black",
           .got = fmt::format("patch {} at {:.4g}, not darker than patch {} at {:.4g}", p + 1,
                              luminance, previous_patch + 1, previous)},
          "the patches at the chart's position do not look like a ColorChecker: check that the "
          "corners outline its patches, top-left first at the brown patch 1 "
          "(docs/formats/colour-calibration.md)");
    }
    previous = luminance;
    previous_patch = p;
  }
}

}  // namespace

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
  std::vector<double> luminance;
  for (const auto& xyz : reference.xyz)
    luminance.push_back(xyz.Y);
  if (options.corners) {
    out.corners = *options.corners;
  } else {
    out.detection = detect_checker(image, planes, luminance);
    if (!out.detection) {
      throw Error({.field = "chart", .expected = "a ColorChecker the mcc detector can find"},
                  "no ColorChecker found in the image: give its four corners (the corners "
                  "option, a file of JSON {\"corners_px\": [[x,y] top-left, top-right, "
                  "bottom-right, bottom-left]}, docs/formats/colour-calibration.md)");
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
                  "no usable ColorChecker found in the image: give its four corners (the corners "
                  "option, a file of JSON {\"corners_px\": [[x,y] top-left, top-right, "
                  "bottom-right, bottom-left]}, docs/formats/colour-calibration.md)");
    }
  }
  if (options.corners) {
    // Given corners are trusted for position, not for holding a chart: the same luminance
    // test the detector's orientation uses (r of sampled vs reference luminance).
    // Over the usable patches only: a saturated or clipped one holds no measurement.
    std::vector<PatchSample> measured_patches;
    std::vector<double> measured_reference;
    for (const auto& s : out.samples) {
      if (s.usable()) {
        measured_patches.push_back(s);
        measured_reference.push_back(luminance.at(s.index));
      }
    }
    const double r = measured_patches.size() >= 6
                         ? luminance_correlation(measured_patches, measured_reference)
                         : 1.0;
    if (r < 0.5) {
      throw Error(
          {.field = "corners",
           .expected = "corners around a ColorChecker (sampled vs reference luminance r > 0.9)",
           .got = fmt::format("r = {:.3f}", r)},
          "the patches at the given corners do not look like a ColorChecker: check that the "
          "corners outline its patches, top-left first at the brown patch 1 "
          "(docs/formats/colour-calibration.md)");
    }
    if (r < 0.9) {
      out.warnings.push_back(
          fmt::format("chart at the given corners uncertain: sampled vs reference luminance "
                      "correlate at r = {:.3f}",
                      r));
    }
  }
  check_grey_row(out.samples);
  for (const auto& s : out.samples) {
    out.used.push_back(s.usable());
    if (s.usable()) {
      ++usable;
    } else {
      out.warnings.push_back(fmt::format("patch {} ({}) left out: {}", s.index + 1,
                                         reference.names.at(s.index), s.flags()));
    }
  }
  if (usable < kMinUsablePatches) {
    std::string flags;
    for (const auto& smp : out.samples)
      if (!smp.usable())
        flags += fmt::format("{}{} {}", flags.empty() ? "" : ", ", smp.index + 1, smp.flags());
    throw Error(
        {.field = "chart",
         .expected = fmt::format("at least {} usable ColorChecker patches", kMinUsablePatches),
         .got = fmt::format("{} ({})", usable, flags)},
        "too few usable patches to calibrate against a ColorChecker: re-expose (saturated, "
        "clipped), "
        "shade the chart evenly (glare) or bring it closer (too-few-pixels)");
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
  double best = std::numeric_limits<double>::infinity();
  for (const auto& f : out.fits)
    best = std::min(best, f.train_00.mean);
  if (!(best <= kNoChartDeltaE00)) {
    throw Error(
        {.field = "chart",
         .expected =
             fmt::format("a fit a ColorChecker gives (mean ΔE00 below {:g})", kNoChartDeltaE00),
         .got = fmt::format("mean ΔE00 {:.1f} at best over {} patches", best, usable)},
        "no colour model describes the patches: not a ColorChecker at the chart's position, a "
        "wrong --illuminant or --reflectances, or an image that is not linear radiance");
  }
  if (usable < kCheckerPatches * 2 / 3) {
    out.warnings.push_back(
        fmt::format("only {} of 24 patches usable: the fit rests on a part of the gamut (see the "
                    "patches left out)",
                    usable));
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
