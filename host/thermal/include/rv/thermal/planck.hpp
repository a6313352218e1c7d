#pragma once
// Planck's law for blackbody radiance: spectral, band-integrated (exact: series, not
// quadrature) and response-weighted; and its inverse, the brightness temperature of a band.
// Wavelengths in nm, temperatures in K, radiance in W m⁻² sr⁻¹ (band) or W m⁻² sr⁻¹ nm⁻¹
// (spectral). Every function has a log form that never underflows; the linear forms return
// the value rounded to double, which is 0 (or subnormal) when it is below 2.2e-308 — e.g. a
// 3–5 µm band at 1 K (ln L ≈ −4770) — and say so here rather than produce NaN.
#include "rv/spectral/spectrum.hpp"
#include "rv/thermal/planck_integral.hpp"

namespace rv::thermal {

// SI defining constants (exact since 2019).
inline constexpr double kPlanck_J_s = 6.62607015e-34;
inline constexpr double kSpeedOfLight_m_s = 299792458.0;
inline constexpr double kBoltzmann_J_K = 1.380649e-23;
// Second radiation constant c2 = hc/k, m K.
inline constexpr double kSecondRadiationConstant_m_K =
    kPlanck_J_s * kSpeedOfLight_m_s / kBoltzmann_J_K;

// The temperatures the routines accept, K. Outside, rv::Error names the field.
inline constexpr double kMinTemperature_K = 0.01;
inline constexpr double kMaxTemperature_K = 1.0e6;

// A wavelength interval [lower_nm, upper_nm], 0 ≤ lower < upper ≤ +∞ (0 … ∞ is the whole
// spectrum, whose radiance is σT⁴/π).
struct WavelengthBand {
  double lower_nm = 0.0;
  double upper_nm = kInfinity;
};

// B_λ(λ, T) = 2hc² / λ⁵ / (e^(hc/λkT) − 1), W m⁻² sr⁻¹ nm⁻¹, and its natural log.
double log_planck_spectral_radiance(double wavelength_nm, double temperature_k);
double planck_spectral_radiance_w_m2_sr_nm(double wavelength_nm, double temperature_k);

// L = ∫ B_λ dλ over the band = 2k⁴T⁴/(h³c²) ∫_{x(upper)}^{x(lower)} x³/(e^x−1) dx with
// x = c2/(λT): natural log of W m⁻² sr⁻¹, and the value.
double log_band_radiance(const WavelengthBand& band, double temperature_k);
double band_radiance_w_m2_sr(const WavelengthBand& band, double temperature_k);

// ∫ r(λ) B_λ(λ, T) dλ, W m⁻² sr⁻¹, for the piecewise-linear response r (non-negative,
// wavelengths in nm), exact for that r: on each knot interval r is linear, so the integral
// is a combination of ∫B dλ and ∫λB dλ, the m = 3 and m = 2 Planck integrals. Divide by
// ∫r dλ for the band average of DESIGN.md. Natural log, and the value.
double log_response_weighted_radiance(const spectral::Spectrum& response, double temperature_k);
double response_weighted_radiance_w_m2_sr(const spectral::Spectrum& response, double temperature_k);

// The temperature whose band radiance is `radiance_w_m2_sr` (> 0), or whose ln L is
// `log_radiance`: Newton's method on ln L against ln T with the analytic derivative, kept
// inside a bisection bracket over [kMinTemperature_K, kMaxTemperature_K]. rv::Error when the
// radiance is not positive and finite or lies outside what that range can emit.
double brightness_temperature_k(const WavelengthBand& band, double radiance_w_m2_sr);
double brightness_temperature_from_log_k(const WavelengthBand& band, double log_radiance);

}  // namespace rv::thermal
