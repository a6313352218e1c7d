#pragma once
// The virtual rig's ground-truth world: the spectral radiance arriving at a point from every
// direction — sun disk (limb-darkened), CIE general sky with its aureole, a textured
// Lambertian ground plane — built so that it shares no model with the pipeline it validates
// (DESIGN.md, "Honest validation"; docs/reference/virtual-rig-world.md).
//
// For speed the radiance is a sum of a few spectral components with per-ray weights,
//   L(origin, direction, λ) = Σ_i w_i(origin, direction) Φ_i(λ),
// so a ray tracer accumulates the weights (floats, no allocation, no spectral loop) and
// multiplies by the spectra once per pixel. Components, in order:
//   cie_general: sun_mu0 … sun_mu5 (Φ = I_c(λ) A_k(λ), w = μ^k inside the disk, Neckel 2005),
//                sky (background, w = its part of the CIE relative luminance),
//                sky_aureole (circumsolar part, the direct sun's colour),
//                ground_dry_soil, ground_grass, ground_gravel (w = texture weights)
//                or ground (uniform reflectance);
//   uniform:     sky (w = 1 for z ≥ 0), then the ground components.
// Directions are unit vectors in the rig's ENU frame (x east, y north, z up); origins are
// metres from the rig origin, which stands rig_height_m above the ground plane.
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/core/vec3.hpp"
#include "rv/sim/cie_sky.hpp"
#include "rv/sim/ground_texture.hpp"
#include "rv/sim/limb_darkening.hpp"
#include "rv/sim/world_config.hpp"
#include "rv/spectral/spectrum.hpp"

namespace rv::sim {

class World {
 public:
  // Validates the configuration (rv::Error naming the field) and precomputes every spectrum.
  explicit World(const WorldConfig& config);

  std::size_t component_count() const noexcept { return names_.size(); }
  const std::vector<std::string>& component_names() const noexcept { return names_; }
  // Φ_i(λ), W m⁻² sr⁻¹ nm⁻¹ per unit weight, on the world's wavelength grid.
  const std::vector<spectral::Spectrum>& component_spectra() const noexcept { return spectra_; }
  std::optional<std::size_t> component_index(std::string_view name) const;

  // Weights of the components for the radiance arriving at origin_m from the scene seen along
  // view_direction. out.size() must equal component_count(). Non-unit directions are
  // normalised; a zero or non-finite direction, a non-finite origin or an origin on or below
  // the ground plane is an rv::Error.
  void weights(const Vec3& origin_m, const Vec3& view_direction, std::span<float> out) const;

  // The same radiance evaluated directly from the underlying models (not from the
  // components), W m⁻² sr⁻¹ nm⁻¹; piecewise linear in λ between grid knots like the
  // components. rv::Error outside the grid.
  double spectral_radiance(const Vec3& origin_m, const Vec3& view_direction,
                           double wavelength_nm) const;

  spectral::Spectrum direct_normal_irradiance() const;  // W m⁻² nm⁻¹, 0 below the horizon
  spectral::Spectrum diffuse_horizontal_irradiance() const;  // sky only
  spectral::Spectrum global_horizontal_irradiance() const;   // direct × sin h + diffuse

  double sun_disk_solid_angle_sr() const noexcept { return disk_solid_angle_sr_; }
  double sun_angular_radius_rad() const noexcept { return sun_radius_rad_; }
  const Vec3& sun_direction_enu() const noexcept { return sun_direction_; }
  double sun_elevation_deg() const noexcept { return sun_elevation_deg_; }
  const std::vector<double>& wavelengths_nm() const noexcept { return grid_nm_; }
  const WorldConfig& config() const noexcept { return config_; }

  // Everything a check needs to know about this world (config, sun, sky scale, integrated
  // irradiances, every component spectrum, model references); all numbers finite.
  nlohmann::json truth_json() const;

 private:
  struct Geometry {
    Vec3 direction;  // unit
    bool hits_ground = false;
    double ground_x_m = 0.0;  // hit point on the ground plane, ENU from the rig origin
    double ground_y_m = 0.0;
  };
  Geometry trace(const Vec3& origin_m, const Vec3& view_direction) const;
  double sun_mu(const Vec3& unit_direction) const noexcept;  // −1 outside the disk
  // {background, circumsolar} parts of the CIE relative luminance L/L_z (z ≥ 0).
  std::array<double, 2> sky_parts(const Vec3& unit_direction) const noexcept;
  double radiance_at_knot(const Geometry& g, std::size_t k) const;
  void build_components();
  std::vector<double> mean_ground_albedo() const;             // on the grid
  std::vector<double> two_stream_diffuse_horizontal() const;  // W m⁻² nm⁻¹ on the grid

  WorldConfig config_;
  std::vector<double> grid_nm_;

  // Sun.
  Vec3 sun_direction_;
  double sun_elevation_deg_ = 0.0;
  bool sun_has_beam_ = false;  // elevation ≥ 0 and SkyKind::cie_general
  double air_mass_ = 0.0;      // Kasten–Young at min(zenith, 90°)
  double sun_radius_rad_ = 0.0;
  double sin_sun_radius_ = 0.0;
  double disk_solid_angle_sr_ = 0.0;
  std::vector<double> extraterrestrial_;  // at the distance, box-averaged to the grid
  std::vector<double> transmittance_;
  std::vector<double> direct_normal_;
  std::vector<double> sun_centre_radiance_;  // I(λ, μ = 1)

  // Sky.
  CieSkyParameters cie_{};
  Vec3 sky_sun_direction_;                // the sun, put on the horizon when below it
  double sky_normalisation_ = 1.0;        // 1 / (f(Z_s) φ(0))
  double background_integral_sr_ = 0.0;   // ∫ g_bg cos Z dω
  double circumsolar_integral_sr_ = 0.0;  // ∫ g_aur cos Z dω
  double quadrature_relative_change_ = 0.0;
  double diffuse_illuminance_lx_ = 0.0;
  double zenith_luminance_cd_m2_ = 0.0;           // the multiplier of the unit-luminance colours
  double zenith_luminance_reported_cd_m2_ = 0.0;  // the sky's luminance at the zenith
  std::vector<double> sky_background_;            // per unit zenith luminance (cd m⁻²)
  std::vector<double> sky_circumsolar_;
  std::vector<double> uniform_sky_;
  std::vector<double> diffuse_horizontal_;
  std::vector<double> global_horizontal_;

  // Ground.
  GroundTexture texture_;
  std::vector<spectral::Spectrum> ground_materials_;  // one if uniform

  // Components.
  std::vector<std::string> names_;
  std::vector<spectral::Spectrum> spectra_;
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t sun_first_ = kNone;
  std::size_t sky_index_ = kNone;
  std::size_t aureole_index_ = kNone;
  std::size_t ground_first_ = kNone;
};

}  // namespace rv::sim
