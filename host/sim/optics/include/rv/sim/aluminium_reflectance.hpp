#pragma once
// Spectral reflectance of the mirrors' front-surface aluminium, computed from its optical
// constants rather than looked up as one number.
//
// Dielectric function: the Lorentz–Drude model of evaporated aluminium films of A. D. Rakić,
// A. B. Djurišić, J. M. Elazar and M. L. Majewski, "Optical properties of metallic films for
// vertical-cavity optoelectronic devices", Applied Optics 37(22), 5271–5283 (1998), eq. 3–4
// with the Al parameters of their Table 1 (ω_p = 14.98 eV, one Drude and four Lorentz
// terms). It reproduces the familiar curve of bare Al: about 0.92 across the visible and a
// dip to 0.865 at 826 nm (the interband transition near 1.5 eV), rising again beyond.
//
// Reflectance: Fresnel's equations for an absorbing medium with complex index N = √ε
// (M. Born and E. Wolf, "Principles of Optics", 7th ed., §14.2, eq. 14.2.11–14.2.12 with
// cos θ_t from Snell's law in complex form), unpolarised light = mean of |r_s|² and |r_p|².
// A bare (unprotected) film: a protective overcoat would add thin-film interference that
// this model leaves out.
#include "rv/spectral/spectrum.hpp"

namespace rv::sim {

// Model validity range used here (the fit of Rakić et al. covers 0.1–200 µm; this library
// keeps to the ultraviolet–near-infrared span a camera sees).
inline constexpr double kAluminiumMinWavelengthNm = 250.0;
inline constexpr double kAluminiumMaxWavelengthNm = 2500.0;

struct ComplexIndex {
  double n = 0.0;  // real part
  double k = 0.0;  // extinction coefficient (≥ 0)
};

// N = n + i k of aluminium at a vacuum wavelength. rv::Error outside
// [kAluminiumMinWavelengthNm, kAluminiumMaxWavelengthNm] or for non-finite input.
ComplexIndex aluminium_refractive_index(double wavelength_nm);

// Unpolarised reflectance of an air–aluminium interface at an angle of incidence in
// [0, π/2] from the surface normal. rv::Error outside those ranges.
double aluminium_reflectance(double wavelength_nm, double incidence_rad = 0.0);

// The reflectance tabulated on lo, lo + step, …, hi (nm) at one angle of incidence, as a
// spectral::Spectrum named "aluminium-rakic1998" (unit "1") for the sensor chain.
spectral::Spectrum aluminium_reflectance_spectrum(double incidence_rad = 0.0, double lo_nm = 300.0,
                                                  double hi_nm = 1100.0, double step_nm = 5.0);

}  // namespace rv::sim
