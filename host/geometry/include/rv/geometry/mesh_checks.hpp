#pragma once
// Checks on a Mesh: its consistency (what load_mesh, write_ply_binary and RayScene demand),
// its volume and whether it is closed. Used by the loaders, the writer, the procedural
// vehicle's tests and anyone handed a mesh from elsewhere.
#include <cstddef>
#include <string>

#include "rv/geometry/mesh.hpp"

namespace rv::geometry {

// Throws rv::Error (file = `source`) unless: at least one triangle; every coordinate and
// texture coordinate finite; every index < positions_m.size(); texcoords empty or one per
// position; triangle_material one per triangle with every entry < materials.size().
void validate_mesh(const Mesh& mesh, const std::string& source);

// Area of triangle i in m^2 (|(p1 - p0) x (p2 - p0)| / 2, in double).
double triangle_area_m2(const Mesh& mesh, std::size_t triangle);

// Signed volume by the divergence theorem, V = sum over triangles of p0 . (p1 x p2) / 6
// (e.g. Zhang & Chen 2001, "Efficient feature extraction for 2D/3D objects in mesh
// representation"): positive for a closed mesh whose triangles wind counter-clockwise seen
// from outside (outward normals (p1 - p0) x (p2 - p0)).
double signed_volume_m3(const Mesh& mesh);

// Edges after welding vertices with bit-identical positions (texture seams duplicate
// vertices). A closed, consistently oriented surface has every undirected edge in exactly
// two triangles, once in each direction.
struct EdgeReport {
  std::size_t edges = 0;              // distinct undirected edges
  std::size_t boundary_edges = 0;     // in one triangle only
  std::size_t nonmanifold_edges = 0;  // in three or more triangles
  std::size_t misoriented_edges = 0;  // in two triangles, both in the same direction
  bool closed() const noexcept {
    return boundary_edges == 0 && nonmanifold_edges == 0 && misoriented_edges == 0;
  }
};
EdgeReport edge_report(const Mesh& mesh);

}  // namespace rv::geometry
