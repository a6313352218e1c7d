#pragma once
// The Monte Carlo estimator of equation (1) at one shading point for one band group
// (internal to rv_render): three strategies combined by the balance heuristic (Veach &
// Guibas 1995, "Optimally combining sampling techniques for Monte Carlo rendering",
// SIGGRAPH, eq. 8) — a direction from the map's importance distribution, one from the sun
// disk's cone, one from the BRDF — each tested for occlusion by the vehicle itself. The
// BRDF direction, when it hits the vehicle and interreflection is on, continues one bounce:
// the secondary point's emission and direct light (no further bounce).
#include <cstddef>
#include <span>
#include <vector>

#include "lambertian_control_variate.hpp"
#include "rv/render/render_scene.hpp"
#include "rv/render/sampling.hpp"
#include "rv/render/shading_point.hpp"

namespace rv::render::detail {

// Per-thread buffers, sized to the scene's band count once.
struct Scratch {
  explicit Scratch(std::size_t bands)
      : f(bands), f_bounce(bands), field(bands), secondary(bands), saved_f(bands) {}
  std::vector<double> f, f_bounce, field, secondary, saved_f;
};

// The six uniforms of one direct-light estimate (map, sun, BRDF: two each), stratified across
// a pixel's samples for camera rays (stratified_light_uniforms), or drawn from the random
// stream when null.
struct LightUniforms {
  double u[6];
};
// Which stratified sample a camera ray is: its pixel, the render's seed and the sample's
// index in the pixel. The light uniforms of the hit are each pair's own scrambled
// (0, 2)-sequence at that index (stratified_point, one seed per pixel and pair).
// `half` is which of the pixel's two independently scrambled halves the sample belongs to
// (integrator.cpp's error estimate), `sample` its index within that half.
struct StratifiedIndex {
  std::uint64_t pixel, seed;
  std::uint32_t sample;
  std::uint32_t half = 0;
};
LightUniforms stratified_light_uniforms(const StratifiedIndex& index);

// Adds group `group_index`'s reflected direct light (and, with interreflection, one bounce)
// at `point` to out[band] for the group's bands. Counts traced rays. With `cv` and a
// Lambertian coating the map's light is (ρ/π) E(n) minus the estimated light the vehicle
// blocks (lambertian_control_variate.hpp).
void add_direct_light(const RenderScene& scene, std::size_t group_index, const ShadingPoint& point,
                      RandomStream& random, Scratch& scratch, std::span<double> out,
                      std::size_t& rays, bool allow_bounce, const LambertianControlVariate* cv,
                      const LightUniforms* uniforms = nullptr);

// Everything one camera ray sees: emission + direct light (+ bounce) for every group; false
// on a miss. out has the scene's band count and is overwritten.
bool estimate_camera_ray(const RenderScene& scene, const Vec3& origin, const Vec3& direction,
                         RandomStream& random, Scratch& scratch, std::span<double> out,
                         std::size_t& rays, const LambertianControlVariate* cv,
                         const StratifiedIndex* strata = nullptr);

}  // namespace rv::render::detail
