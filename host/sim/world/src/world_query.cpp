// World queries: the per-ray component weights (the ray tracer's hot path) and the direct
// evaluation of the same radiance from the underlying models.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "rv/core/error.hpp"
#include "rv/sim/world.hpp"

namespace rv::sim {
namespace {

// Rays within 1e-12 of the horizon would hit the ground beyond any texture detail; the hit
// distance is capped so that hit points stay finite.
constexpr double kMaxGroundDistanceM = 1e12;

std::string vector_text(const Vec3& v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

}  // namespace

World::Geometry World::trace(const Vec3& origin_m, const Vec3& view_direction) const {
  const double length = norm(view_direction);
  if (!std::isfinite(length) || !(length > 0.0)) {
    throw Error({.field = "view_direction",
                 .expected = "a finite, non-zero direction",
                 .got = vector_text(view_direction)},
                "cannot look up the world");
  }
  const double height_m = origin_m.z + config_.rig_height_m;
  if (!std::isfinite(origin_m.x) || !std::isfinite(origin_m.y) || !std::isfinite(origin_m.z) ||
      !(height_m > 0.0)) {
    throw Error({.field = "origin_m",
                 .expected = "a finite point above the ground plane",
                 .got = vector_text(origin_m)},
                "cannot look up the world");
  }
  Geometry g;
  g.direction = view_direction / length;
  if (g.direction.z < 0.0) {
    // Ground plane z = −rig_height_m: origin + t d with t = height / (−d_z).
    const double t = std::min(height_m / -g.direction.z, kMaxGroundDistanceM);
    g.hits_ground = true;
    g.ground_x_m = origin_m.x + t * g.direction.x;
    g.ground_y_m = origin_m.y + t * g.direction.y;
  }
  return g;
}

double World::sun_mu(const Vec3& d) const noexcept {
  if (!sun_has_beam_ || dot(d, sun_direction_) <= 0.0)
    return -1.0;
  // sin θ from the cross product keeps full precision at θ ~ 5e-3 rad, where acos(cos θ)
  // would lose half the digits.
  const double ratio = norm(cross(d, sun_direction_)) / sin_sun_radius_;
  if (ratio >= 1.0)
    return -1.0;
  return std::sqrt((1.0 - ratio) * (1.0 + ratio));
}

std::array<double, 2> World::sky_parts(const Vec3& d) const noexcept {
  const double cos_chi = dot(d, sky_sun_direction_);
  const double chi = std::atan2(norm(cross(d, sky_sun_direction_)), cos_chi);
  const double gradation = cie_gradation(cie_, d.z) * sky_normalisation_;
  const double circumsolar = cie_indicatrix_circumsolar(cie_, chi);
  const double background =
      1.0 - cie_.c * std::exp(cie_.d * std::numbers::pi / 2) + cie_.e * cos_chi * cos_chi;
  return {background * gradation, circumsolar * gradation};
}

void World::weights(const Vec3& origin_m, const Vec3& view_direction, std::span<float> out) const {
  if (out.size() != names_.size()) {
    throw Error({.field = "out",
                 .expected = std::to_string(names_.size()) + " weights",
                 .got = std::to_string(out.size())},
                "wrong weight buffer size");
  }
  std::fill(out.begin(), out.end(), 0.0f);
  const Geometry g = trace(origin_m, view_direction);
  if (g.hits_ground) {
    if (ground_materials_.size() == 1) {
      out[ground_first_] = 1.0f;
    } else {
      const auto w = texture_.material_weights(g.ground_x_m, g.ground_y_m);
      for (std::size_t m = 0; m < w.size(); ++m)
        out[ground_first_ + m] = static_cast<float>(w[m]);
    }
    return;
  }
  if (config_.sky_kind == SkyKind::uniform) {
    out[sky_index_] = 1.0f;
    return;
  }
  const auto parts = sky_parts(g.direction);
  out[sky_index_] = static_cast<float>(parts[0]);
  out[aureole_index_] = static_cast<float>(parts[1]);
  const double mu = sun_mu(g.direction);
  if (mu >= 0.0) {
    double power = 1.0;
    for (std::size_t j = 0; j < kLimbDarkeningTerms; ++j) {
      out[sun_first_ + j] = static_cast<float>(power);
      power *= mu;
    }
  }
}

double World::radiance_at_knot(const Geometry& g, std::size_t k) const {
  const double lambda = grid_nm_[k];
  if (g.hits_ground) {
    // Lambertian: L = ρ(x, λ) E_global(λ) / π, ρ mixed from the materials.
    double reflectance = 0.0;
    if (ground_materials_.size() == 1) {
      reflectance = ground_materials_[0].value_at(lambda);
    } else {
      const auto w = texture_.material_weights(g.ground_x_m, g.ground_y_m);
      for (std::size_t m = 0; m < w.size(); ++m) {
        reflectance += w[m] * ground_materials_[m].value_at(lambda);
      }
    }
    return reflectance * global_horizontal_[k] / std::numbers::pi;
  }
  if (config_.sky_kind == SkyKind::uniform)
    return uniform_sky_[k];
  // CIE relative luminance from the standard's formula, split into its circumsolar part.
  const Vec3& s = sky_sun_direction_;
  const double chi = std::atan2(norm(cross(g.direction, s)), dot(g.direction, s));
  const double zenith = std::acos(std::clamp(g.direction.z, -1.0, 1.0));
  const double relative =
      cie_relative_luminance(cie_, zenith, chi, std::acos(std::clamp(s.z, -1.0, 1.0)));
  const double circumsolar = cie_indicatrix_circumsolar(cie_, chi) *
                             cie_gradation(cie_, std::cos(zenith)) * sky_normalisation_;
  double radiance = zenith_luminance_cd_m2_ * ((relative - circumsolar) * sky_background_[k] +
                                               circumsolar * sky_circumsolar_[k]);
  const double mu = sun_mu(g.direction);
  if (mu >= 0.0)
    radiance += sun_centre_radiance_[k] * limb_darkening_profile(lambda, mu);
  return radiance;
}

double World::spectral_radiance(const Vec3& origin_m, const Vec3& view_direction,
                                double wavelength_nm) const {
  if (!std::isfinite(wavelength_nm) || wavelength_nm < grid_nm_.front() ||
      wavelength_nm > grid_nm_.back()) {
    throw Error(
        {.field = "wavelength_nm",
         .expected = "a wavelength on the world's grid " + std::to_string(grid_nm_.front()) + "–" +
                     std::to_string(grid_nm_.back()) + " nm",
         .got = std::to_string(wavelength_nm)},
        "wavelength outside the world's grid");
  }
  const Geometry g = trace(origin_m, view_direction);
  const auto upper = std::upper_bound(grid_nm_.begin(), grid_nm_.end(), wavelength_nm);
  const std::size_t k = std::min<std::size_t>(
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(upper - grid_nm_.begin() - 1, 0)),
      grid_nm_.size() - 2);
  const double t = (wavelength_nm - grid_nm_[k]) / (grid_nm_[k + 1] - grid_nm_[k]);
  const double lo = radiance_at_knot(g, k);
  const double hi = radiance_at_knot(g, k + 1);
  return lo + t * (hi - lo);
}

}  // namespace rv::sim
