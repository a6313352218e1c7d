#pragma once
// What the 24 patches should give, from their spectral reflectances ρ_p(λ), the illuminant at
// the chart E(λ) and the camera's spectral responses r_k(λ):
//   camera band reflectance   c_pk = ∫ρ_p E r_k dλ / ∫E r_k dλ    (illuminant-weighted,
//                             DESIGN.md "Physics conventions"; a perfect white gives 1)
//   tristimulus               X_p = ∫ρ_p E x̄ dλ / ∫E ȳ dλ, …       (CIE 15:2004 §7.1, 1931 2°)
//   CIELAB                    relative to the illuminant's white (Y = 1), CIE 15:2004 §8.2.1
// A calibrated image holds band radiance L_pk = ∫ρ_p E r_k/π dλ / ∫r_k dλ = c_pk E_k / π
// (E_k the illuminant's band average), so measured and predicted differ only by one factor
// per band — the band irradiance — which the fits absorb.
#include <array>
#include <string>
#include <vector>

#include "rv/color/color_spaces.hpp"
#include "rv/spectral/band.hpp"
#include "rv/spectral/spectrum.hpp"

namespace rv::calib {

struct CheckerReference {
  std::vector<std::string> names;             // 24 patch names, row by row
  std::vector<std::array<double, 3>> camera;  // c_pk, k = R, G, B
  std::vector<color::XYZ> xyz;                // Y = 1 for a perfect white
  std::vector<color::Lab> lab;                // relative to `white`
  color::XYZ white{};                         // the illuminant's white (Y = 1)
  std::array<double, 3> band_illuminant{};    // E_k = ∫E r_k / ∫r_k (illuminant units)
};

// rv::Error unless there are 24 reflectances and three bands, and the spectra overlap.
CheckerReference predict_checker(const std::vector<spectral::Spectrum>& reflectances,
                                 const spectral::Spectrum& illuminant,
                                 const spectral::BandSet& camera);

// Lab of `xyz` relative to `white`, with its finiteness checked (xyz_to_lab throws).
color::Lab lab_of(const color::XYZ& xyz, const color::XYZ& white);

}  // namespace rv::calib
