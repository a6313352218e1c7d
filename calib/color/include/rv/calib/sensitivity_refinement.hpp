#pragma once
// Camera spectral-sensitivity refinement from the ColorChecker: the catalogue response r_k
// is adjusted so that predicted and measured patch responses agree,
//   r'_k(λ) = r_k(λ − δ_k) · exp(Σ_{j=1..3} b_kj P_j(x)),  x = (λ − 580 nm) / 200 nm
// (a wavelength shift δ_k and a smooth multiplicative perturbation on Legendre polynomials
// P_1..P_3, after the smooth-basis camera-sensitivity estimates of Finlayson, Hordley &
// Hubel, "Recovering device sensitivities with quadratic programming", CIC 1998), and
//   predicted L_pk = a_k ∫ ρ_p E r'_k dλ / (π ∫ r_k dλ)
// with a per-band scale a_k (it absorbs the radiometric calibration's band definition).
// Ceres minimises Σ ((predicted − measured) / σ_pk)² + Σ (b_kj / 0.3)² + Σ (δ_k / 10 nm)²,
// σ_pk = 0.005 L_pk + 0.001 L_white,k (0.5 % relative, a floor for the black patch); the
// regulariser keeps the perturbation smooth and small where 24 patches cannot resolve it.
// Integrals: trapezoid rule on the irradiance's grid (5 nm for the virtual rig; the shift
// needs r_k at shifted wavelengths, so the exact piecewise-linear product does not apply).
#include <array>
#include <vector>

#include "rv/spectral/band.hpp"
#include "rv/spectral/spectrum.hpp"

namespace rv::calib {

struct SensitivityRefinement {
  std::array<double, 3> scale{};                        // a_k
  std::array<double, 3> shift_nm{};                     // δ_k
  std::array<std::array<double, 3>, 3> perturbation{};  // b_kj
  double rms_rel_before = 0, rms_rel_after = 0;  // relative residual over used patches, bands
  int iterations = 0;
  // Predicted band radiance of a reflectance with the refined responses.
  std::array<double, 3> predict(const spectral::Spectrum& reflectance) const;
  // The refined responses r'_k on the catalogue's wavelength grid, named as its bands, in
  // its units: the shape only (a_k is left out: a band radiance ∫L r' / ∫r' does not depend
  // on it), zero where r_k(λ − δ_k) falls outside the catalogue's range. A radiometric
  // calibration given these (calib sphere --camera-response FILE.csv) defines its bands with
  // the camera's measured shape instead of the catalogue's.
  std::vector<spectral::Spectrum> refined_responses() const;

  spectral::BandSet bands{};  // the catalogue responses
  spectral::Spectrum irradiance{"E", {0, 1}, {0, 0}};
};

// rv::Error with fewer than 8 used patches.
SensitivityRefinement refine_sensitivities(const std::vector<spectral::Spectrum>& reflectances,
                                           const spectral::Spectrum& irradiance,
                                           const spectral::BandSet& camera,
                                           const std::vector<std::array<double, 3>>& measured,
                                           const std::vector<bool>& used);

}  // namespace rv::calib
