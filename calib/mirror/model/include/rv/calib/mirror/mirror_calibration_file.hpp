#pragma once
// The mirror calibration file (docs/formats/mirror-calibration.md, schema "rv.calib.mirror",
// version 1) as a consumer reads it: the unified intrinsics with their σ, the image size and
// the fit's RMS. The model part of the mirror calibration (issue 23): unwarping and the bundle
// read it without linking the fit (Ceres, OpenCV calib3d), which writes it
// (mirror_calibration_json.hpp).
#include <filesystem>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "rv/calib/mirror/unified_model.hpp"

namespace rv::calib::mirror {

inline constexpr const char* kMirrorCalibrationSchema = "rv.calib.mirror";
inline constexpr int kMirrorCalibrationSchemaVersion = 1;

// One intrinsic as the file names it, the member it fills and its unit: the one table the
// writer and the reader share.
struct IntrinsicField {
  const char* name;
  double UnifiedIntrinsics::*member;
  const char* unit;
};
std::span<const IntrinsicField> intrinsic_fields();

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

}  // namespace rv::calib::mirror
