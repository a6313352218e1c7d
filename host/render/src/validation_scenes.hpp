#pragma once
// Small scenes the built-in validations are made of (internal to rv_render_validation).
#include <memory>
#include <vector>

#include "rv/brdf/brdf.hpp"
#include "rv/geometry/mesh.hpp"
#include "rv/geometry/ray_scene.hpp"
#include "rv/render/render_scene.hpp"

namespace rv::render::detail {

// An axis-aligned box [lower, upper], 12 triangles wound outwards, material "box".
geometry::Mesh box_mesh(const Vec3& lower_m, const Vec3& upper_m);
// A square facet of side `size_m` centred on `centre_m` with unit normal `normal` (2 triangles).
geometry::Mesh facet_mesh(const Vec3& centre_m, const Vec3& normal, double size_m);
// A concave corner: a 2 m × 2 m floor at z = 0 and a wall of the same size along y = 1 facing
// −y (4 triangles), for tests of self-shadowing and interreflection.
geometry::Mesh corner_mesh();

// A one-coating, one-group scene that owns its pieces; `to_world` places the mesh.
struct OwnedScene {
  geometry::Mesh mesh;
  std::unique_ptr<geometry::RayScene> rays;
  std::shared_ptr<const brdf::Brdf> coating;  // shared: some models take long to build
  std::unique_ptr<EnvironmentLight> field;
  std::unique_ptr<ThermalEmission> emission;
  RenderScene scene;
};
std::unique_ptr<OwnedScene> make_owned_scene(geometry::Mesh mesh,
                                             std::shared_ptr<const brdf::Brdf> coating,
                                             std::unique_ptr<EnvironmentLight> field,
                                             std::vector<std::string> bands,
                                             std::vector<std::string> units,
                                             std::unique_ptr<ThermalEmission> emission = nullptr,
                                             const geometry::RigidTransform& to_world = {});

}  // namespace rv::render::detail
