#include "composite_stages.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "rv/composite/atmosphere_fit.hpp"
#include "rv/composite/region_statistics.hpp"
#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"

namespace rv::composite {
namespace {

// L_h for Koschmieder: the map just above the horizon along the camera's azimuth (the sky
// behind a far horizontal path), averaged over ±2° in azimuth.
PathModel koschmieder_from_map(double visibility_m, const AtRangeView& view,
                               const render::EnvironmentLight& field) {
  std::vector<double> l(field.band_count()), sum(field.band_count(), 0.0);
  for (int k = -2; k <= 2; ++k) {
    const double az = (view.pointing().azimuth_deg + k) * kRadiansPerDegree,
                 el = 0.5 * kRadiansPerDegree;
    field.radiance({std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el)}, l);
    for (std::size_t b = 0; b < l.size(); ++b)
      sum[b] += l[b] / 5.0;
  }
  std::vector<KoschmiederBand> bands;
  for (std::size_t b = 0; b < kCompositeBands.size(); ++b)
    bands.push_back({kCompositeBands[b], sum.at(b), 0.0});
  return koschmieder_path_model(visibility_m, 0.0, bands);
}

// The ground rectangle (ENU, on the terrain) whose pixels can be darkened.
std::array<Vec3, 4> shadow_ground(Vec3 lo, Vec3 hi, double terrain_z_m,
                                  const std::optional<render::SunDisk>& sun) {
  const double height = hi.z - terrain_z_m, grow = 3.0 * height;
  lo = {lo.x - grow, lo.y - grow, terrain_z_m};
  hi = {hi.x + grow, hi.y + grow, terrain_z_m};
  if (sun && sun->direction_enu.z > 0) {
    const Vec3 sd = sun->direction_enu;
    const double horizontal = std::max(1e-9, std::hypot(sd.x, sd.y));
    // The shadow's length h tan θs, at most 30 heights (the sun near the horizon).
    const double length = std::min(30.0 * height, height / std::max(sd.z, 1e-3) * horizontal);
    const Vec3 tip{-sd.x / horizontal * length, -sd.y / horizontal * length, 0};
    lo = {std::min(lo.x, lo.x + tip.x), std::min(lo.y, lo.y + tip.y), lo.z};
    hi = {std::max(hi.x, hi.x + tip.x), std::max(hi.y, hi.y + tip.y), hi.z};
  }
  return {Vec3{lo.x, lo.y, lo.z}, Vec3{hi.x, lo.y, lo.z}, Vec3{lo.x, hi.y, lo.z},
          Vec3{hi.x, hi.y, lo.z}};
}

}  // namespace

PixelRect to_rect(const render::PixelRect& r) {
  return {static_cast<std::size_t>(std::floor(r.x0)), static_cast<std::size_t>(std::floor(r.y0)),
          static_cast<std::size_t>(std::ceil(r.x1)), static_cast<std::size_t>(std::ceil(r.y1))};
}

AtmosphereStage atmosphere_stage(const render::CompositeSpec& c, const AtRangeView& view,
                                 const render::EnvironmentLight* field, double vehicle_range_m) {
  AtmosphereStage out;
  if (!c.pairs.empty()) {
    std::vector<FeaturePair> pairs;
    for (const auto& f : c.pairs)
      pairs.push_back({f.name, to_rect(f.near), f.near_range_m, to_rect(f.far), f.far_range_m});
    const AtmosphereFit fit = fit_aerial_perspective(view.photo(), pairs, kCompositeBands);
    out.json = {{"method", "aerial-perspective fit"}, {"fit", fit.to_json()}};
    out.path = fit.path_model();
    if (c.visibility_m && field != nullptr)
      out.json["koschmieder"] = koschmieder_from_map(*c.visibility_m, view, *field).to_json();
  } else if (c.visibility_m && field != nullptr) {
    out.path = koschmieder_from_map(*c.visibility_m, view, *field);
    out.json = {{"method", "Koschmieder"}, {"model", out.path->to_json()}};
  } else {
    out.json = {{"method", nullptr}, {"left_out", "no feature pairs and no visibility given"}};
    return out;
  }
  nlohmann::json at = nlohmann::json::object();
  for (const auto& b : kCompositeBands) {
    out.air.transmittance.push_back(out.path->transmittance(b, vehicle_range_m));
    const ApparentRadiance p = out.path->apply(0.0, b, vehicle_range_m);
    out.air.path_radiance.push_back(p.radiance);
    at[b] = {{"transmittance", out.air.transmittance.back()},
             {"path_radiance", p.radiance},
             {"path_radiance_sigma", p.sigma}};
  }
  out.json["at_vehicle_range"] = at;
  out.json["vehicle_range_m"] = vehicle_range_m;
  return out;
}

