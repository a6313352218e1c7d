#pragma once
// Writing the mirror calibration file (docs/formats/mirror-calibration.md, schema
// "rv.calib.mirror", version 1; its reader is mirror_calibration_file.hpp) and the run report
// beside it: cost and RMS against iteration and time
// (rv_report convergence report: STEM.json, STEM.csv, STEM.png) and the per-view table.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "rv/calib/mirror/mirror_calibration.hpp"
#include "rv/calib/mirror/mirror_calibration_file.hpp"

namespace rv::calib::mirror {

// `inputs` (an object: images, pattern, square size …) is copied into the file.
nlohmann::json to_json(const MirrorCalibration& calibration, const nlohmann::json& inputs);

// Writes DIR/mirror-convergence.{json,csv,png} (RMS against iteration and run time) and
// DIR/mirror-views.csv (name, corners, rms_px, rotation, translation), each atomically,
// everything rendered before the first file is written. DIR must exist. Returns the paths.
std::vector<std::filesystem::path> write_mirror_report(const MirrorCalibration& calibration,
                                                       const std::filesystem::path& dir);

}  // namespace rv::calib::mirror
