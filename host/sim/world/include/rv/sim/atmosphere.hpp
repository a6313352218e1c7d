#pragma once
// The virtual rig's direct-beam transmittance, T(λ) = exp(−m (τ_R + τ_a + τ_O3)), a
// deliberately simple model that is NOT the one the pipeline's sun fill uses (SPECTRAL2,
// Bird & Riordan 1986: Leckner Rayleigh, two-regime aerosol, Leckner ozone table, water
// vapour and mixed gases, pressure-corrected air mass):
//   m     relative air mass, Kasten & Young (1989), Appl. Opt. 28(22) 4735, eq. (3), used for
//         every constituent (no separate ozone air mass);
//   τ_R   Rayleigh optical depth, Bodhaine et al. (1999), J. Atmos. Ocean. Tech. 16, 1854,
//         eq. (30), scaled by p / 1013.25 hPa;
//   τ_a   Ångström aerosol law, τ_a = β (λ / 1000 nm)^−α (Ångström 1929);
//   τ_O3  σ_O3(λ) N, with σ the ozone absorption cross-section of Serdyuchenko et al. (2014),
//         Atmos. Meas. Tech. 7, 625 (233 K, averaged over 10 nm bins 360–830 nm) and N the
//         column (1 DU = 2.687e20 molecules m⁻²).
// No water vapour, O2 or other gas absorption: the simulated world is validated against
// itself, and those bands lie outside the visible range where the pipeline is tested.
namespace rv::sim {

struct AtmosphereParameters {
  double pressure_hpa = 1013.25;   // station pressure
  double angstrom_beta = 0.05;     // aerosol optical depth at 1000 nm
  double angstrom_alpha = 1.3;     // Ångström exponent
  double ozone_column_du = 300.0;  // total ozone column, Dobson units
  // The aerosol's scattering, used only by the two-stream sky (SkyScale::two_stream); the
  // beam above depends on extinction alone. Assumed typical of continental aerosol in the
  // visible (single-scattering albedo 0.9–0.95, asymmetry 0.6–0.75 in the literature).
  double aerosol_single_scattering_albedo = 0.92;  // [0, 1]
  double aerosol_asymmetry = 0.70;                 // [0, 0.95]
};

// Kasten & Young (1989) relative optical air mass for the (apparent) solar zenith angle in
// degrees, finite up to 90° (≈ 37.9 at the horizon); rv::Error outside [0°, 90°].
double kasten_young_air_mass(double zenith_deg);

// Bodhaine et al. (1999) eq. (30) at sea level (1013.25 hPa), scaled by pressure.
double rayleigh_optical_depth(double wavelength_nm, double pressure_hpa);

// Ångström: β (λ / 1000 nm)^−α.
double aerosol_optical_depth(double wavelength_nm, double beta, double alpha);

// Ozone absorption cross-section, m² per molecule: the tabulated bin averages (bin centres
// 365–835 nm) interpolated linearly, held constant below 365 nm and tapered linearly to zero
// from 835 nm to 900 nm (where τ_O3 < 6e-4 for 300 DU).
double ozone_cross_section_m2(double wavelength_nm);

double ozone_optical_depth(double wavelength_nm, double ozone_column_du);

// exp(−m (τ_R + τ_a + τ_O3)).
double direct_transmittance(double wavelength_nm, double air_mass,
                            const AtmosphereParameters& atmosphere);

}  // namespace rv::sim
