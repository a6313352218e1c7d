// World construction: the sun's direct spectrum and disk, the sky's colour and absolute
// scale, the ground's irradiance, and the component spectra.
#include "rv/sim/world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"
#include "rv/sim/astm_g173.hpp"
#include "rv/sim/atmosphere.hpp"
#include "rv/sim/ground_materials.hpp"
#include "rv/sim/hemisphere_quadrature.hpp"
#include "rv/sim/two_stream.hpp"
#include "rv/spectral/spectral_library.hpp"

namespace rv::sim {
namespace {

constexpr double kLuminousEfficacyLmPerW = 683.0;  // K_m, CIE 15:2004 §7.3 (photopic)
constexpr std::size_t kPolarNodes = 96;
constexpr std::size_t kAzimuthNodes = 192;

const spectral::Spectrum& photopic_y_bar() {
  static const spectral::Spectrum y_bar = spectral::load_spectrum("cie1931-xyz/y_bar");
  return y_bar;
}

// Luminance (cd m⁻²) of a spectral radiance tabulated on the grid: K_m ∫ L ȳ dλ over the
// overlap of the grid and ȳ (the whole of ȳ's range for the default 380–780 nm grid).
double luminance(const std::vector<double>& grid, const std::vector<double>& values) {
  const spectral::Spectrum radiance("radiance", grid, values);
  const std::array<const spectral::Spectrum*, 2> factors{&radiance, &photopic_y_bar()};
  const auto range = spectral::common_range(factors);
  return kLuminousEfficacyLmPerW * spectral::integrate_product(factors, range.lo_nm, range.hi_nm);
}

// IES RP-21 (1984), "Recommended practice for the calculation of daylight availability",
// J. IES 13(4) 381–392: mean diffuse horizontal illuminance from the sky,
// E = A + B (sin h)^C klx, for clear (A 0.8, B 15.5, C 0.5), partly cloudy (0.3, 45.0, 1.0)
// and overcast (0.3, 21.0, 1.0) skies. Mapped onto the CIE types: 1–5 overcast, 6–10 partly
// cloudy, 11–15 clear. Below the horizon (twilight) the horizon value decays by 0.4 decades
// per degree (about 800 lx at sunset to 3 lx at −6°, the end of civil twilight).
double ies_diffuse_illuminance_lx(int cie_type, double elevation_deg) {
  double a = 0.8, b = 15.5, c = 0.5;
  if (cie_type <= 5) {
    a = 0.3, b = 21.0, c = 1.0;
  } else if (cie_type <= 10) {
    a = 0.3, b = 45.0, c = 1.0;
  }
  if (elevation_deg < 0.0)
    return 1000.0 * a * std::pow(10.0, 0.4 * elevation_deg);
  return 1000.0 * (a + b * std::pow(std::sin(elevation_deg / kDegreesPerRadian), c));
}

void require_finite(const std::vector<double>& values, const char* what) {
  for (const double v : values) {
    if (!std::isfinite(v))
      throw Error(std::string("world: ") + what + " is not finite");
  }
}

}  // namespace

World::World(const WorldConfig& config)
    : config_((validate(config), config)),
      texture_(config.ground_seed, config.ground_texture_scale_m) {
  grid_nm_ = spectral::uniform_grid_nm(config.wavelength_min_nm, config.wavelength_max_nm,
                                       config.wavelength_step_nm);
  const std::size_t n = grid_nm_.size();
  const bool cie = config.sky_kind == SkyKind::cie_general;

  // --- Sun: direction, disk, direct spectrum ---------------------------------------------
  sun_direction_ = normalized(config.sun_direction_enu);
  sun_elevation_deg_ = std::asin(std::clamp(sun_direction_.z, -1.0, 1.0)) * kDegreesPerRadian;
  sun_has_beam_ = cie && sun_elevation_deg_ >= 0.0;
  air_mass_ = kasten_young_air_mass(std::clamp(90.0 - sun_elevation_deg_, 0.0, 90.0));
  sun_radius_rad_ = rv::sim::sun_angular_radius_rad(config.earth_sun_distance_au);
  sin_sun_radius_ = std::sin(sun_radius_rad_);
  const double half = std::sin(0.5 * sun_radius_rad_);
  disk_solid_angle_sr_ = 4.0 * std::numbers::pi * half * half;  // 2π(1 − cos α)
  const auto moments = disk_mu_moments_sr(sun_radius_rad_);

  const auto& etr = astm_g173().extraterrestrial;
  const double inverse_d2 = 1.0 / (config.earth_sun_distance_au * config.earth_sun_distance_au);
  const double step = config.wavelength_step_nm;
  extraterrestrial_.resize(n);
  transmittance_.resize(n);
  direct_normal_.resize(n);
  sun_centre_radiance_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double lambda = grid_nm_[k];
    // Box average over one grid step, so the grid does not alias the Fraunhofer lines.
    extraterrestrial_[k] =
        etr.integral(lambda - 0.5 * step, lambda + 0.5 * step) / step * inverse_d2;
    transmittance_[k] = direct_transmittance(lambda, air_mass_, config.atmosphere);
    direct_normal_[k] = sun_has_beam_ ? extraterrestrial_[k] * transmittance_[k] : 0.0;
    // ∫_disk I dΩ = I(1) Σ A_k M_k = E_dn  ⇒  I(1) = E_dn / Σ A_k M_k.
    const auto a = neckel_limb_darkening(lambda);
    double disk_integral_sr = 0.0;
    for (std::size_t j = 0; j < kLimbDarkeningTerms; ++j)
      disk_integral_sr += a[j] * moments[j];
    sun_centre_radiance_[k] = direct_normal_[k] / disk_integral_sr;
  }

