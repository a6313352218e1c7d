#include "validation_scenes.hpp"

#include "rv/render/sampling.hpp"

namespace rv::render::detail {
namespace {
std::array<float, 3> to_float(const Vec3& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}
}  // namespace

geometry::Mesh box_mesh(const Vec3& lo, const Vec3& hi) {
  geometry::Mesh mesh;
  for (int i = 0; i < 8; ++i)
    mesh.positions_m.push_back(
        to_float({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z}));
  // Faces as corner quadruples, counter-clockwise seen from outside.
  const std::uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    mesh.triangles.push_back({f[0], f[1], f[2]});
    mesh.triangles.push_back({f[0], f[2], f[3]});
  }
  mesh.triangle_material.assign(mesh.triangles.size(), 0);
  mesh.materials = {"box"};
  return mesh;
}

geometry::Mesh facet_mesh(const Vec3& centre, const Vec3& normal, double size_m) {
  const Frame frame = Frame::around(normalized(normal));
  const double h = 0.5 * size_m;
  geometry::Mesh mesh;
  for (const auto& [a, b] :
       {std::pair{-h, -h}, std::pair{h, -h}, std::pair{h, h}, std::pair{-h, h}})
    mesh.positions_m.push_back(to_float(centre + frame.s * a + frame.t * b));
  // (s, t, n) is right-handed, so s → t winding faces +n.
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.triangle_material = {0, 0};
  mesh.materials = {"facet"};
  return mesh;
}

geometry::Mesh corner_mesh() {
  geometry::Mesh mesh = facet_mesh({0, 0, 0}, {0, 0, 1}, 2.0);
  const geometry::Mesh wall = facet_mesh({0, 1, 1}, {0, -1, 0}, 2.0);
  const auto base = static_cast<std::uint32_t>(mesh.positions_m.size());
  mesh.positions_m.insert(mesh.positions_m.end(), wall.positions_m.begin(), wall.positions_m.end());
  for (const auto& t : wall.triangles)
    mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  mesh.triangle_material.resize(mesh.triangles.size(), 0);
  return mesh;
}

std::unique_ptr<OwnedScene> make_owned_scene(geometry::Mesh mesh,
                                             std::shared_ptr<const brdf::Brdf> coating,
                                             std::unique_ptr<EnvironmentLight> field,
                                             std::vector<std::string> bands,
                                             std::vector<std::string> units,
                                             std::unique_ptr<ThermalEmission> emission,
                                             const geometry::RigidTransform& to_world) {
  auto owned = std::make_unique<OwnedScene>();
  owned->mesh = std::move(mesh);
  owned->rays = std::make_unique<geometry::RayScene>(owned->mesh, to_world);
  owned->coating = std::move(coating);
  owned->field = std::move(field);
  owned->emission = std::move(emission);
  RenderScene& s = owned->scene;
  s.mesh = &owned->mesh;
  s.rays = owned->rays.get();
  const brdf::Brdf* c = owned->coating.get();
  s.coating_at = [c](std::uint32_t, float, float) -> const brdf::Brdf& { return *c; };
  BandGroup group{.name = "all",
                  .bands = {},
                  .environment = owned->field.get(),
                  .sun = std::nullopt,
                  .emission = owned->emission.get()};
  for (std::size_t b = 0; b < bands.size(); ++b)
    group.bands.push_back(b);
  s.band_names = std::move(bands);
  s.band_units = std::move(units);
  s.groups.push_back(std::move(group));
  return owned;
}

}  // namespace rv::render::detail
