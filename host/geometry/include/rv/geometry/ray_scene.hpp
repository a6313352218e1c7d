#pragma once
// Ray queries on a Mesh through Embree 3 (issue 10): one static triangle geometry, built with
// the high-quality BVH for scenes of tens of millions of triangles, closest-hit and any-hit
// (occlusion) queries for single rays. Thread-safe for queries after construction.
//
// The mesh keeps its own frame and a RigidTransform places it in the world (issue 21): rays
// are given in the world frame and carried into the mesh's frame in double; a ray that
// starts far from the mesh is advanced, in double, to just before the mesh's box before
// Embree sees it in float. Hits (t, normals) are returned in the world frame, so the float
// error of a query is that of a mesh at the origin whatever the mesh's distance from the
// world's origin or from the ray's.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "rv/core/vec3.hpp"
#include "rv/geometry/mesh.hpp"
#include "rv/geometry/rigid_transform.hpp"

namespace rv::geometry {

struct RayHit {
  bool hit = false;
  double t = 0;                // distance along the (unit) direction, metres
  std::uint32_t triangle = 0;  // index into Mesh::triangles
  float u = 0, v = 0;          // Embree barycentrics: p = (1 − u − v) p0 + u p1 + v p2
  Vec3 geometric_normal{};  // unit, world frame: R normalize((p1 − p0) × (p2 − p0)) (winding side)
};

struct Bounds {
  Vec3 lower_m{}, upper_m{};
};

class RayScene {
 public:
  // Validates the mesh (validate_mesh) and builds the BVH (its own Embree device). The mesh
  // must outlive the scene and stay unchanged: hits index into it and normals are computed
  // from it. Embree gets a padded copy of the vertices and indices (Embree's 16-byte-load
  // padding rule; ray_scene.cpp). Degenerate triangles (zero area) stay in the Mesh, are
  // left out of the BVH (they never hit) and counted. rv::Error when every triangle is
  // degenerate or Embree reports an error (its message included).
  explicit RayScene(const Mesh& mesh, const RigidTransform& to_world = {});
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  // Closest hit with t in [t_near, t_far]; direction must be unit length (|d|² within 1e-6
  // of 1), origin finite, 0 <= t_near <= t_far (t_far may be infinite), else rv::Error.
  // t is refined in double from the triangle's plane.
  RayHit intersect(const Vec3& origin, const Vec3& direction, double t_near, double t_far) const;
  // True when anything is hit with t in [t_near, t_far].
  bool occluded(const Vec3& origin, const Vec3& direction, double t_near, double t_far) const;

  const Mesh& mesh() const noexcept;
  const RigidTransform& to_world() const noexcept;
  // The world-frame box of the placed vertices (computed in double).
  Bounds bounds_m() const noexcept;
  // The box in the mesh's own frame.
  Bounds local_bounds_m() const noexcept;
  // The float spacing at the mesh's largest local coordinate: the resolution of its vertices
  // and of ray origins on it; secondary rays must start several of these off the surface.
  double vertex_spacing_m() const noexcept;
  std::size_t degenerate_triangle_count() const noexcept;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace rv::geometry
