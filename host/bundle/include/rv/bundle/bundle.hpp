#pragma once
// The calibrated hemisphere bundle of one capture (issue 9; DESIGN.md "Formats"; file layout
// docs/formats/bundle.md): decode → radiometric → unwarp both mirrors → merge → sun and
// blind-spot fill → closure → BUNDLE/bundle.json, sky.exr and, when the at-range camera has
// a calibration, at-range.exr with at-range-camera.json. Only the stages the capture needs
// run; bundle.json lists each stage, whether it ran, and why.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rv/image/radiance_image.hpp"

#include <nlohmann/json.hpp>

#include "rv/bundle/bundle_reader.hpp"
#include "rv/bundle/calibration_set.hpp"
#include "rv/bundle/capture_context.hpp"

namespace rv::bundle {

struct BundleOptions {
  std::size_t height = 1024;  // sphere rows
  int supersample = 2;
  double blind_spot_deg = 5.0;
  double seam_half_width_deg = 2.0;
  std::filesystem::path map_cache;  // empty: no cache
  // The capture's time when the session's is known to be wrong (e.g. a replayed
  // simulation); ISO 8601 with offset. The bundle records the override and the session's.
  std::optional<std::string> time_override;
  std::optional<double> turbidity_500nm;  // a sun photometer's aerosol optical depth
  unsigned threads = 2;
};

struct BundleStage {
  std::string stage;
  bool ran = false;
  std::string detail;  // what it did, or why it was left out
  double seconds = 0;
};

struct BundleResult {
  std::filesystem::path dir;
  nlohmann::json bundle;  // bundle.json as written
  std::vector<BundleStage> stages;
};

// Builds the bundle in a temporary folder beside `out_dir` and renames it into place, so the
// bundle is either complete or absent. rv::Error naming the file or field for a missing
// image or calibration, a capture without a position (no GNSS fix: a bundle needs the sun),
// or an `out_dir` that exists already.
BundleResult build_bundle(const CaptureContext& capture, const CalibrationSet& calibrations,
                          const std::filesystem::path& rig_file,
                          const std::filesystem::path& out_dir, const BundleOptions& options);

}  // namespace rv::bundle
