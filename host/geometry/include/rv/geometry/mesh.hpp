#pragma once
// A triangle mesh as the renderer uses it (issue 10): positions in metres in the vehicle's
// frame (x forward, y left, z up, origin on the ground under the hull centre), triangles as
// index triples, optional per-vertex texture coordinates, and a material per triangle that
// the scene's coating database resolves (by material name) to a coating.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rv::geometry {

struct Mesh {
  std::vector<std::array<float, 3>> positions_m;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::array<float, 2>> texcoords;   // empty, or one per position
  std::vector<std::uint32_t> triangle_material;  // one per triangle, index into materials
  std::vector<std::string> materials;            // material names (OBJ usemtl, PLY/glTF names)

  std::size_t triangle_count() const noexcept { return triangles.size(); }
};

}  // namespace rv::geometry
