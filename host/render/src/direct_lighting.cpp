#include "direct_lighting.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "rv/brdf/lambertian.hpp"

namespace rv::render::detail {
namespace {
constexpr double kFar = std::numeric_limits<double>::infinity();

bool any_positive(std::span<const double> f, const std::vector<std::size_t>& bands) {
  return std::any_of(bands.begin(), bands.end(), [&](std::size_t b) { return f[b] > 0.0; });
}

double sun_pdf_sr(const BandGroup& group) {
  return group.sun ? 1.0 / group.sun->solid_angle_sr() : 0.0;
}
}  // namespace

LightUniforms stratified_light_uniforms(const StratifiedIndex& index) {
  LightUniforms out{};
  for (std::uint64_t pair = 0; pair < 3; ++pair) {
    // One sequence per pixel, half and pair, independent of the jitter's (integrator.cpp).
    RandomStream seeds(index.pixel, index.seed, 0xC0FFEE00ull + pair + 16ull * index.half);
    const Point2 p =
        stratified_point(index.sample, static_cast<std::uint64_t>(seeds.uniform() * 0x1.0p53));
    out.u[2 * pair] = p.x;
    out.u[2 * pair + 1] = p.y;
  }
  return out;
}

void add_direct_light(const RenderScene& scene, std::size_t group_index, const ShadingPoint& point,
                      RandomStream& random, Scratch& scratch, std::span<double> out,
                      std::size_t& rays, bool allow_bounce, const LambertianControlVariate* cv,
                      const LightUniforms* uniforms) {
  const BandGroup& group = scene.groups[group_index];
  LightUniforms drawn{};
  if (uniforms == nullptr) {
    for (double& u : drawn.u)
      u = random.uniform();
    uniforms = &drawn;
  }
  const brdf::Brdf& coating = *point.coating;
  const EnvironmentLight* environment = group.environment;
  const double p_sun_sr = sun_pdf_sr(group);
  const std::vector<std::size_t>& bands = group.bands;

  // The control variate: the exact unoccluded map term, then only blocked light is sampled.
  const double* exact = nullptr;
  if (cv != nullptr && environment != nullptr)
    if (const auto* lambert = dynamic_cast<const brdf::LambertianBrdf*>(&coating)) {
      exact = cv->irradiance(group_index, point.triangle, point.normal);
      if (exact != nullptr)
        for (std::size_t k = 0; k < bands.size(); ++k)
          out[bands[k]] += lambert->reflectance()[bands[k]] * std::numbers::inv_pi * exact[k];
    }
  // The map's light in direction d with weight `weight` (f cos θ w / p folded in by the
  // caller): added when unoccluded, or — with the control variate — subtracted when blocked.
  // `cos_weight` is only evaluated for a direction that contributes (its MIS weight needs
  // the other strategy's density, which is not free).
  const auto add_field = [&](const Vec3& d, bool occluded, const std::vector<double>& f,
                             auto&& cos_weight) {
    if (occluded == (exact == nullptr))
      return;
    const double sign = occluded ? -1.0 : 1.0;
    const double w = cos_weight();
    environment->radiance(d, scratch.field);
    for (std::size_t k = 0; k < bands.size(); ++k)
      out[bands[k]] += sign * f[bands[k]] * scratch.field[k] * w;
  };

  // Strategy 1: the map's importance distribution.
  const double u1 = uniforms->u[0], u2 = uniforms->u[1];
  if (environment != nullptr) {
    const auto light = environment->sample(u1, u2);
    const Vec3 wi = point.frame.to_local(light.direction);
    if (light.pdf_sr > 0.0 && wi.z > 0.0) {
      coating.evaluate(wi, point.wo_local, scratch.f);
      if (any_positive(scratch.f, bands)) {
        ++rays;
        const bool occluded = scene.rays->occluded(
            point.offset_origin(light.direction, scene.ray_offset_m), light.direction, 0.0, kFar);
        add_field(light.direction, occluded, scratch.f, [&] {
          return wi.z * balance_heuristic(light.pdf_sr, coating.pdf_sr(wi, point.wo_local)) /
                 light.pdf_sr;
        });
      }
    }
  }

  // Strategy 2: uniform in the sun's cone (its radiance is uniform over the disk).
  const double u3 = uniforms->u[2], u4 = uniforms->u[3];
  if (group.sun) {
    const SunDisk& sun = *group.sun;
    const Vec3 d = sample_uniform_cone(sun.direction_enu, sun.one_minus_cos_radius(), u3, u4);
    const Vec3 wi = point.frame.to_local(d);
    if (wi.z > 0.0) {
      coating.evaluate(wi, point.wo_local, scratch.f);
      if (any_positive(scratch.f, bands)) {
        ++rays;
        if (!scene.rays->occluded(point.offset_origin(d, scene.ray_offset_m), d, 0.0, kFar)) {
          const double weight =
              balance_heuristic(p_sun_sr, coating.pdf_sr(wi, point.wo_local)) / p_sun_sr;
          for (std::size_t k = 0; k < bands.size(); ++k)
            out[bands[k]] += scratch.f[bands[k]] * sun.radiance[k] * wi.z * weight;
        }
      }
    }
  }

  // Strategy 3: the BRDF's own distribution.
  const double u5 = uniforms->u[4], u6 = uniforms->u[5];
  const brdf::BrdfSample sample = coating.sample(point.wo_local, u5, u6);
  if (!(sample.pdf_sr > 0.0) || !(sample.wi.z > 0.0))
    return;
  coating.evaluate(sample.wi, point.wo_local, scratch.f_bounce);
  if (!any_positive(scratch.f_bounce, bands))
    return;
  const Vec3 d = point.frame.to_world(sample.wi);
  const Vec3 origin = point.offset_origin(d, scene.ray_offset_m);
  ++rays;
  const auto field_weight = [&] {
    return sample.wi.z * balance_heuristic(sample.pdf_sr, environment->pdf_sr(d)) / sample.pdf_sr;
  };
  if (scene.interreflection && allow_bounce) {
    const geometry::RayHit hit = scene.rays->intersect(origin, d, 0.0, kFar);
    if (hit.hit) {
      if (environment != nullptr)
        add_field(d, true, scratch.f_bounce, field_weight);
      const auto secondary = shade_hit(scene, origin, d, hit);
      if (!secondary)
        return;
      std::fill(scratch.secondary.begin(), scratch.secondary.end(), 0.0);
      add_emission(scene, group, *secondary, scratch.secondary);
      // The secondary estimate reuses f and f_bounce: keep this point's BRDF values apart.
      std::copy(scratch.f_bounce.begin(), scratch.f_bounce.end(), scratch.saved_f.begin());
      add_direct_light(scene, group_index, *secondary, random, scratch, scratch.secondary, rays,
                       false, cv);
      for (const std::size_t b : bands)
        out[b] += scratch.saved_f[b] * scratch.secondary[b] * sample.wi.z / sample.pdf_sr;
      return;
    }
  } else if (scene.rays->occluded(origin, d, 0.0, kFar)) {
    if (environment != nullptr)
      add_field(d, true, scratch.f_bounce, field_weight);
    return;
  }
  // Unoccluded: the field (map, and the sun where the direction falls in its disk).
  if (environment != nullptr)
    add_field(d, false, scratch.f_bounce, field_weight);
  if (group.sun && group.sun->contains(d)) {
    const double weight = balance_heuristic(sample.pdf_sr, p_sun_sr) / sample.pdf_sr;
    for (std::size_t k = 0; k < bands.size(); ++k)
      out[bands[k]] += scratch.f_bounce[bands[k]] * group.sun->radiance[k] * sample.wi.z * weight;
  }
}

bool estimate_camera_ray(const RenderScene& scene, const Vec3& origin, const Vec3& direction,
                         RandomStream& random, Scratch& scratch, std::span<double> out,
                         std::size_t& rays, const LambertianControlVariate* cv,
                         const StratifiedIndex* strata) {
  std::fill(out.begin(), out.end(), 0.0);
  ++rays;
  const geometry::RayHit hit = scene.rays->intersect(origin, direction, 0.0, kFar);
  const auto point = shade_hit(scene, origin, direction, hit);
  if (!point)
    return false;
  // Computed only for a hit: most samples of a frame miss the vehicle.
  LightUniforms stratified{};
  const LightUniforms* uniforms = nullptr;
  if (strata != nullptr) {
    stratified = stratified_light_uniforms(*strata);
    uniforms = &stratified;
  }
  for (std::size_t g = 0; g < scene.groups.size(); ++g) {
    add_emission(scene, scene.groups[g], *point, out);
    // The stratified uniforms serve the first group; further groups (LWIR) draw their own.
    add_direct_light(scene, g, *point, random, scratch, out, rays, true, cv,
                     g == 0 ? uniforms : nullptr);
  }
  return true;
}

}  // namespace rv::render::detail
