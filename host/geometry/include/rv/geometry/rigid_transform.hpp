#pragma once
// Where a mesh stands in the world (issue 21): a rotation and a translation in double,
//   world = R · local + t,
// applied to rays rather than to the mesh's float vertices. A vehicle placed 3 km from the
// camera keeps its vertices in its own frame (a few metres: float spacing ~1e-6 m), so its
// facet normals, its shadow rays' offsets and Embree's float arithmetic are as precise as at
// the origin; only the ray, in double, is carried into the mesh's frame.
#include <array>

#include "rv/core/vec3.hpp"

namespace rv::geometry {

struct RigidTransform {
  // The local axes in the world frame (the columns of R); orthonormal and right-handed.
  std::array<Vec3, 3> axes{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  Vec3 translation_m{};

  // A vehicle frame (x forward, y left, z up) at `position_m` in ENU with heading ψ clockwise
  // from north: forward = (sin ψ, cos ψ, 0), left = (−cos ψ, sin ψ, 0).
  static RigidTransform heading_placement(const Vec3& position_m, double heading_deg);

  Vec3 direction_to_world(const Vec3& d) const noexcept {
    return axes[0] * d.x + axes[1] * d.y + axes[2] * d.z;
  }
  Vec3 direction_to_local(const Vec3& d) const noexcept {
    return {dot(axes[0], d), dot(axes[1], d), dot(axes[2], d)};
  }
  Vec3 point_to_world(const Vec3& p) const noexcept {
    return direction_to_world(p) + translation_m;
  }
  Vec3 point_to_local(const Vec3& p) const noexcept {
    return direction_to_local(p - translation_m);
  }
  bool is_identity() const noexcept;
};

// The float spacing (one unit in the last place) of a coordinate of magnitude `magnitude_m`:
// the resolution of a float vertex or ray origin there (2⁻²³ relative, at least 2⁻¹⁴⁹).
double float_spacing_m(double magnitude_m) noexcept;

}  // namespace rv::geometry
