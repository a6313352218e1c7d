#pragma once
// The compositing stages that need more than one input (composite_job.cpp): the atmosphere
// between observer and vehicle (the pair fit, or Koschmieder from a visibility), the physical
// terrain shadow around the vehicle and the empirical one from marked patches. Each returns
// what the composite needs and its part of composite.json.
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/composite/at_range_view.hpp"
#include "rv/composite/compositor.hpp"
#include "rv/composite/eye_sampling.hpp"
#include "rv/composite/path_model.hpp"
#include "rv/composite/placement.hpp"
#include "rv/composite/region_statistics.hpp"
#include "rv/composite/terrain_shadow.hpp"
#include "rv/geometry/ray_scene.hpp"
#include "rv/render/composite_spec.hpp"
#include "rv/render/environment_light.hpp"

namespace rv::composite {

// The bands composited, in order.
inline const std::vector<std::string> kCompositeBands{"R", "G", "B"};

struct AtmosphereStage {
  std::optional<PathModel> path{};
  AirToVehicle air{};  // τ and P at the vehicle's range; empty without a model
  nlohmann::json json = nlohmann::json::object();
};
// `field` (the bundle's map as the renderer uses it) gives Koschmieder's horizon radiance.
AtmosphereStage atmosphere_stage(const render::CompositeSpec& spec, const AtRangeView& view,
                                 const render::EnvironmentLight* field, double vehicle_range_m);

struct ShadowStage {
  std::optional<ShadowField> field{};
  nlohmann::json json = nlohmann::json::object();
};
// Over the ground the vehicle can darken: its footprint (bounds) grown by its shadow's length
// away from the sun and by three heights all round (blocked sky falls off as (h/d)², under
// 1 % beyond that), on the eye grid.
ShadowStage physical_shadow_stage(const render::CompositeSpec& spec, const AtRangeView& view,
                                  const render::PinholeCamera& eye, const EyeGrid& grid,
                                  const Placement& placement, const geometry::RayScene& vehicle,
                                  const render::EnvironmentLight& field,
                                  const std::optional<render::SunDisk>& sun, const Vec3& bounds_lo,
                                  const Vec3& bounds_hi, unsigned threads);

struct EmpiricalShadow {
  std::vector<double> ratio{};        // per band
  std::vector<double> ratio_sigma{};  // per band: from the patches' standard errors
  nlohmann::json json = nlohmann::json::object();
};
// The seed's ratio of the marked shadowed patch to the lit one, each patch's own path radiance
// (at the range where its centre pixel's ray meets the terrain) taken off first.
EmpiricalShadow empirical_shadow_stage(const render::CompositeSpec& spec, const AtRangeView& view,
                                       const std::optional<PathModel>& path);

// A scene's pixel rectangle as the region statistics take it (whole pixels covering it).
PixelRect to_rect(const render::PixelRect& r);

}  // namespace rv::composite
