#include "rv/sim/at_range_scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "rv/core/error.hpp"
#include "rv/sim/gauss_legendre.hpp"
#include "rv/sim/ground_materials.hpp"
#include "rv/spectral/spectral_library.hpp"

namespace rv::sim {
namespace {

constexpr std::size_t kMaxComponents = 64;
constexpr double kKoschmiederContrast = 3.912;  // −ln(0.02)

const spectral::Spectrum& ground_material(const std::string& name) {
  for (const auto& material : builtin_ground_materials()) {
    if (material.name() == name)
      return material;
  }
  throw Error("the built-in ground materials have no '" + name + "'");
}

// A board of three columns — grass, dry soil, gravel, left to right — standing on the
// ground: three surfaces of distinct radiance in every band, so that the near and the far
// board give the aerial-perspective fit three pairs (one pair cannot fix τ and L_path).
// Each stands on a pad of grass 25 m in radius: the ground beyond it sends a vertical face at
// 0.5–0.75 m height about 4δ/π ≈ 2–3 % of the ground's share of its irradiance (δ = atan(h/r),
// the band of depressions the far ground fills, cosine-weighted over the face's lower
// quarter-sphere), so the texture's ±3 % leaves the two boards' irradiances equal to ~0.1 %.
VerticalTarget feature_board(const std::string& name, double east_m, double north_m,
                             double column_width_m, double height_m) {
  return {.name = name,
          .east_m = east_m,
          .north_m = north_m,
          .bottom_above_ground_m = 0.0,
          .width_m = 3.0 * column_width_m,
          .height_m = height_m,
          .columns = 3,
          .rows = 1,
          .reflectances = {ground_material("grass"), ground_material("dry_soil"),
                           ground_material("gravel")},
          .pad_radius_m = 25.0,
          .pad_material = "grass"};
}

void check(const VerticalTarget& t, std::size_t index) {
  const std::string field = "targets[" + std::to_string(index) + "] (" + t.name + ")";
  const bool finite = std::isfinite(t.east_m) && std::isfinite(t.north_m) &&
                      std::isfinite(t.bottom_above_ground_m) && std::isfinite(t.width_m) &&
                      std::isfinite(t.height_m);
  if (!finite || !(t.width_m > 0.0) || !(t.height_m > 0.0) || t.bottom_above_ground_m < 0.0 ||
      t.columns < 1 || t.rows < 1 ||
      t.reflectances.size() != static_cast<std::size_t>(t.columns * t.rows) ||
      std::hypot(t.east_m, t.north_m) < 1.0 || !std::isfinite(t.pad_radius_m) ||
      t.pad_radius_m < 0.0 || (t.pad_radius_m > 0.0 && t.pad_material.empty())) {
    throw Error({.field = field,
                 .expected = "finite size > 0, ≥ 1 m from the rig, one reflectance per patch, "
                             "a pad radius ≥ 0 m with a material"},
                "invalid at-range target");
  }
}

}  // namespace

AtRangeConfig default_at_range_layout() {
  // Both boards stand on one bearing, 0.596° west of north (east/north = −0.0104), so that
  // their faces point the same way and see the same sky, sun and horizon: the fit assumes
  // that a pair's two surfaces differ only by the air between them. The textured ground
  // lights each face too and varies by ±3 % from place to place (with the capture's seed),
  // so each board stands on a grass pad (feature_board); the composite suite checks that the
  // two faces' irradiances agree. Seen from the rig (eye 1.5 m above the ground) the near
  // board (1.5 × 1.0 m) spans elevations −0.70° to −0.23°, the far one (6 × 1.5 m) −0.072°
  // to 0°, so neither hides the other, and the ColorChecker (0.44° to 0.71° east) hides
  // neither.
  constexpr double kBearing = -0.0104;  // east / north
  AtRangeConfig config;
  config.targets.push_back(feature_board("feature-board-near", kBearing * 123.5, 123.5, 0.5, 1.0));
  config.targets.push_back(feature_board("feature-board-far", kBearing * 1195.0, 1195.0, 2.0, 1.5));
  VerticalTarget chart{.name = "colorchecker",
                       .east_m = 0.6,
                       .north_m = 60.0,
                       .bottom_above_ground_m = 1.0,
                       .width_m = 0.28,
                       .height_m = 0.20,
                       .columns = 6,
                       .rows = 4,
                       .reflectances = {},
                       .pad_radius_m = 0.0,
                       .pad_material = {}};
  chart.reflectances = spectral::load_spectra("colorchecker-ohta");
  config.targets.push_back(std::move(chart));
  return config;
}

AtRangeScene::AtRangeScene(const World& world, AtRangeConfig config)
    : world_(world), config_(std::move(config)) {
  if (!std::isfinite(config_.visibility_m) || !(config_.visibility_m > 0.0)) {
    throw Error({.field = "visibility_m", .expected = "a finite visibility > 0 m"},
                "invalid at-range atmosphere");
  }
  spectra_ = world_.component_spectra();
  const double ground_z = -world_.config().rig_height_m;
  const auto& grid = world_.wavelengths_nm();
  // Every target's geometry and pad first: a face's irradiance sees every pad.
  std::size_t next_component = spectra_.size();
  for (std::size_t i = 0; i < config_.targets.size(); ++i) {
    const auto& t = config_.targets[i];
    check(t, i);
    PreparedTarget p;
    p.bottom_centre_m = {t.east_m, t.north_m, ground_z + t.bottom_above_ground_m};
    p.normal = normalized(Vec3{-t.east_m, -t.north_m, 0.0});
    p.tangent = Vec3{-p.normal.y, p.normal.x, 0.0};  // rig's right when it looks at the target
    p.first_component = next_component;
    next_component += t.reflectances.size();
    if (t.pad_radius_m > 0.0) {
      ground_material(t.pad_material);  // a built-in material, or an error naming it
      const auto& names = world_.component_names();
      const auto found = std::find(names.begin(), names.end(), "ground_" + t.pad_material);
      // A world with a uniform ground has no texture to replace: the pad changes nothing.
      if (found != names.end())
        p.pad_component = static_cast<std::size_t>(found - names.begin());
    }
    prepared_.push_back(p);
  }
  for (std::size_t i = 0; i < config_.targets.size(); ++i) {
    const auto& t = config_.targets[i];
    irradiance_.push_back(compute_face_irradiance(prepared_[i]));
    const auto& e = irradiance_.back();
    for (const auto& reflectance : t.reflectances) {
      // Lambertian face: L = ρ E / π (Nicodemus et al., NBS Monograph 160, 1977).
      std::vector<double> values;
      for (std::size_t k = 0; k < grid.size(); ++k) {
        values.push_back(reflectance.value_at(grid[k]) * e.values()[k] / std::numbers::pi);
      }
      spectra_.emplace_back(t.name + "/" + reflectance.name(), grid, std::move(values),
                            "W m-2 sr-1 nm-1", "at-range scene");
    }
  }
  if (spectra_.size() > kMaxComponents) {
    throw Error({.field = "targets", .expected = "at most 64 components in all"},
                "too many at-range target patches");
  }
}

spectral::Spectrum AtRangeScene::compute_face_irradiance(const PreparedTarget& target) const {
  // E(λ) = ∫ L(d) (d·n) dω over the face's hemisphere: Gauss–Legendre in μ = d·n (exact for a
  // uniform field) × the midpoint rule in azimuth; the sun disk is left to the analytic
  // direct-beam term E_dn max(0, s·n), so the quadrature skips the sun components.
  const Vec3 centre = target.bottom_centre_m + Vec3{0.0, 0.0, 0.5};
  const Vec3 up{0.0, 0.0, 1.0};
  const auto rule = gauss_legendre_unit_interval(24);
  const std::size_t azimuths = 72;
  const std::size_t n = world_.component_count();
  std::vector<double> accumulated(n, 0.0);
  std::array<float, kMaxComponents> w{};
  for (std::size_t q = 0; q < rule.nodes.size(); ++q) {
    const double mu = rule.nodes[q];
    const double sin_theta = std::sqrt(std::max(0.0, 1.0 - mu * mu));
    for (std::size_t a = 0; a < azimuths; ++a) {
      const double phi =
          2.0 * std::numbers::pi * (static_cast<double>(a) + 0.5) / static_cast<double>(azimuths);
      const Vec3 d =
          mu * target.normal + sin_theta * (std::cos(phi) * target.tangent + std::sin(phi) * up);
      world_weights(centre, d, std::span<float>(w.data(), n));
      // dω = dμ dφ; ∫ μ dω with weights summing to 1 on μ ∈ (0, 1) and 2π in azimuth.
      const double factor =
          mu * rule.weights[q] * 2.0 * std::numbers::pi / static_cast<double>(azimuths);
      for (std::size_t i = 0; i < n; ++i) {
        if (world_.component_names()[i].rfind("sun_mu", 0) == 0)
          continue;
        accumulated[i] += factor * static_cast<double>(w[i]);
      }
    }
  }
  const auto& grid = world_.wavelengths_nm();
  const auto direct = world_.direct_normal_irradiance();
  const double cos_sun = std::max(0.0, dot(world_.sun_direction_enu(), target.normal));
  std::vector<double> values(grid.size(), 0.0);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      values[k] += accumulated[i] * world_.component_spectra()[i].values()[k];
    }
    values[k] += direct.value_at(grid[k]) * cos_sun;
  }
  return spectral::Spectrum("face_irradiance", grid, std::move(values), "W m-2 nm-1",
                            "at-range scene");
}

