#include "rv/sim/world_config.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "rv/core/error.hpp"

namespace rv::sim {
namespace {

std::string text(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

void require_range(const char* field, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    throw Error({.field = field,
                 .expected = "a finite value in [" + text(lo) + ", " + text(hi) + "]",
                 .got = text(value)},
                "bad world configuration");
  }
}

void require_spectrum(const char* field, const spectral::Spectrum& s, const WorldConfig& c,
                      double max_value) {
  if (s.min_nm() > c.wavelength_min_nm || s.max_nm() < c.wavelength_max_nm) {
    throw Error({.field = field,
                 .expected = "a spectrum covering the grid " + text(c.wavelength_min_nm) + "–" +
                             text(c.wavelength_max_nm) + " nm",
                 .got = text(s.min_nm()) + "–" + text(s.max_nm()) + " nm"},
                "bad world configuration");
  }
  for (const double v : s.values()) {
    if (v < 0.0 || v > max_value) {
      throw Error(
          {.field = field, .expected = "values in [0, " + text(max_value) + "]", .got = text(v)},
          "bad world configuration");
    }
  }
}

}  // namespace

void validate(const WorldConfig& c) {
  const Vec3& s = c.sun_direction_enu;
  if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.z) || !(norm(s) > 1e-12)) {
    throw Error({.field = "sun_direction_enu",
                 .expected = "a finite, non-zero direction",
                 .got = "(" + text(s.x) + ", " + text(s.y) + ", " + text(s.z) + ")"},
                "bad world configuration");
  }
  require_range("earth_sun_distance_au", c.earth_sun_distance_au, 0.95, 1.05);
  require_range("wavelength_min_nm", c.wavelength_min_nm, 360.0, 1100.0);
  require_range("wavelength_max_nm", c.wavelength_max_nm, 360.0, 1100.0);
  require_range("wavelength_step_nm", c.wavelength_step_nm, 1e-3, 50.0);
  if (!(c.wavelength_max_nm >= c.wavelength_min_nm + c.wavelength_step_nm)) {
    throw Error({.field = "wavelength_max_nm",
                 .expected = ">= wavelength_min_nm + wavelength_step_nm (two grid points)",
                 .got = text(c.wavelength_max_nm)},
                "bad world configuration");
  }
  if ((c.wavelength_max_nm - c.wavelength_min_nm) / c.wavelength_step_nm > 1e5) {
    throw Error({.field = "wavelength_step_nm",
                 .expected = "at most 1e5 grid intervals",
                 .got = text(c.wavelength_step_nm)},
                "bad world configuration");
  }
  require_range("atmosphere.pressure_hpa", c.atmosphere.pressure_hpa, 300.0, 1100.0);
  require_range("atmosphere.angstrom_beta", c.atmosphere.angstrom_beta, 0.0, 1.0);
  require_range("atmosphere.angstrom_alpha", c.atmosphere.angstrom_alpha, 0.0, 4.0);
  require_range("atmosphere.ozone_column_du", c.atmosphere.ozone_column_du, 0.0, 1000.0);
  require_range("atmosphere.aerosol_single_scattering_albedo",
                c.atmosphere.aerosol_single_scattering_albedo, 0.0, 1.0);
  require_range("atmosphere.aerosol_asymmetry", c.atmosphere.aerosol_asymmetry, 0.0, 0.95);
  if (c.cie_sky_type < 1 || c.cie_sky_type > 15) {
    throw Error({.field = "cie_sky_type",
                 .expected = "a CIE standard sky type 1 to 15",
                 .got = std::to_string(c.cie_sky_type)},
                "bad world configuration");
  }
  require_range("diffuse_horizontal_illuminance_lx", c.diffuse_horizontal_illuminance_lx, 0.0, 2e5);
  require_range("diffuse_fraction", c.diffuse_fraction, 0.0, 0.95);
  require_range("sky_colour_exponent", c.sky_colour_exponent, 0.0, 8.0);
  if (c.sky_kind == SkyKind::uniform) {
    if (!c.uniform_sky_radiance) {
      throw Error({.field = "uniform_sky_radiance",
                   .expected = "a spectral radiance when sky_kind is uniform",
                   .got = "none"},
                  "bad world configuration");
    }
    require_spectrum("uniform_sky_radiance", *c.uniform_sky_radiance, c, 1e6);
  }
  require_range("rig_height_m", c.rig_height_m, 1e-6, 1e4);
  require_range("ground_texture_scale_m", c.ground_texture_scale_m, 1e-3, 1e6);
  if (c.uniform_ground_reflectance) {
    require_spectrum("uniform_ground_reflectance", *c.uniform_ground_reflectance, c, 1.0);
  }
}

const char* to_string(SkyKind kind) {
  switch (kind) {
    case SkyKind::cie_general:
      return "cie_general";
    case SkyKind::uniform:
      return "uniform";
  }
  return "?";
}

const char* to_string(SkyScale scale) {
  switch (scale) {
    case SkyScale::ies_daylight:
      return "ies_daylight";
    case SkyScale::diffuse_illuminance:
      return "diffuse_illuminance";
    case SkyScale::diffuse_fraction:
      return "diffuse_fraction";
    case SkyScale::two_stream:
      return "two_stream";
  }
  return "?";
}

}  // namespace rv::sim
