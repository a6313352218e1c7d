#pragma once
// The mirror calibration file (docs/formats/mirror-calibration.md, schema "rv.calib.mirror",
// version 1) and the run report beside it: cost and RMS against iteration and time
// (rv_report convergence report: STEM.json, STEM.csv, STEM.png) and the per-view table.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "rv/calib/mirror/mirror_calibration.hpp"

namespace rv::calib::mirror {

inline constexpr const char* kMirrorCalibrationSchema = "rv.calib.mirror";
inline constexpr int kMirrorCalibrationSchemaVersion = 1;

// `inputs` (an object: images, pattern, square size …) is copied into the file.
nlohmann::json to_json(const MirrorCalibration& calibration, const nlohmann::json& inputs);

struct MirrorCalibrationFile {
  UnifiedIntrinsics intrinsics;
  UnifiedIntrinsics sigma;
  int width_px = 0, height_px = 0;
  double rms_px = 0;
};

// Strict reading: rv::Error naming the file and the field for a wrong schema or version, a
// missing field, a value that is not a finite number, or intrinsics that fail validate().
MirrorCalibrationFile read_mirror_calibration(const std::filesystem::path& file);
MirrorCalibrationFile mirror_calibration_from_json(const nlohmann::json& json,
                                                   const std::string& file_name);

// Writes DIR/mirror-convergence.{json,csv,png} (RMS against iteration and run time) and
// DIR/mirror-views.csv (name, corners, rms_px, rotation, translation), each atomically,
// everything rendered before the first file is written. DIR must exist. Returns the paths.
std::vector<std::filesystem::path> write_mirror_report(const MirrorCalibration& calibration,
                                                       const std::filesystem::path& dir);

}  // namespace rv::calib::mirror
