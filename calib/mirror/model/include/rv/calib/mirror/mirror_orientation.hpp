#pragma once
// How a mirror camera sits in the world: the proper rotation R from the world frame (ENU:
// x east, y north, z up) to the camera frame (x right, y down the image, z forward), and the
// handedness flip of the mirror. A world direction d (ENU, towards what is seen) is in the
// unified model's frame (unified_model.hpp)
//   d_unified = S R d,   S = diag(1, 1, −1),
// the same S as unified_fit.hpp: the mirror reverses handedness and the unified model's axis
// points from the mirror towards the camera. The pixel that sees d is project(S R d); the
// world direction a pixel sees is Rᵀ S lift(pixel).
//
// Nominal orientation (the rig file's assemblies, docs/formats/rig-config.md): the sky
// ("up") camera looks down into the upward mirror with image right = east and image down =
// south, so R rows are (east, south, down); the ground ("down") camera looks up into the
// downward mirror with image right = east and image down = north, R = identity. The sun
// track (`rview calib orient`) measures the true R (heading and level of the rig).
//
// File: docs/formats/mirror-orientation.md, schema "rv.calib.orient", version 1.
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "rv/calib/mirror/unified_model.hpp"

namespace rv::calib::mirror {

inline constexpr const char* kMirrorOrientationSchema = "rv.calib.orient";
inline constexpr int kMirrorOrientationSchemaVersion = 1;

enum class MirrorRole { up, down };
const char* to_string(MirrorRole role);
// "up" / "sky" or "down" / "ground"; rv::Error naming `field` otherwise.
MirrorRole parse_mirror_role(const std::string& text, const std::string& field);

using Matrix3 = std::array<std::array<double, 3>, 3>;  // row-major, m[row][column]

struct MirrorOrientation {
  MirrorRole role = MirrorRole::up;
  Matrix3 world_to_camera{};  // R, proper rotation (det +1)
  // 1σ of the rotation as small angles about the world's east, north and up axes (rad);
  // zero when the orientation is nominal (not measured).
  std::array<double, 3> sigma_rad{};
  std::string source = "nominal";  // "nominal (rig file)" or the file/fit it came from
};

// The rig file's nominal assembly for a role (see above).
MirrorOrientation nominal_orientation(MirrorRole role);

// d_unified = S R d and its inverse (both for unit or non-unit vectors; lengths kept).
Direction3 world_to_unified(const MirrorOrientation& orientation, const Direction3& world);
Direction3 unified_to_world(const MirrorOrientation& orientation, const Direction3& unified);

// rv::Error naming `name` and the field when R is not a finite proper rotation to 1e-9
// (‖RᵀR − I‖ and |det R − 1|) or a σ is negative or not finite.
void validate(const MirrorOrientation& orientation, const std::string& name);

// Reading and writing the orientation file. to_json writes schema, version, role,
// world_to_camera (3 × 3 rows), sigma_rad and source, and copies `extra` (an object: the
// fit's inputs and results) under "fit". Strict reading: rv::Error naming the file and the
// field for a wrong schema or version, a missing or non-finite value, or an invalid R.
nlohmann::json to_json(const MirrorOrientation& orientation, const nlohmann::json& extra);
MirrorOrientation mirror_orientation_from_json(const nlohmann::json& json, const std::string& name);
MirrorOrientation read_mirror_orientation(const std::filesystem::path& file);

// The orientation a consumer unwarps with: `file`'s, checked to be for `role` when a role is
// given, else the nominal one of `role`. rv::Error naming the file for the other mirror's
// orientation, and naming the field "orientation" when neither is given.
MirrorOrientation orientation_or_nominal(const std::optional<std::filesystem::path>& file,
                                         std::optional<MirrorRole> role);

}  // namespace rv::calib::mirror
