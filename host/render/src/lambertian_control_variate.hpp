#pragma once
// A control variate for Lambertian coatings (internal to rv_render). For f_r = ρ/π,
//   ∫ f_r L V cos θ dω = (ρ/π) E(n) − ∫ f_r L (1 − V) cos θ dω,
// with E(n) the facet's unoccluded irradiance from the map, computed exactly
// (exact_irradiance.hpp); the Monte Carlo estimators then only estimate the light the
// vehicle itself blocks, which is zero for every direction that is not occluded. A facet
// that sees the whole field unobstructed gets its map term with no noise at all (the
// classical control variate, e.g. Owen, "Monte Carlo theory, methods and examples", §8.9;
// its use for known irradiance in rendering: Lafortune & Willems 1994, "The ambient term as
// a variance reducing technique for Monte Carlo ray tracing").
//
// The table (issue 21). Normals are taken in the mesh's own frame (RayScene's placement
// rotates them into the world in double), so a flat face's triangles share one normal
// wherever and however the vehicle is placed; they are merged when they round to the same
// point of a 2⁻¹³ grid (1.2e-4: a finely subdivided flat face's float vertices scatter its
// normals by ~1e-7 in its own frame), the entry's E then being used for all of them — an
// error of at most ~1e-4 of the map term, far below the sampling error
// (docs/reference/renderer.md). Each distinct normal and side is weighted by the solid angle
// its Lambertian triangles subtend at the camera (zero outside the image or facing away; other
// coatings do not use the table), and E is
// computed for the heaviest ones until they hold all but `uncovered` of the total weight or
// `max_entries` is reached, skipping sides that cover fewer than `min_pixels_per_entry` image
// pixels (a finely curved surface, where each normal is a few pixels, would spend seconds on
// exact irradiances that each save a few samples): such facets are estimated without the
// control variate, which stays unbiased (more noise, no bias: the bound degrades gracefully).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rv/render/pinhole_camera.hpp"
#include "rv/render/render_scene.hpp"

namespace rv::render::detail {

struct ControlVariateOptions {
  std::size_t max_entries = 4096;  // normals × sides with an exact E
  double uncovered = 1e-4;         // stop once this share of the camera-weighted facets is left
  // An entry costs an exact E (milliseconds on a bundle's map); it pays only where its facets
  // cover pixels enough to matter: sides covering fewer image pixels than this go without.
  double min_pixels_per_entry = 16;
};

struct ControlVariateStats {
  std::size_t triangles = 0;
  std::size_t distinct_normals = 0;       // after merging, one per side seen
  std::size_t table_entries = 0;          // normals × sides with an exact E
  double covered_weight = 0;              // share of the camera's facet solid angle the table holds
  std::size_t below_pixel_threshold = 0;  // sides left out for covering too few pixels
  double setup_s = 0;
};

class LambertianControlVariate {
 public:
  // camera null: every normal and both sides weighted by area (single-ray validations).
  LambertianControlVariate(const RenderScene& scene, const PinholeCamera* camera, unsigned threads,
                           const ControlVariateOptions& options = {});

  // E(n) per band of the group (in the group's band order) for the side of `triangle` that
  // `facing_normal` (world frame) points out of, or null when the table has no entry for it.
  const double* irradiance(std::size_t group, std::uint32_t triangle,
                           const Vec3& facing_normal) const noexcept;
  const ControlVariateStats& stats() const noexcept { return stats_; }

 private:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  // Per triangle: its merged normal (index into normals_), or kNone for a degenerate one.
  std::vector<std::uint32_t> normal_of_triangle_;
  std::vector<Vec3> normals_;  // world frame, the winding side
  // Per normal and side (2 k: along the normal, 2 k + 1: against it): index into values_, or kNone.
  std::vector<std::uint32_t> entry_;
  std::size_t groups_ = 0;
  std::vector<std::size_t> group_offset_;  // per group: first value of an entry's block
  std::size_t values_per_entry_ = 0;
  std::vector<double> values_;  // per entry: every group's bands
  std::vector<bool> group_has_field_;
  ControlVariateStats stats_;
};

}  // namespace rv::render::detail
