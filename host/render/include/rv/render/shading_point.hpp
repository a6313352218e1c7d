#pragma once
// A camera or bounce ray's hit turned into what the estimators need: the point, the normal
// facing the viewer, the local frame, the coating, wo in that frame, and the thermal
// emission per band.
#include <optional>
#include <span>
#include <vector>

#include "rv/render/render_scene.hpp"
#include "rv/render/sampling.hpp"

namespace rv::render {

struct ShadingPoint {
  Vec3 position_m{};
  Vec3 normal{};  // geometric normal turned towards the incoming ray (surfaces are two-sided)
  Frame frame{};
  Vec3 wo_local{};
  const brdf::Brdf* coating = nullptr;
  std::uint32_t triangle = 0;
  float u = 0, v = 0;
  Vec3 offset_origin(const Vec3& direction_world, double offset_m) const noexcept {
    return position_m + normal * (dot(direction_world, normal) >= 0 ? offset_m : -offset_m);
  }
};

// Empty when the ray misses (or hits edge-on, where no frame exists).
std::optional<ShadingPoint> shade_hit(const RenderScene& scene, const Vec3& origin,
                                      const Vec3& direction, const geometry::RayHit& hit);

// Adds ε(θo) B_band(T) to out[band] for the group's emission band (no-op without emission).
void add_emission(const RenderScene& scene, const BandGroup& group, const ShadingPoint& point,
                  std::span<double> out);

}  // namespace rv::render
