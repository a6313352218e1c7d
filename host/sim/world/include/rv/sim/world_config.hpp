#pragma once
// Configuration of the virtual rig's ground-truth world (see docs/reference/virtual-rig-world.md).
// Every field is checked by validate(); an out-of-range or non-finite value is an rv::Error
// naming the field (ErrorContext::field = the member's name).
#include <cstdint>
#include <optional>

#include "rv/core/vec3.hpp"
#include "rv/sim/atmosphere.hpp"
#include "rv/spectral/spectrum.hpp"

namespace rv::sim {

enum class SkyKind {
  cie_general,  // sun + CIE general sky + aureole (the default)
  uniform,      // a furnace: no sun, sky of radiance uniform_sky_radiance everywhere
};

// How the CIE sky's absolute level is set (it only gives relative luminance).
enum class SkyScale {
  ies_daylight,         // IES RP-21 (1984) diffuse horizontal illuminance for the sky type
  diffuse_illuminance,  // diffuse_horizontal_illuminance_lx, whatever the sun does
  diffuse_fraction,     // D / (D + B_h) = diffuse_fraction (B_h: direct horizontal)
  two_stream,           // per wavelength, the diffuse horizontal irradiance of the
                        // world's own atmosphere (Rayleigh + aerosol + ozone, ground
                        // albedo) by delta-Eddington (two_stream.hpp); the CIE type
                        // gives only the angular distribution. Twilight: ies_daylight.
};

struct WorldConfig {
  // Unit vector towards the sun's centre, ENU (x east, y north, z up); normalised on use,
  // must be finite and non-zero. Default: south, 45° elevation.
  Vec3 sun_direction_enu{0.0, -0.70710678118654752, 0.70710678118654752};
  double earth_sun_distance_au = 1.0;  // [0.95, 1.05]

  // Spectral grid of every component spectrum, nm: [360, 1100], step (0, 50].
  double wavelength_min_nm = 380.0;
  double wavelength_max_nm = 780.0;
  double wavelength_step_nm = 5.0;

  AtmosphereParameters atmosphere{};  // pressure [300, 1100] hPa, β [0, 1], α [0, 4],
                                      // ozone [0, 1000] DU

  SkyKind sky_kind = SkyKind::cie_general;
  int cie_sky_type = 12;  // 1 … 15
  SkyScale sky_scale = SkyScale::ies_daylight;
  double diffuse_horizontal_illuminance_lx = 15000.0;  // for diffuse_illuminance, [0, 2e5]
  double diffuse_fraction = 0.12;                      // for diffuse_fraction, [0, 0.95]
  // Background sky colour: direct solar spectrum × (λ / 550 nm)^−exponent, [0, 8].
  double sky_colour_exponent = 4.0;
  // For SkyKind::uniform (required there): W m⁻² sr⁻¹ nm⁻¹, ≥ 0, covering the grid.
  std::optional<spectral::Spectrum> uniform_sky_radiance{};

  double rig_height_m = 1.5;  // rig origin above the ground plane, (0, 1e4]
  std::uint64_t ground_seed = 1;
  double ground_texture_scale_m = 4.0;  // [1e-3, 1e6]
  // If set, a uniform Lambertian ground of this reflectance (in [0, 1], covering the grid)
  // instead of the textured built-in materials.
  std::optional<spectral::Spectrum> uniform_ground_reflectance{};
};

// Throws rv::Error naming the first bad field.
void validate(const WorldConfig& config);

const char* to_string(SkyKind kind);
const char* to_string(SkyScale scale);

}  // namespace rv::sim