  if (config.uniform_ground_reflectance) {
    ground_materials_.push_back(config.uniform_ground_reflectance->renamed("uniform"));
  } else {
    ground_materials_ = builtin_ground_materials();
  }

  // --- Sky --------------------------------------------------------------------------------
  const HemisphereQuadrature quadrature(kPolarNodes, kAzimuthNodes);
  sky_background_.assign(n, 0.0);
  sky_circumsolar_.assign(n, 0.0);
  uniform_sky_.assign(n, 0.0);
  diffuse_horizontal_.assign(n, 0.0);
  if (cie) {
    cie_ = cie_standard_sky(config.cie_sky_type);
    // Below the horizon the luminance distribution keeps the sun on the horizon (the CIE
    // model is defined for Z_s ≤ 90°), at the sun's azimuth (north for a sun at the nadir).
    sky_sun_direction_ = sun_direction_;
    if (sky_sun_direction_.z < 0.0) {
      const Vec3 horizontal{sun_direction_.x, sun_direction_.y, 0.0};
      sky_sun_direction_ = norm(horizontal) > 1e-12 ? normalized(horizontal) : Vec3{0, 1, 0};
    }
    const double sun_zenith_rad = std::acos(std::clamp(sky_sun_direction_.z, -1.0, 1.0));
    sky_normalisation_ = 1.0 / (cie_indicatrix(cie_, sun_zenith_rad) * cie_gradation(cie_, 1.0));
    const auto integrate_parts = [&](const HemisphereQuadrature& q, double& background,
                                     double& circumsolar) {
      background = 0.0;
      circumsolar = 0.0;
      for (const auto& node : q.nodes()) {
        const auto parts = sky_parts(node.direction);
        background += node.weight * parts[0];
        circumsolar += node.weight * parts[1];
      }
    };
    integrate_parts(quadrature, background_integral_sr_, circumsolar_integral_sr_);
    double coarse_background = 0.0, coarse_circumsolar = 0.0;
    integrate_parts(HemisphereQuadrature(kPolarNodes / 2, kAzimuthNodes / 2), coarse_background,
                    coarse_circumsolar);
    const double total = background_integral_sr_ + circumsolar_integral_sr_;
    quadrature_relative_change_ = std::abs(coarse_background + coarse_circumsolar - total) / total;

    // Colours, each normalised to unit luminance: the aureole has the direct sun's colour,
    // the background the direct sun's × (λ / 550 nm)^−exponent (Rayleigh-like). Below the
    // horizon both use the horizon transmittance (air mass ≈ 38).
    std::vector<double> aureole(n), background(n);
    for (std::size_t k = 0; k < n; ++k) {
      aureole[k] = extraterrestrial_[k] * transmittance_[k];
      background[k] = aureole[k] * std::pow(grid_nm_[k] / 550.0, -config.sky_colour_exponent);
    }
    const double aureole_luminance = luminance(grid_nm_, aureole);
    const double background_luminance = luminance(grid_nm_, background);
    if (!(aureole_luminance > 0.0) || !(background_luminance > 0.0) ||
        !std::isfinite(aureole_luminance) || !std::isfinite(background_luminance)) {
      throw Error({.field = "atmosphere",
                   .expected = "a direct beam with a non-zero visible part",
                   .got = "zero luminance"},
                  "cannot set the sky colour");
    }
    for (std::size_t k = 0; k < n; ++k) {
      sky_circumsolar_[k] = aureole[k] / aureole_luminance;
      sky_background_[k] = background[k] / background_luminance;
    }

    // The two-stream scale needs a sun above the horizon (a beam entering the layer); it
    // starts from the IES level, which the per-wavelength factor below replaces (twilight
    // keeps it, with the colours above).
    const bool two_stream = config.sky_scale == SkyScale::two_stream && sun_elevation_deg_ >= 0.0;
    switch (config.sky_scale) {
      case SkyScale::two_stream:
      case SkyScale::ies_daylight:
        diffuse_illuminance_lx_ =
            ies_diffuse_illuminance_lx(config.cie_sky_type, sun_elevation_deg_);
        break;
      case SkyScale::diffuse_illuminance:
        diffuse_illuminance_lx_ = config.diffuse_horizontal_illuminance_lx;
        break;
      case SkyScale::diffuse_fraction: {
        // D / (D + B_h) = k  ⇒  D = B_h k / (1 − k); no direct beam, no sky.
        const double direct_horizontal_lx =
            luminance(grid_nm_, direct_normal_) * std::max(sun_direction_.z, 0.0);
        diffuse_illuminance_lx_ =
            direct_horizontal_lx * config.diffuse_fraction / (1.0 - config.diffuse_fraction);
        break;
      }
    }
    zenith_luminance_cd_m2_ = diffuse_illuminance_lx_ / total;
    if (two_stream) {
      // Each wavelength scaled so that the sky's diffuse horizontal irradiance is the
      // layer's: the background keeps its bluer colour and the aureole its sun-like one, both
      // tilted by the same smooth factor D_2s(λ) / D_parametric(λ). The luminance pattern
      // stays CIE's as far as that factor is flat across ȳ; the true zenith luminance is
      // reported.
      const std::vector<double> diffuse = two_stream_diffuse_horizontal();
      for (std::size_t k = 0; k < n; ++k) {
        const double parametric =
            zenith_luminance_cd_m2_ * (background_integral_sr_ * sky_background_[k] +
                                       circumsolar_integral_sr_ * sky_circumsolar_[k]);
        const double factor = parametric > 0.0 ? diffuse[k] / parametric : 0.0;
        sky_background_[k] *= factor;
        sky_circumsolar_[k] *= factor;
      }
      diffuse_illuminance_lx_ = luminance(grid_nm_, diffuse);
    }
    {
      const auto zenith = sky_parts({0.0, 0.0, 1.0});
      zenith_luminance_reported_cd_m2_ =
          zenith_luminance_cd_m2_ * (zenith[0] * luminance(grid_nm_, sky_background_) +
                                     zenith[1] * luminance(grid_nm_, sky_circumsolar_));
    }
    for (std::size_t k = 0; k < n; ++k) {
      diffuse_horizontal_[k] =
          zenith_luminance_cd_m2_ * (background_integral_sr_ * sky_background_[k] +
                                     circumsolar_integral_sr_ * sky_circumsolar_[k]);
    }
  } else {
    const double hemisphere_sr = quadrature.integrate([](const Vec3&) { return 1.0; });  // π
    for (std::size_t k = 0; k < n; ++k) {
      uniform_sky_[k] = config.uniform_sky_radiance->value_at(grid_nm_[k]);
      diffuse_horizontal_[k] = hemisphere_sr * uniform_sky_[k];
    }
  }

