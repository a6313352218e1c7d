#pragma once
// The at-range view's scene (issue 3): the world's terrain and sky seen through a
// Koschmieder atmosphere, with vertical targets standing on the ground at known places —
// feature boards at near and far range (the pairs the aerial-perspective fit needs) and a
// ColorChecker chart. It offers the World's component interface, so the renderer traces it
// the same way.
//
// Atmosphere (Koschmieder 1924; e.g. Middleton, "Vision through the Atmosphere", 1952, §4):
// an object at distance s seen along a horizontal path has apparent radiance
//   L = L₀ τ + L_h (1 − τ),  τ = exp(−3.912 s / V),
// with V the meteorological visibility (2 % contrast threshold) and L_h the horizon sky
// radiance in the viewing direction. The extinction is taken as spectrally flat (the
// visual-range form), so it is a per-ray weight. Sky rays are left as the world gives them.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/core/vec3.hpp"
#include "rv/sim/world.hpp"
#include "rv/spectral/spectrum.hpp"

namespace rv::sim {

// A vertical Lambertian board standing on the ground, facing the rig, divided into
// columns × rows patches (row 0 at the top, left to right as the rig sees it).
struct VerticalTarget {
  std::string name;
  double east_m = 0.0;  // position of the bottom edge's centre, rig frame (ENU)
  double north_m = 0.0;
  double bottom_above_ground_m = 0.0;
  double width_m = 1.0;
  double height_m = 1.0;
  int columns = 1;
  int rows = 1;
  std::vector<spectral::Spectrum> reflectances;  // columns × rows, row by row
  // A pad of one built-in ground material (ground_materials.hpp) within pad_radius_m of the
  // bottom edge's centre, in place of the world's texture (0 or empty: none). It exists so
  // that two boards can be equally lit by the ground: the textured ground varies by ±3 %
  // from place to place in the light it sends onto a vertical face, and a pair fit assumes
  // that the near and the far surface differ only by the air between them.
  double pad_radius_m = 0.0;
  std::string pad_material;
};

struct AtRangeConfig {
  double visibility_m = 20000.0;  // meteorological visibility V
  std::vector<VerticalTarget> targets;
};

// The default layout seen by the rig's at-range camera (level, looking north, tilted down by
// kAtRangeDepressionDeg), in this order:
//   feature-board-near  1.5 × 1.0 m at 123.5 m north, 0.596° west of north
//   feature-board-far   6 × 1.5 m at 1195 m north, on the same bearing
//     each three columns, left to right grass, dry soil, gravel (the built-in ground
//     materials): three aerial-perspective feature pairs of distinct radiance, each board
//     standing on a 25 m grass pad so that both are equally lit
//   colorchecker        0.28 × 0.20 m (Ohta spectra) on a 1 m stand at 60 m, 0.57° east.
AtRangeConfig default_at_range_layout();
inline constexpr double kAtRangeDepressionDeg = 0.8;

class AtRangeScene {
 public:
  AtRangeScene(const World& world, AtRangeConfig config);

  std::size_t component_count() const noexcept { return spectra_.size(); }
  const std::vector<spectral::Spectrum>& component_spectra() const noexcept { return spectra_; }
  const std::vector<double>& wavelengths_nm() const noexcept { return world_.wavelengths_nm(); }
  void weights(const Vec3& origin_m, const Vec3& view_direction, std::span<float> out) const;

  double transmittance(double distance_m) const noexcept;
  // E on a target's face (W m⁻² nm⁻¹): sky and ground by quadrature over the face's
  // hemisphere, plus the direct beam.
  const spectral::Spectrum& face_irradiance(std::size_t target) const {
    return irradiance_.at(target);
  }
  const AtRangeConfig& config() const noexcept { return config_; }
  // The horizon radiance L_h that weights() mixes into a ray from origin_m along
  // view_direction: the world's sky just above the horizon in the ray's azimuth.
  spectral::Spectrum horizon_radiance(const Vec3& origin_m, const Vec3& view_direction) const;
  // The centre of a target's face (rig frame, metres).
  Vec3 face_centre_m(std::size_t target) const;
  // Per target: its geometry, horizontal range and Koschmieder transmittance, the slant range
  // from the rig origin to the face centre and the transmittance over it, the horizon radiance
  // in that direction, the face irradiance and each patch's radiance at zero range.
  nlohmann::json truth_json() const;

 private:
  struct PreparedTarget {
    Vec3 bottom_centre_m;
    Vec3 normal;   // horizontal, towards the rig
    Vec3 tangent;  // horizontal, to the rig's right when it faces the target
    std::size_t first_component = 0;
    std::optional<std::size_t> pad_component;  // the world's component of the pad material
  };
  spectral::Spectrum compute_face_irradiance(const PreparedTarget& target) const;
  void horizon_weights(const Vec3& origin_m, const Vec3& unit_direction,
                       std::span<float> out) const;
  // The world's weights, except that a ray meeting the ground inside a target's pad sees the
  // pad's material alone.
  void world_weights(const Vec3& origin_m, const Vec3& unit_direction, std::span<float> out) const;

  const World& world_;
  AtRangeConfig config_;
  std::vector<PreparedTarget> prepared_;
  std::vector<spectral::Spectrum> irradiance_;
  std::vector<spectral::Spectrum> spectra_;  // the world's components, then each patch
};

}  // namespace rv::sim
