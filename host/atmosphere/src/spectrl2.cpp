// SPECTRL2 (Bird & Riordan 1986; NREL TR-215-2436). Equation numbers are the report's.
// Where the report and NREL's spectrl2_2.c differ the C code is followed (its output is the
// reference the tests reproduce): 1.3366 instead of 1.335 in eq. 2-4, 118.3 instead of
// 118.93 in eq. 2-11, T'_u instead of T'_o as the first factor of eq. 3-8, and C_s applied
// once to the sum in eq. 3-1 rather than in each of eqs. 3-5 … 3-7.
#include "rv/atmosphere/spectrl2.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rv/atmosphere/air_mass.hpp"
#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"
#include "spectrl2_table.hpp"

namespace rv::atmosphere {
namespace {

constexpr double kReferencePressurePa = 101300.0;  // P0 = 1013 mb in the report and the code
constexpr double kOzoneLayerHeightKm = 22.0;       // h_o, eq. 2-10
constexpr double kEarthRadiusKm = 6370.0;
constexpr double kPrimedAirMass = 1.8;  // eqs. 3-8, 3-15

void require(double value, double lo, double hi, const char* field, const char* unit) {
  if (std::isfinite(value) && value >= lo && value <= hi)
    return;
  throw Error(ErrorContext{.field = field,
                           .expected = fmt::format("{} ... {} {}", lo, hi, unit),
                           .got = fmt::format("{}", value)},
              "SPECTRL2 input out of range");
}

void validate(const Spectrl2Input& in) {
  require(in.apparent_zenith_deg, 0.0, 180.0, "apparent_zenith_deg", "degrees");
  require(in.incidence_deg, 0.0, 180.0, "incidence_deg", "degrees");
  require(in.tilt_deg, 0.0, 180.0, "tilt_deg", "degrees");
  require(in.ground_albedo, 0.0, 1.0, "ground_albedo", "");
  // 10 … 120 kPa spans sea level to high mountains (and low-pressure tests).
  require(in.pressure_pa, 1.0e4, 1.2e5, "pressure_pa", "Pa");
  require(in.precipitable_water_cm, 0.0, 20.0, "precipitable_water_cm", "cm");
  require(in.ozone_atm_cm, 0.0, 1.0, "ozone_atm_cm", "atm-cm");
  require(in.aerosol_turbidity_500nm, 0.0, 10.0, "aerosol_turbidity_500nm", "");
  require(in.angstrom_alpha_below_500nm, 0.0, 4.0, "angstrom_alpha_below_500nm", "");
  require(in.angstrom_alpha_from_500nm, 0.0, 4.0, "angstrom_alpha_from_500nm", "");
  require(in.single_scattering_albedo_400nm, 0.0, 1.0, "single_scattering_albedo_400nm", "");
  require(in.wavelength_variation_factor, 0.0, 1.0, "wavelength_variation_factor", "");
  require(in.aerosol_asymmetry_factor, 0.0, 0.99, "aerosol_asymmetry_factor", "");
  if (in.relative_air_mass)
    require(*in.relative_air_mass, 1.0, 100.0, "relative_air_mass", "");
  (void)earth_sun_distance_factor(in.day_of_year);  // validates the day
}

// The transmittances of section 2 that depend on the air mass, at one wavelength.
struct Transmittances {
  double rayleigh;            // T_r, eq. 2-4
  double aerosol;             // T_a, eq. 2-6
  double water;               // T_w, eq. 2-8
  double mixed_gas;           // T_u, eq. 2-11
  double aerosol_scattering;  // T_as, eq. 3-9
  double aerosol_absorption;  // T_aa, eq. 3-10
};

Transmittances transmittances(double wavelength_um, double air_mass, double pressure_pa,
                              double water_coeff, double water_cm, double mixed_coeff,
                              double aerosol_depth, double single_scattering_albedo) {
  const double pressure_air_mass = air_mass * pressure_pa / kReferencePressurePa;  // M'
  const double l2 = wavelength_um * wavelength_um;
  Transmittances t{};
  // Eq. 2-4, Rayleigh scattering (constant 1.3366 as in spectrl2_2.c).
  t.rayleigh = std::exp(-pressure_air_mass / (l2 * l2 * (115.6406 - 1.3366 / l2)));
  // Eq. 2-6, aerosol extinction.
  t.aerosol = std::exp(-aerosol_depth * air_mass);
  // Eq. 2-8, water-vapour absorption.
  const double water_path = water_coeff * water_cm * air_mass;
  t.water = std::exp(-0.2385 * water_path / std::pow(1.0 + 20.07 * water_path, 0.45));
  // Eq. 2-11, uniformly mixed gases (constant 118.3 as in spectrl2_2.c).
  const double mixed_path = mixed_coeff * pressure_air_mass;
  t.mixed_gas = std::exp(-1.41 * mixed_path / std::pow(1.0 + 118.3 * mixed_path, 0.45));
  // Eqs. 3-9 and 3-10, the scattering and absorbing parts of the aerosol extinction.
  t.aerosol_scattering = std::exp(-single_scattering_albedo * aerosol_depth * air_mass);
  t.aerosol_absorption = std::exp(-(1.0 - single_scattering_albedo) * aerosol_depth * air_mass);
  return t;
}

}  // namespace

Spectrl2Spectra spectrl2(const Spectrl2Input& in) {
  validate(in);
  const detail::Spectrl2Table& table = detail::spectrl2_table();
  const std::size_t n = detail::kSpectrl2Wavelengths;
  const double distance_factor = earth_sun_distance_factor(in.day_of_year);

  Spectrl2Spectra out;
  out.wavelength_nm.assign(table.wavelength_nm.begin(), table.wavelength_nm.end());
  out.extraterrestrial.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    out.extraterrestrial[i] = table.extraterrestrial_w_m2_nm[i] * distance_factor;
  for (auto* v :
       {&out.direct_normal, &out.diffuse_horizontal, &out.global_horizontal, &out.direct_on_plane,
        &out.sky_diffuse_on_plane, &out.ground_diffuse_on_plane, &out.global_on_plane})
    v->assign(n, 0.0);
  if (in.apparent_zenith_deg >= 90.0) {
    out.sun_below_horizon = true;
    return out;
  }

  const double air_mass = in.relative_air_mass ? *in.relative_air_mass
                                               : kasten_young_1989_air_mass(in.apparent_zenith_deg);
  out.relative_air_mass = air_mass;
  const double cos_zenith = std::cos(in.apparent_zenith_deg * kRadiansPerDegree);
  const double cos_incidence = std::max(std::cos(in.incidence_deg * kRadiansPerDegree), 0.0);
  const double cos_tilt = std::cos(in.tilt_deg * kRadiansPerDegree);

  // Eq. 2-10, ozone air mass for a layer at h_o = 22 km.
  const double h = kOzoneLayerHeightKm / kEarthRadiusKm;
  const double ozone_air_mass = (1.0 + h) / std::sqrt(cos_zenith * cos_zenith + 2.0 * h);

  // Eqs. 3-11 … 3-15, the forward-scattered fraction of the aerosol scattering, from the
  // asymmetry factor; F'_s at the primed air mass 1.8.
  const double alg = std::log(1.0 - in.aerosol_asymmetry_factor);                      // 3-14
  const double afs = alg * (1.459 + alg * (0.1595 + alg * 0.4129));                    // 3-12
  const double bfs = alg * (0.0783 + alg * (-0.3824 - alg * 0.5874));                  // 3-13
  const double forward = 1.0 - 0.5 * std::exp((afs + bfs * cos_zenith) * cos_zenith);  // 3-11
  const double forward_primed =
      1.0 - 0.5 * std::exp((afs + bfs / kPrimedAirMass) / kPrimedAirMass);  // 3-15

  for (std::size_t i = 0; i < n; ++i) {
    const double wavelength_um = table.wavelength_nm[i] / 1000.0;
    // Eq. 2-7 with the two-exponent Ångström form about 0.5 µm.
    const double alpha = table.wavelength_nm[i] < 500.0 ? in.angstrom_alpha_below_500nm
                                                        : in.angstrom_alpha_from_500nm;
    const double aerosol_depth = in.aerosol_turbidity_500nm * std::pow(wavelength_um / 0.5, -alpha);
    // Eq. 3-16, single-scattering albedo against wavelength.
    const double log_ratio = std::log(wavelength_um / 0.4);
    const double omega = in.single_scattering_albedo_400nm *
                         std::exp(-in.wavelength_variation_factor * log_ratio * log_ratio);

    const double water_coeff = table.water_vapour_per_cm[i];
    const double mixed_coeff = table.mixed_gas_per_air_mass[i];
    const Transmittances t =
        transmittances(wavelength_um, air_mass, in.pressure_pa, water_coeff,
                       in.precipitable_water_cm, mixed_coeff, aerosol_depth, omega);
    const Transmittances p =
        transmittances(wavelength_um, kPrimedAirMass, in.pressure_pa, water_coeff,
                       in.precipitable_water_cm, mixed_coeff, aerosol_depth, omega);
    // Eq. 2-9, ozone absorption.
    const double ozone = std::exp(-table.ozone_per_atm_cm[i] * in.ozone_atm_cm * ozone_air_mass);

    const double h0 = out.extraterrestrial[i];
    // Eq. 2-1, direct normal.
    const double direct = h0 * t.rayleigh * t.aerosol * t.water * ozone * t.mixed_gas;
    // Eq. 3-8, sky reflectivity (first factor T'_u as in spectrl2_2.c).
    const double sky_reflectivity =
        p.mixed_gas * p.water * p.aerosol_absorption *
        (0.5 * (1.0 - p.rayleigh) +
         (1.0 - forward_primed) * p.rayleigh * (1.0 - p.aerosol_scattering));
    const double common = h0 * cos_zenith * ozone * t.mixed_gas * t.water * t.aerosol_absorption;
    const double rayleigh_diffuse = common * (1.0 - std::pow(t.rayleigh, 0.95)) * 0.5;  // 3-5
    const double aerosol_diffuse =
        common * std::pow(t.rayleigh, 1.5) * (1.0 - t.aerosol_scattering) * forward;  // 3-6
    const double rg = in.ground_albedo;
    const double multiple = (direct * cos_zenith + rayleigh_diffuse + aerosol_diffuse) *
                            sky_reflectivity * rg / (1.0 - sky_reflectivity * rg);  // 3-7
    // Eq. 3-17, the blue-end correction C_s, applied once to the sum (eq. 3-1).
    const double cs = table.wavelength_nm[i] <= 450.0 ? std::pow(wavelength_um + 0.55, 1.8) : 1.0;
    const double diffuse = (rayleigh_diffuse + aerosol_diffuse + multiple) * cs;

    // Eq. 3-18, tilted plane: beam, circumsolar (anisotropy index I_d / H_0 D) and isotropic
    // sky, ground reflection of the global horizontal.
    const double global_horizontal = direct * cos_zenith + diffuse;
    const double anisotropy = direct / h0;
    const double beam = direct * cos_incidence;
    const double sky = diffuse * (anisotropy * cos_incidence / cos_zenith +
                                  0.5 * (1.0 + cos_tilt) * (1.0 - anisotropy));
    const double ground = 0.5 * global_horizontal * rg * (1.0 - cos_tilt);

    out.direct_normal[i] = direct;
    out.diffuse_horizontal[i] = diffuse;
    out.global_horizontal[i] = global_horizontal;
    out.direct_on_plane[i] = beam;
    out.sky_diffuse_on_plane[i] = sky;
    out.ground_diffuse_on_plane[i] = ground;
    out.global_on_plane[i] = beam + sky + ground;
  }
  for (const auto* v : {&out.direct_normal, &out.diffuse_horizontal, &out.global_on_plane})
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite((*v)[i]) || (*v)[i] < 0.0)
        throw Error(ErrorContext{.field = "spectrl2",
                                 .expected = "finite non-negative irradiance",
                                 .got = fmt::format("{} at {} nm", (*v)[i], out.wavelength_nm[i])},
                    "SPECTRL2 produced an invalid value (a bug)");
  return out;
}

spectral::Spectrum spectrl2_spectrum(const Spectrl2Spectra& spectra,
                                     const std::vector<double>& values, const char* name) {
  return spectral::Spectrum(name, spectra.wavelength_nm, values, "W m-2 nm-1", "SPECTRL2");
}

}  // namespace rv::atmosphere