  // --- Ground -----------------------------------------------------------------------------
  global_horizontal_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    global_horizontal_[k] =
        direct_normal_[k] * std::max(sun_direction_.z, 0.0) + diffuse_horizontal_[k];
  }
  require_finite(direct_normal_, "the direct-normal irradiance");
  require_finite(sun_centre_radiance_, "the sun's centre radiance");
  require_finite(diffuse_horizontal_, "the diffuse horizontal irradiance");
  require_finite(global_horizontal_, "the global horizontal irradiance");
  if (!std::isfinite(zenith_luminance_cd_m2_) || !std::isfinite(quadrature_relative_change_)) {
    throw Error("world: the sky's zenith luminance is not finite");
  }
  build_components();
}

std::vector<double> World::mean_ground_albedo() const {
  const std::size_t n = grid_nm_.size();
  std::vector<double> albedo(n, 0.0);
  if (config_.uniform_ground_reflectance) {
    for (std::size_t k = 0; k < n; ++k)
      albedo[k] = ground_materials_[0].value_at(grid_nm_[k]);
    return albedo;
  }
  // The texture's mean material weights over a 1 km square (64 × 64 samples at a pitch that
  // is no multiple of the lattice): the regional albedo the sky sees, not the rig's patch.
  std::array<double, kGroundMaterialCount> mean{};
  constexpr int kSamples = 64;
  constexpr double kPitchM = 15.7;
  for (int i = 0; i < kSamples; ++i) {
    for (int j = 0; j < kSamples; ++j) {
      const auto w = texture_.material_weights(kPitchM * (i - kSamples / 2) + 0.31,
                                               kPitchM * (j - kSamples / 2) + 0.77);
      for (std::size_t m = 0; m < kGroundMaterialCount; ++m)
        mean[m] += w[m];
    }
  }
  for (std::size_t m = 0; m < kGroundMaterialCount; ++m)
    mean[m] /= kSamples * kSamples;
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t m = 0; m < kGroundMaterialCount; ++m) {
      albedo[k] += mean[m] * ground_materials_[m].value_at(grid_nm_[k]);
    }
  }
  return albedo;
}

