#include "rv/render/shading_point.hpp"

#include <cmath>

#include "rv/core/error.hpp"

namespace rv::render {

double ThermalEmission::temperature_k(const geometry::Mesh& mesh, std::uint32_t triangle, float u,
                                      float v) const {
  if (!triangle_temperature_k.empty())
    return triangle_temperature_k[triangle];
  if (!vertex_temperature_k.empty()) {
    const auto& t = mesh.triangles[triangle];
    return (1.0 - double(u) - double(v)) * vertex_temperature_k[t[0]] +
           double(u) * vertex_temperature_k[t[1]] + double(v) * vertex_temperature_k[t[2]];
  }
  throw Error("thermal emission: no temperatures were given");
}

std::optional<ShadingPoint> shade_hit(const RenderScene& scene, const Vec3& origin,
                                      const Vec3& direction, const geometry::RayHit& hit) {
  if (!hit.hit)
    return std::nullopt;
  ShadingPoint p;
  p.position_m = origin + direction * static_cast<double>(hit.t);
  if (scene.clip_below_z_m && p.position_m.z < *scene.clip_below_z_m)
    return std::nullopt;
  p.normal = hit.geometric_normal;
  if (dot(p.normal, direction) > 0)
    p.normal = -p.normal;
  const double cos_o = -dot(p.normal, direction);
  if (!(cos_o > 0.0))
    return std::nullopt;
  p.frame = Frame::around(p.normal);
  p.wo_local = p.frame.to_local(-direction);
  p.wo_local.z = std::max(p.wo_local.z, 1e-12);
  p.triangle = hit.triangle;
  p.u = hit.u;
  p.v = hit.v;
  p.coating = &scene.coating_at(hit.triangle, hit.u, hit.v);
  return p;
}

void add_emission(const RenderScene& scene, const BandGroup& group, const ShadingPoint& point,
                  std::span<double> out) {
  if (group.emission == nullptr)
    return;
  const double t = group.emission->temperature_k(*scene.mesh, point.triangle, point.u, point.v);
  const double blackbody = thermal::band_radiance_w_m2_sr(group.emission->band, t);
  for (const std::size_t b : group.bands)
    out[b] += point.coating->directional_emissivity(point.wo_local.z, b) * blackbody;
}

}  // namespace rv::render
