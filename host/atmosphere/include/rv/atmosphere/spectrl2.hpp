#pragma once
// SPECTRL2, the Bird simple spectral model: clear-sky direct and diffuse spectral irradiance
// on horizontal and tilted planes at the Earth's surface, 300–4000 nm at 122 wavelengths.
//   Bird, R. E. & Riordan, C. (1986), "Simple solar spectral model for direct and diffuse
//   irradiance on horizontal and tilted planes at the Earth's surface for cloudless
//   atmospheres", J. Climate Appl. Meteor. 25:87-97 (NREL TR-215-2436, 1984).
// Equation numbers in the sources are those of the report (sections 2 and 3). Where the
// report and NREL's C code spectrl2_2.c differ, this follows the C code, which produced the
// reference spectra the tests check against (see docs/reference/clear-sky-spectrum.md).
#include <optional>
#include <vector>

#include "rv/spectral/spectrum.hpp"

namespace rv::atmosphere {

struct Spectrl2Input {
  double apparent_zenith_deg = 0.0;  // refracted solar zenith, 0 … 180
  double incidence_deg = 0.0;        // angle of incidence on the plane, 0 … 180
  double tilt_deg = 0.0;             // plane tilt from horizontal, 0 … 180
  double ground_albedo = 0.2;        // 0 … 1, wavelength independent
  double pressure_pa = 101325.0;     // surface pressure
  double precipitable_water_cm = 1.42;
  double ozone_atm_cm = 0.344;
  double aerosol_turbidity_500nm = 0.1;  // aerosol optical depth τ_a at 500 nm
  int day_of_year = 1;                   // 1 … 366, for the Earth–Sun distance
  // Relative optical air mass; Kasten & Young (1989) from the zenith when not given.
  std::optional<double> relative_air_mass{};
  // Ångström exponents below and from 500 nm, τ_a(λ) = τ_500 (λ / 500 nm)^−α (eq. 2-7 with
  // the two-exponent form of section 2). 1.14 for both is the rural aerosol of the report
  // and the value of spectrl2_2.c.
  double angstrom_alpha_below_500nm = 1.14;
  double angstrom_alpha_from_500nm = 1.14;
  double single_scattering_albedo_400nm = 0.945;  // ω_0.4, eq. 3-16 (rural aerosol)
  double wavelength_variation_factor = 0.095;     // ω', eq. 3-16
  double aerosol_asymmetry_factor = 0.65;         // ⟨cos θ⟩, eqs. 3-12 … 3-14
};

// Spectral irradiances in W m⁻² nm⁻¹ at the model's 122 wavelengths.
struct Spectrl2Spectra {
  std::vector<double> wavelength_nm;
  std::vector<double> extraterrestrial;      // at the day's Earth–Sun distance, normal incidence
  std::vector<double> direct_normal;         // I_d, eq. 2-1
  std::vector<double> diffuse_horizontal;    // I_s, eq. 3-1
  std::vector<double> global_horizontal;     // I_d cos Z + I_s
  std::vector<double> direct_on_plane;       // I_d cos θ
  std::vector<double> sky_diffuse_on_plane;  // eq. 3-18, circumsolar + isotropic part
  std::vector<double> ground_diffuse_on_plane;  // eq. 3-18, ground-reflected part
  std::vector<double> global_on_plane;          // I_T, eq. 3-18
  double relative_air_mass = 0.0;               // the air mass used (0 when the sun is down)
  bool sun_below_horizon = false;               // zenith ≥ 90°: every surface spectrum is zero
};

// Runs the model. rv::Error names the field of any input out of its range or non-finite.
// With the sun at or below the horizon (apparent zenith ≥ 90°) the surface spectra are
// zero (the model has no twilight) and `sun_below_horizon` says so.
Spectrl2Spectra spectrl2(const Spectrl2Input& input);

// One of the result's spectra as an rv::spectral::Spectrum (W m⁻² nm⁻¹), named `name`.
spectral::Spectrum spectrl2_spectrum(const Spectrl2Spectra& spectra,
                                     const std::vector<double>& values, const char* name);

}  // namespace rv::atmosphere