void AtRangeScene::horizon_weights(const Vec3& origin_m, const Vec3& unit_direction,
                                   std::span<float> out) const {
  // The sky just above the horizon in the ray's azimuth: the radiance the haze scatters
  // towards the rig along a horizontal path (Koschmieder's L_h).
  const Vec3& d = unit_direction;
  const Vec3 horizontal = normalized(Vec3{d.x, d.y, 1e-4 * std::max(1e-9, std::hypot(d.x, d.y))});
  world_.weights(origin_m, horizontal, out);
}

spectral::Spectrum AtRangeScene::horizon_radiance(const Vec3& origin_m,
                                                  const Vec3& view_direction) const {
  const std::size_t n = world_.component_count();
  std::array<float, kMaxComponents> w{};
  horizon_weights(origin_m, normalized(view_direction), std::span<float>(w.data(), n));
  const auto& grid = world_.wavelengths_nm();
  std::vector<double> values(grid.size(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& phi = world_.component_spectra()[i].values();
    for (std::size_t k = 0; k < grid.size(); ++k)
      values[k] += static_cast<double>(w[i]) * phi[k];
  }
  return spectral::Spectrum("horizon_radiance", grid, std::move(values), "W m-2 sr-1 nm-1",
                            "at-range scene");
}

void AtRangeScene::world_weights(const Vec3& origin_m, const Vec3& unit_direction,
                                 std::span<float> out) const {
  const Vec3& d = unit_direction;
  if (d.z < 0.0) {
    // The ground plane z = −rig_height_m, as World::trace meets it.
    const double t = (origin_m.z + world_.config().rig_height_m) / -d.z;
    const double x = origin_m.x + t * d.x;
    const double y = origin_m.y + t * d.y;
    for (std::size_t i = 0; i < prepared_.size(); ++i) {
      const auto& target = config_.targets[i];
      if (!prepared_[i].pad_component ||
          std::hypot(x - target.east_m, y - target.north_m) >= target.pad_radius_m) {
        continue;
      }
      std::fill(out.begin(), out.end(), 0.0f);
      out[*prepared_[i].pad_component] = 1.0f;
      return;
    }
  }
  world_.weights(origin_m, d, out);
}

Vec3 AtRangeScene::face_centre_m(std::size_t target) const {
  const auto& t = config_.targets.at(target);
  return prepared_.at(target).bottom_centre_m + Vec3{0.0, 0.0, 0.5 * t.height_m};
}

double AtRangeScene::transmittance(double distance_m) const noexcept {
  return std::exp(-kKoschmiederContrast * distance_m / config_.visibility_m);
}

void AtRangeScene::weights(const Vec3& origin_m, const Vec3& view_direction,
                           std::span<float> out) const {
  const std::size_t n = world_.component_count();
  std::fill(out.begin(), out.end(), 0.0f);
  const Vec3 d = normalized(view_direction);
  // The nearest target face the ray meets, if any.
  double nearest = std::numeric_limits<double>::infinity();
  std::size_t hit_component = 0;
  for (std::size_t i = 0; i < prepared_.size(); ++i) {
    const auto& p = prepared_[i];
    const auto& t = config_.targets[i];
    const double facing = dot(d, p.normal);
    if (facing >= 0.0)
      continue;  // seen from behind or edge-on
    const double s = dot(p.bottom_centre_m - origin_m, p.normal) / facing;
    if (!(s > 0.0) || s >= nearest)
      continue;
    const Vec3 local = origin_m + s * d - p.bottom_centre_m;
    const double across = dot(local, p.tangent) + 0.5 * t.width_m;
    const double up = local.z;
    if (across < 0.0 || across >= t.width_m || up < 0.0 || up >= t.height_m)
      continue;
    const auto column = static_cast<std::size_t>(across / t.width_m * t.columns);
    const auto row = static_cast<std::size_t>((t.height_m - up) / t.height_m * t.rows);
    nearest = s;
    hit_component = p.first_component +
                    std::min<std::size_t>(row, static_cast<std::size_t>(t.rows - 1)) *
                        static_cast<std::size_t>(t.columns) +
                    std::min<std::size_t>(column, static_cast<std::size_t>(t.columns - 1));
  }
  const double ground_distance = d.z < 0.0 ? (origin_m.z + world_.config().rig_height_m) / -d.z
                                           : std::numeric_limits<double>::infinity();
  if (!std::isfinite(nearest) && !std::isfinite(ground_distance)) {
    world_.weights(origin_m, d, out.first(n));  // sky: already seen through the atmosphere
    return;
  }
  std::array<float, kMaxComponents> horizon{};
  horizon_weights(origin_m, d, std::span<float>(horizon.data(), n));
  double distance = 0.0;
  if (nearest < ground_distance) {
    distance = nearest;
    out[hit_component] = 1.0f;
  } else {
    distance = ground_distance;
    world_weights(origin_m, d, out.first(n));
  }
  const double tau = transmittance(distance);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = static_cast<float>(tau * static_cast<double>(out[i]));
  for (std::size_t i = 0; i < n; ++i) {
    out[i] += static_cast<float>((1.0 - tau) * static_cast<double>(horizon[i]));
  }
}

nlohmann::json AtRangeScene::truth_json() const {
  nlohmann::json targets = nlohmann::json::array();
  for (std::size_t i = 0; i < config_.targets.size(); ++i) {
    const auto& t = config_.targets[i];
    const auto& p = prepared_[i];
    const double range = std::hypot(t.east_m, t.north_m);
    // Seen from the rig origin, where the at-range camera stands (virtual_rig.cpp): the
    // slant distance to the face's centre and the horizon radiance in its direction, the
    // same weights weights() mixes in, so that a check can form τ = e^{−3.912 Δs / V} and
    // L_path = L_h (1 − τ) per band.
    const Vec3 centre = face_centre_m(i);
    const double slant_range = norm(centre);
    const auto horizon = horizon_radiance(Vec3{0.0, 0.0, 0.0}, centre);
    nlohmann::json patches = nlohmann::json::array();
    for (std::size_t k = 0; k < t.reflectances.size(); ++k) {
      patches.push_back({{"name", t.reflectances[k].name()},
                         {"radiance_w_m2_sr_nm", spectra_[p.first_component + k].values()}});
    }
    targets.push_back(
        {{"name", t.name},
         {"bottom_centre_enu_m", {p.bottom_centre_m.x, p.bottom_centre_m.y, p.bottom_centre_m.z}},
         {"width_m", t.width_m},
         {"height_m", t.height_m},
         {"columns", t.columns},
         {"rows", t.rows},
         {"range_m", range},
         {"transmittance", transmittance(range)},
         {"face_centre_enu_m", {centre.x, centre.y, centre.z}},
         {"slant_range_m", slant_range},
         {"transmittance_at_slant_range", transmittance(slant_range)},
         {"horizon_radiance_w_m2_sr_nm", horizon.values()},
         {"face_irradiance_w_m2_nm", irradiance_[i].values()},
         {"patches", patches}});
  }
  return {{"schema", "rv.sim.at-range/1"},
          {"atmosphere",
           {{"model", "Koschmieder, spectrally flat extinction"},
            {"visibility_m", config_.visibility_m},
            {"extinction_per_m", kKoschmiederContrast / config_.visibility_m}}},
          {"wavelength_nm", world_.wavelengths_nm()},
          {"targets", targets}};
}

}  // namespace rv::sim
