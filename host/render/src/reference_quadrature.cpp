// The reference mode: the seed's equation (2) as a deterministic quadrature,
//   L_o = L_e + Σ_pixels f_r(d_p, wo) L_p V(d_p) Π_p + Σ_sun cells f_r(d_c, wo) L_sun V(d_c) cos
//   θ_c Ω_c,
// with Π_p the exact projected solid angle of map pixel p on the facet
// (projected_solid_angle.hpp). Exact when the radiance is constant over each pixel (as the
// map defines it) and the BRDF and the visibility are constant over each pixel and cell;
// the error otherwise shrinks with the map's resolution and the sun grid's.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "rv/core/error.hpp"
#include "rv/render/integrator.hpp"
#include "rv/render/projected_solid_angle.hpp"
#include "rv/render/shading_point.hpp"

namespace rv::render {
namespace {
constexpr double kFar = std::numeric_limits<double>::infinity();

struct SunCell {
  Vec3 direction{};
  double solid_angle_sr = 0;
};

struct GroupQuadrature {
  const BandGroup* group = nullptr;
  std::optional<EnvironmentLight> map{};
  std::optional<ProjectedSolidAngles> weights{};
  std::vector<std::size_t> lit_pixels{};  // pixels with radiance in some band
  std::vector<SunCell> sun_cells{};
};

// Rings equal in 1 − cos θ (equal solid angle), 4 × rings sectors each (pbrt-style uniform
// cone parametrisation); cell centres at the middle of each (1 − cos θ, φ) cell.
std::vector<SunCell> sun_grid(const SunDisk& sun, std::size_t rings) {
  std::vector<SunCell> cells;
  const std::size_t sectors = 4 * rings;
  const double omc = sun.one_minus_cos_radius();
  const Frame frame = Frame::around(sun.direction_enu);
  const double cell_sr = 2.0 * std::numbers::pi * omc / static_cast<double>(rings * sectors);
  for (std::size_t i = 0; i < rings; ++i) {
    const double one_minus = omc * (static_cast<double>(i) + 0.5) / static_cast<double>(rings);
    const double sin_t = std::sqrt(one_minus * (2.0 - one_minus));
    for (std::size_t j = 0; j < sectors; ++j) {
      const double phi =
          2.0 * std::numbers::pi * (static_cast<double>(j) + 0.5) / static_cast<double>(sectors);
      cells.push_back(
          {frame.to_world({sin_t * std::cos(phi), sin_t * std::sin(phi), 1.0 - one_minus}),
           cell_sr});
    }
  }
  return cells;
}
}  // namespace

struct ReferenceQuadrature::State {
  const RenderScene* scene = nullptr;
  std::vector<GroupQuadrature> groups;
};

ReferenceQuadrature::ReferenceQuadrature(const RenderScene& scene, const RenderSettings& settings)
    : state_(std::make_unique<State>()) {
  if (scene.interreflection)
    throw Error(
        ErrorContext{.field = "render.interreflection", .expected = "false in the reference mode"},
        "the reference quadrature computes direct light only");
  if (settings.reference_sun_rings == 0)
    throw Error(ErrorContext{.field = "reference_sun_rings", .expected = ">= 1", .got = "0"},
                "bad sun grid");
  state_->scene = &scene;
  for (const BandGroup& group : scene.groups) {
    GroupQuadrature q;
    q.group = &group;
    if (group.environment != nullptr) {
      const std::size_t fine = group.environment->grid().height();
      const std::size_t height = std::min(settings.reference_map_height, fine);
      q.map.emplace(group.environment->coarsened(height));
      q.weights.emplace(q.map->grid());
      for (std::size_t p = 0; p < q.map->grid().pixel_count(); ++p) {
        const float* value = q.map->pixel_radiance(p);
        if (std::any_of(value, value + q.map->band_count(), [](float v) { return v > 0.0f; }))
          q.lit_pixels.push_back(p);
      }
    }
    if (group.sun)
      q.sun_cells = sun_grid(*group.sun, settings.reference_sun_rings);
    state_->groups.push_back(std::move(q));
  }
}

ReferenceQuadrature::~ReferenceQuadrature() = default;
ReferenceQuadrature::ReferenceQuadrature(ReferenceQuadrature&&) noexcept = default;

std::optional<std::vector<double>> ReferenceQuadrature::radiance(const Vec3& origin,
                                                                 const Vec3& direction) const {
  std::size_t rays = 0;
  return radiance(origin, direction, rays);
}

std::optional<std::vector<double>> ReferenceQuadrature::radiance(const Vec3& origin,
                                                                 const Vec3& direction,
                                                                 std::size_t& rays) const {
  const RenderScene& scene = *state_->scene;
  ++rays;
  const auto hit = scene.rays->intersect(origin, direction, 0.0, kFar);
  const auto point = shade_hit(scene, origin, direction, hit);
  if (!point)
    return std::nullopt;
  std::vector<double> out(scene.band_names.size(), 0.0);
  std::vector<double> f(scene.band_names.size(), 0.0);
  const brdf::Brdf& coating = *point->coating;
  for (const GroupQuadrature& q : state_->groups) {
    const BandGroup& group = *q.group;
    add_emission(scene, group, *point, out);
    if (q.map) {
      const std::size_t width = q.map->grid().width();
      const double lift = 0.5 * std::numbers::pi / static_cast<double>(q.map->grid().height());
      for (const std::size_t p : q.lit_pixels) {
        const double weight = q.weights->of_pixel(p % width, p / width, point->normal);
        if (!(weight > 0.0))
          continue;
        Vec3 d = q.weights->centre(p);
        Vec3 wi = point->frame.to_local(d);
        if (wi.z < 0.5 * lift) {
          // The horizon cuts this pixel and its centre lies (nearly) below: evaluate at the
          // centre lifted to a quarter pixel above the horizon (the BRDF's value there).
          const double s = std::sqrt(std::max(0.0, wi.x * wi.x + wi.y * wi.y));
          const double z = std::sin(0.5 * lift);
          wi = s > 0 ? Vec3{wi.x / s * std::cos(0.5 * lift), wi.y / s * std::cos(0.5 * lift), z}
                     : Vec3{0, 0, 1};
          d = point->frame.to_world(wi);
        }
        coating.evaluate(wi, point->wo_local, f);
        ++rays;
        if (scene.rays->occluded(point->offset_origin(d, scene.ray_offset_m), d, 0.0, kFar))
          continue;
        const float* value = q.map->pixel_radiance(p);
        for (std::size_t k = 0; k < group.bands.size(); ++k)
          out[group.bands[k]] += f[group.bands[k]] * static_cast<double>(value[k]) * weight;
      }
    }
    for (const SunCell& cell : q.sun_cells) {
      const Vec3 wi = point->frame.to_local(cell.direction);
      if (!(wi.z > 0.0))
        continue;
      coating.evaluate(wi, point->wo_local, f);
      ++rays;
      if (scene.rays->occluded(point->offset_origin(cell.direction, scene.ray_offset_m),
                               cell.direction, 0.0, kFar))
        continue;
      for (std::size_t k = 0; k < group.bands.size(); ++k)
        out[group.bands[k]] +=
            f[group.bands[k]] * group.sun->radiance[k] * wi.z * cell.solid_angle_sr;
    }
  }
  return out;
}

}  // namespace rv::render