std::vector<double> World::two_stream_diffuse_horizontal() const {
  // Ozone lies above the scattering layer (its column peaks near 22 km): it dims the beam
  // entering the layer, and the diffuse light made below it does not cross it again. The
  // layer holds Rayleigh and aerosol; 1/μ0 is the Kasten–Young air mass (pseudo-spherical),
  // so its beam at the surface is the world's direct beam.
  const auto& atm = config_.atmosphere;
  const std::vector<double> albedo = mean_ground_albedo();
  const double mu0 = std::min(1.0, 1.0 / air_mass_);  // Kasten–Young gives 0.9997 overhead
  std::vector<double> diffuse(grid_nm_.size());
  for (std::size_t k = 0; k < grid_nm_.size(); ++k) {
    const double lambda = grid_nm_[k];
    const ScatteringLayer layer =
        mixed_layer(rayleigh_optical_depth(lambda, atm.pressure_hpa),
                    aerosol_optical_depth(lambda, atm.angstrom_beta, atm.angstrom_alpha),
                    atm.aerosol_single_scattering_albedo, atm.aerosol_asymmetry);
    const TwoStreamFluxes fluxes = delta_eddington(layer, mu0, std::clamp(albedo[k], 0.0, 1.0));
    const double above_layer =
        extraterrestrial_[k] *
        std::exp(-air_mass_ * ozone_optical_depth(lambda, atm.ozone_column_du));
    diffuse[k] = above_layer * fluxes.diffuse_down_surface;
  }
  return diffuse;
}

void World::build_components() {
  const std::size_t n = grid_nm_.size();
  const std::string unit = "W m-2 sr-1 nm-1";
  const auto add = [&](std::string name, std::vector<double> values) {
    names_.push_back(name);
    spectra_.emplace_back(std::move(name), grid_nm_, std::move(values), unit, "virtual rig world");
  };
  if (config_.sky_kind == SkyKind::cie_general) {
    sun_first_ = names_.size();
    std::vector<LimbDarkeningCoefficients> a(n);
    for (std::size_t k = 0; k < n; ++k)
      a[k] = neckel_limb_darkening(grid_nm_[k]);
    for (std::size_t j = 0; j < kLimbDarkeningTerms; ++j) {
      std::vector<double> values(n);
      for (std::size_t k = 0; k < n; ++k)
        values[k] = sun_centre_radiance_[k] * a[k][j];
      add("sun_mu" + std::to_string(j), std::move(values));
    }
    sky_index_ = names_.size();
    std::vector<double> background(n), circumsolar(n);
    for (std::size_t k = 0; k < n; ++k) {
      background[k] = zenith_luminance_cd_m2_ * sky_background_[k];
      circumsolar[k] = zenith_luminance_cd_m2_ * sky_circumsolar_[k];
    }
    add("sky", std::move(background));
    aureole_index_ = names_.size();
    add("sky_aureole", std::move(circumsolar));
  } else {
    sky_index_ = names_.size();
    add("sky", uniform_sky_);
  }
  ground_first_ = names_.size();
  for (const auto& material : ground_materials_) {
    std::vector<double> values(n);
    for (std::size_t k = 0; k < n; ++k) {
      values[k] = material.value_at(grid_nm_[k]) * global_horizontal_[k] / std::numbers::pi;
    }
    add(material.name() == "uniform" ? "ground" : "ground_" + material.name(), std::move(values));
  }
}

std::optional<std::size_t> World::component_index(std::string_view name) const {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name)
      return i;
  }
  return std::nullopt;
}

spectral::Spectrum World::direct_normal_irradiance() const {
  return {"direct_normal_irradiance", grid_nm_, direct_normal_, "W m-2 nm-1", "virtual rig world"};
}

spectral::Spectrum World::diffuse_horizontal_irradiance() const {
  return {"diffuse_horizontal_irradiance", grid_nm_, diffuse_horizontal_, "W m-2 nm-1",
          "virtual rig world"};
}

spectral::Spectrum World::global_horizontal_irradiance() const {
  return {"global_horizontal_irradiance", grid_nm_, global_horizontal_, "W m-2 nm-1",
          "virtual rig world"};
}

}  // namespace rv::sim