ShadowStage physical_shadow_stage(const render::CompositeSpec& c, const AtRangeView& view,
                                  const render::PinholeCamera& eye, const EyeGrid& grid,
                                  const Placement& placement, const geometry::RayScene& vehicle,
                                  const render::EnvironmentLight& field,
                                  const std::optional<render::SunDisk>& sun, const Vec3& bounds_lo,
                                  const Vec3& bounds_hi, unsigned threads) {
  ShadowStage out;
  const TerrainShadow terrain(vehicle, field, sun, c.shadow_sky_samples, c.shadow_sun_samples);
  const double height = bounds_hi.z - view.terrain_z_m();
  // The window: the ground rectangle's corners on the eye grid, a pixel of margin.
  double x_lo = 1e300, y_lo = 1e300, x_hi = -1e300, y_hi = -1e300;
  for (const Vec3& corner : shadow_ground(bounds_lo, bounds_hi, view.terrain_z_m(), sun)) {
    const auto p = eye.project(corner);
    if (!p)
      continue;  // behind the camera: the window is clipped to the image anyway
    x_lo = std::min(x_lo, p->x), x_hi = std::max(x_hi, p->x), y_lo = std::min(y_lo, p->y),
    y_hi = std::max(y_hi, p->y);
  }
  x_lo = std::max(0.0, std::floor(x_lo - 1)), y_lo = std::max(0.0, std::floor(y_lo - 1));
  x_hi = std::min(double(grid.width), std::ceil(x_hi + 1)),
  y_hi = std::min(double(grid.height), std::ceil(y_hi + 1));
  if (!(x_hi > x_lo && y_hi > y_lo)) {
    out.json = {{"left_out", "the ground around the vehicle is outside the frame"}};
    return out;
  }
  const auto x0 = static_cast<std::size_t>(x_lo), y0 = static_cast<std::size_t>(y_lo);
  const auto w = static_cast<std::size_t>(x_hi - x_lo), h = static_cast<std::size_t>(y_hi - y_lo);
  // Rays per pixel down its terrain footprint: the footprint's length in range at the vehicle,
  // R² / (h_camera f), over a quarter of the vehicle's height (the scale of its shadow's
  // detail), 1 … 16.
  const double footprint_m = placement.ground_range_m * placement.ground_range_m /
                             (view.pointing().height_m * grid.intrinsics.fy_px);
  const auto rows =
      static_cast<std::size_t>(std::clamp(std::ceil(footprint_m / (0.25 * height)), 1.0, 16.0));
  out.field = shadow_field(terrain, eye, view.terrain_z_m(), x0, y0, w, h, threads, rows);
  out.json = {{"window_eye_px", {x0, y0, w, h}},
              {"unshadowed_irradiance", terrain.unshadowed_irradiance()},
              {"sun_irradiance", terrain.sun_irradiance()},
              {"sky_estimate_sigma", terrain.sky_estimate_sigma()},
              {"minimum_ratio", out.field->minimum},
              {"umbra_mean_ratio", out.field->umbra_mean},
              {"umbra_points", out.field->umbra_points},
              {"sky_samples", c.shadow_sky_samples},
              {"rays_per_pixel", rows},
              {"sun_samples", c.shadow_sun_samples}};
  return out;
}

EmpiricalShadow empirical_shadow_stage(const render::CompositeSpec& c, const AtRangeView& view,
                                       const std::optional<PathModel>& path) {
  EmpiricalShadow out;
  const auto patch_range = [&](const render::PixelRect& r, const char* key) {
    const Vec3 d = view.camera().ray_direction(0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1));
    if (!(d.z < 0))
      throw Error({.field = std::string("composite.shadow.") + key,
                   .expected = "a patch of terrain (below the horizon)"},
                  "the empirical shadow's patch is in the sky");
    return view.pointing().height_m / -d.z;
  };
  const double shadowed_range = patch_range(*c.shadowed_patch, "shadowed_patch");
  const double lit_range = patch_range(*c.lit_patch, "lit_patch");
  out.json = {{"shadowed_range_m", shadowed_range}, {"lit_range_m", lit_range}};
  for (const auto& band : kCompositeBands) {
    const RegionStatistics sh =
        region_statistics(view.photo(), band, to_rect(*c.shadowed_patch), "shadowed_patch");
    const RegionStatistics lit =
        region_statistics(view.photo(), band, to_rect(*c.lit_patch), "lit_patch");
    const double p_sh = path ? path->apply(0.0, band, shadowed_range).radiance : 0.0;
    const double p_lit = path ? path->apply(0.0, band, lit_range).radiance : 0.0;
    if (!(lit.mean - p_lit > 0) || !(sh.mean - p_sh >= 0))
      throw Error({.field = "composite.shadow",
                   .expected = "patches brighter than the path radiance in front of them"},
                  "the empirical shadow ratio is undefined in band " + band);
    out.ratio.push_back(std::clamp((sh.mean - p_sh) / (lit.mean - p_lit), 0.0, 1.0));
    // σ of the ratio from the patches' standard errors (a lower bound: neighbouring pixels of a
    // demosaiced frame are correlated, region_statistics.hpp).
    const double rel_sh = sh.mean - p_sh > 0 ? sh.standard_error / (sh.mean - p_sh) : 0.0;
    const double rel_lit = lit.standard_error / (lit.mean - p_lit);
    out.ratio_sigma.push_back(out.ratio.back() * std::sqrt(rel_sh * rel_sh + rel_lit * rel_lit));
    out.json[band] = {{"ratio", out.ratio.back()},
                      {"ratio_sigma", out.ratio_sigma.back()},
                      {"shadowed_mean", sh.mean},
                      {"lit_mean", lit.mean},
                      {"path_radiance_removed", {{"shadowed", p_sh}, {"lit", p_lit}}}};
  }
  return out;
}

}  // namespace rv::composite
