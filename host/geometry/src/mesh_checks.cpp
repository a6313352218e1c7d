// Mesh consistency, volume and closedness (rv/geometry/mesh_checks.hpp).
#include "rv/geometry/mesh_checks.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/core/vec3.hpp"

namespace rv::geometry {
namespace {

rv::Vec3 position(const Mesh& mesh, std::uint32_t i) {
  const auto& p = mesh.positions_m[i];
  return {static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2])};
}

[[noreturn]] void fail(const std::string& source, const std::string& field,
                       const std::string& expected, const std::string& got,
                       const std::string& what) {
  throw rv::Error(
      rv::ErrorContext{.file = source, .field = field, .expected = expected, .got = got}, what);
}

}  // namespace

void validate_mesh(const Mesh& mesh, const std::string& source) {
  if (mesh.triangles.empty())
    fail(source, "triangles", "at least one triangle", "none", "the mesh is empty");
  for (std::size_t i = 0; i < mesh.positions_m.size(); ++i)
    for (const float c : mesh.positions_m[i])
      if (!std::isfinite(c))
        fail(source, "vertex " + std::to_string(i), "finite coordinates (metres)",
             std::to_string(c), "non-finite vertex coordinate");
  if (!mesh.texcoords.empty() && mesh.texcoords.size() != mesh.positions_m.size())
    fail(source, "texcoords", std::to_string(mesh.positions_m.size()) + " (one per vertex) or none",
         std::to_string(mesh.texcoords.size()),
         "texture coordinate count differs from vertex count");
  for (std::size_t i = 0; i < mesh.texcoords.size(); ++i)
    for (const float c : mesh.texcoords[i])
      if (!std::isfinite(c))
        fail(source, "texcoord " + std::to_string(i), "finite texture coordinates",
             std::to_string(c), "non-finite texture coordinate");
  const std::size_t n = mesh.positions_m.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (const std::uint32_t k : mesh.triangles[t])
      if (k >= n)
        fail(source, "triangle " + std::to_string(t), "vertex indices below " + std::to_string(n),
             std::to_string(k), "vertex index out of range");
  if (mesh.triangle_material.size() != mesh.triangles.size())
    fail(source, "triangle_material", std::to_string(mesh.triangles.size()) + " (one per triangle)",
         std::to_string(mesh.triangle_material.size()),
         "material list does not match the triangles");
  for (std::size_t t = 0; t < mesh.triangle_material.size(); ++t)
    if (mesh.triangle_material[t] >= mesh.materials.size())
      fail(source, "triangle " + std::to_string(t),
           "a material index below " + std::to_string(mesh.materials.size()),
           std::to_string(mesh.triangle_material[t]), "material index out of range");
}

double triangle_area_m2(const Mesh& mesh, std::size_t triangle) {
  const auto& t = mesh.triangles.at(triangle);
  const rv::Vec3 p0 = position(mesh, t[0]);
  return 0.5 * rv::norm(rv::cross(position(mesh, t[1]) - p0, position(mesh, t[2]) - p0));
}

double signed_volume_m3(const Mesh& mesh) {
  // Summed in long double: the 10-million-triangle vehicle adds many small terms.
  long double sum = 0;
  for (const auto& t : mesh.triangles) {
    const rv::Vec3 p0 = position(mesh, t[0]);
    sum += static_cast<long double>(
        rv::dot(p0, rv::cross(position(mesh, t[1]), position(mesh, t[2]))));
  }
  return static_cast<double>(sum / 6.0L);
}

EdgeReport edge_report(const Mesh& mesh) {
  // Weld by bit pattern of the three floats (texture seams duplicate vertices exactly).
  struct KeyHash {
    std::size_t operator()(const std::array<std::uint32_t, 3>& k) const noexcept {
      std::uint64_t h = 1469598103934665603ULL;
      for (const std::uint32_t v : k)
        h = (h ^ v) * 1099511628211ULL;
      return static_cast<std::size_t>(h);
    }
  };
  std::unordered_map<std::array<std::uint32_t, 3>, std::uint32_t, KeyHash> ids;
  ids.reserve(mesh.positions_m.size());
  std::vector<std::uint32_t> weld(mesh.positions_m.size());
  for (std::size_t i = 0; i < mesh.positions_m.size(); ++i) {
    const auto& p = mesh.positions_m[i];
    // +0.0f so that -0 and +0 weld together.
    const std::array<std::uint32_t, 3> key{std::bit_cast<std::uint32_t>(p[0] + 0.0F),
                                           std::bit_cast<std::uint32_t>(p[1] + 0.0F),
                                           std::bit_cast<std::uint32_t>(p[2] + 0.0F)};
    weld[i] = ids.emplace(key, static_cast<std::uint32_t>(ids.size())).first->second;
  }
  // Each directed edge as (min, max, forward); sorted, equal undirected edges group.
  struct Edge {
    std::uint32_t lo, hi;
    bool forward;
  };
  std::vector<Edge> edges;
  edges.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles)
    for (std::size_t e = 0; e < 3; ++e) {
      const std::uint32_t a = weld[t[e]];
      const std::uint32_t b = weld[t[(e + 1) % 3]];
      edges.push_back({std::min(a, b), std::max(a, b), a < b});
    }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& x, const Edge& y) { return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi; });
  EdgeReport r;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi)
      ++j;
    ++r.edges;
    const std::size_t count = j - i;
    if (count == 1)
      ++r.boundary_edges;
    else if (count > 2)
      ++r.nonmanifold_edges;
    else if (edges[i].forward == edges[i + 1].forward)
      ++r.misoriented_edges;
    i = j;
  }
  return r;
}

}  // namespace rv::geometry
