// The mirror calibration file's reader (docs/formats/mirror-calibration.md): the model part,
// without the fit that writes it (issue 23).
#include "rv/calib/mirror/mirror_calibration_file.hpp"

#include "rv/core/error.hpp"
#include "rv/core/json_reader.hpp"

namespace rv::calib::mirror {
namespace {

constexpr IntrinsicField kFields[] = {
    {"xi", &UnifiedIntrinsics::xi, "1"},
    {"gamma1_px", &UnifiedIntrinsics::gamma1_px, "px"},
    {"gamma2_px", &UnifiedIntrinsics::gamma2_px, "px"},
    {"u0_px", &UnifiedIntrinsics::u0_px, "px"},
    {"v0_px", &UnifiedIntrinsics::v0_px, "px"},
    {"skew", &UnifiedIntrinsics::skew, "px"},
    {"k1", &UnifiedIntrinsics::k1, "1"},
    {"k2", &UnifiedIntrinsics::k2, "1"},
    {"p1", &UnifiedIntrinsics::p1, "1"},
    {"p2", &UnifiedIntrinsics::p2, "1"},
};

MirrorCalibrationFile mirror_calibration_from(const JsonReader& j) {
  j.expect_schema("schema", kMirrorCalibrationSchema);
  if (!j.contains("schema_version") ||
      j.json()["schema_version"] != kMirrorCalibrationSchemaVersion)
    j.fail("schema_version", "unsupported mirror calibration version",
           std::to_string(kMirrorCalibrationSchemaVersion),
           j.contains("schema_version") ? json_for_message(j.json()["schema_version"]) : "missing");
  MirrorCalibrationFile out;
  const JsonReader in = j.object("intrinsics");
  for (const IntrinsicField& f : kFields) {
    const JsonReader field = in.object(f.name);
    out.intrinsics.*f.member = field.number("value");
    out.sigma.*f.member = field.number("sigma");
  }
  const JsonReader image = j.object("image");
  out.width_px = static_cast<int>(image.integer("width_px", 1, 1 << 20));
  out.height_px = static_cast<int>(image.integer("height_px", 1, 1 << 20));
  out.rms_px = j.number("rms_px");
  try {
    validate(out.intrinsics);
  } catch (const Error& e) {
    in.bad(e.context().field, e.context().expected, e.context().got);
  }
  return out;
}

}  // namespace

std::span<const IntrinsicField> intrinsic_fields() {
  return kFields;
}

MirrorCalibrationFile mirror_calibration_from_json(const nlohmann::json& json,
                                                   const std::string& file) {
  return mirror_calibration_from(JsonReader::view(json, file, "mirror calibration"));
}

MirrorCalibrationFile read_mirror_calibration(const std::filesystem::path& file) {
  return mirror_calibration_from(JsonReader::parse_file(file, "mirror calibration"));
}

}  // namespace rv::calib::mirror
