#pragma once
// The scene file of `rview render` (issue 10; key-by-key reference in docs/formats/scene-file.md):
// a TOML file naming the bundle that lights the scene, the vehicle (a mesh file or the
// built-in tank, its placement, coatings, camouflage map and temperatures), the observer's
// camera, the bands and the render settings. Paths are relative to the scene file. Every
// unknown key is an error; every bad value names the file, line and key.
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rv/core/vec3.hpp"
#include "rv/render/composite_spec.hpp"
#include "rv/render/integrator.hpp"
#include "rv/render/pinhole_camera.hpp"

namespace rv::render {

struct CamouflageSpec {
  std::vector<std::string> materials{};  // mesh materials the map paints
  std::filesystem::path map{};           // PNG of indices; empty: the built-in pattern
  std::size_t builtin_size_px = 512;
  std::uint64_t builtin_seed = 1;
  std::vector<std::string> coatings{};  // coating of texel value 0, 1, …
};

struct VehicleSpec {
  std::filesystem::path mesh{};           // empty: the built-in tank
  std::size_t builtin_triangles = 20000;  // the built-in tank has at least this many
  Vec3 position_m{};       // its origin (ground under the hull centre), ENU from the rig
  double heading_deg = 0;  // azimuth of its forward axis, clockwise from north
  std::map<std::string, std::string> coatings{};  // mesh material → coating
  std::optional<CamouflageSpec> camouflage{};
  std::map<std::string, double> material_temperature_k{};
  std::filesystem::path temperature_file{};  // CSV: one temperature_k per triangle or per vertex
};

struct CameraSpec {
  Vec3 position_m{}, look_at_m{}, up{0, 0, 1};
  double fov_deg = 20;
  std::size_t width_px = 512, height_px = 384;
  // Set by the compositor (a window of the at-range camera), never by the [camera] table:
  // then fov_deg is unused and look_at_m − position_m is the optical axis.
  std::optional<PinholeCamera::Intrinsics> intrinsics{};
};

struct LwirSpec {
  double lower_um = 8, upper_um = 12;
  std::filesystem::path sky_map{};               // an LWIR sphere map (rview lwir stitch), or …
  std::optional<double> sky_temperature_k{};     // … a uniform sky of this brightness temperature
  std::optional<double> ground_temperature_k{};  // below the horizon with sky_temperature_k
};

struct SceneDescription {
  std::filesystem::path file{};
  std::filesystem::path bundle{};
  std::filesystem::path coatings{};            // empty: the built-in database
  std::filesystem::path colour_calibration{};  // empty: no calibrated sRGB
  VehicleSpec vehicle{};
  CameraSpec camera{};
  std::optional<std::vector<std::string>> visible_bands{};  // empty optional: all the bundle's
  std::optional<LwirSpec> lwir{};
  RenderSettings settings{};
  bool interreflection = false;
  // [composite]: the render inserted into the bundle's at-range photograph (issue 11); then
  // the camera is the at-range camera's and [camera] must be absent.
  std::optional<CompositeSpec> composite{};
  // Surface below this height is hidden from the camera (a vehicle sunk into the terrain).
  std::optional<double> clip_below_z_m{};
};

SceneDescription read_scene_file(const std::filesystem::path& path);
// The same from TOML text (a batch item): `display_name` is what messages call it and
// relative paths are resolved against `base_dir`.
SceneDescription read_scene_text(std::string_view text, const std::string& display_name,
                                 const std::filesystem::path& base_dir);

}  // namespace rv::render
