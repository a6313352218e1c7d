#pragma once
// Applying a radiometric calibration to one raw frame (`rview apply-calib`): band radiance
// per CFA channel with its per-photosite standard uncertainty. The model of the fit
// (sphere_fit.hpp, docs/reference/radiometric-calibration.md) inverted at each photosite of
// colour c, nominal exposure t at shutter speed k (E = τ_k t):
//   y = DN − B_c − D_c E,   S = 2y / (1 + √(1 + 4 β_c y / W_c))   (the root of y = S + β S²/W
//   that tends to y as β → 0; the stable form of the quadratic formula, Press et al.,
//   Numerical Recipes 3rd ed., §5.6 eq. 5.6.4),   L = S / (R_c E V_c(x, y)).
// Uncertainty, first-order propagation (JCGM 100:2008 "GUM", §5.1.2 eq. 10 and §5.2.2 eq. 13):
//   u²(L) = [σ²_DN(S) / q²] / (R E V)² + gᵀ C g  (+ (L u_V / V)² with a flat-field map),
// q = ∂y/∂S = 1 + 2βS/W, σ²_DN(S) = a + K S + PRNU² S² the calibration's noise model (the
// PRNU term left out when the flat field resolves single photosites), g = ∂L/∂θ over the
// calibration's parameters θ = (R, B, D, β, cx, cy, k2, k4, k6, τ_k) of that colour and C
// their covariance from the calibration JSON (its diagonal from the estimates where the
// covariance lacks a parameter). With a flat-field map V and u_V come from it and the
// vignetting parameters drop out of θ.
//
// Output layout (docs/formats/radiometric-calibration.md, "Radiance EXR"): half resolution,
// one band per CFA position R, G1, G2, B (as `rview decode --layout planes`), unit
// kBandRadianceUnit; extra planes uncertainty.X, saturated.X, invalid.X (0/1). A saturated
// photosite (the decoder's mask) or an invalid one (no real root, V ≤ 0) holds 0 in its
// radiance and uncertainty planes and 1 in its mask plane: no NaN is written. mask.saturated
// and mask.invalid are set where any of the block's four photosites is.
#include <cstdint>
#include <string>
#include <vector>

#include "rv/calib/flat_field.hpp"
#include "rv/calib/radiometric_calibration.hpp"
#include "rv/image/radiance_image.hpp"
#include "rv/raw/raw_mosaic.hpp"

namespace rv::calib {

struct ApplyInput {
  const raw::RawMosaic* mosaic = nullptr;
  const std::vector<std::uint8_t>* saturated =
      nullptr;  // one byte per photosite; empty: DN ≥ white
  double nominal_exposure_s = 0.0;
  const FlatField* flat_field = nullptr;  // nullptr: the calibration's radial model
  std::string name{};                     // the raw file, for messages
};

struct ApplySummary {
  double actual_exposure_s = 0.0;  // τ_k × nominal
  double shutter_ratio = 1.0;      // τ_k
  std::size_t saturated_photosites = 0, invalid_photosites = 0;
};

// rv::Error naming the raw file when the mosaic's size or CFA differ from the calibration's,
// the exposure is not > 0 or not a speed of the shutter table (within 1e-4 relative), that
// speed's ratio is not identified, the mask or flat field has the wrong size, or a value
// computed is not finite.
image::RadianceImage apply_radiometric_calibration(const SphereFitResult& calibration,
                                                   const ApplyInput& input,
                                                   ApplySummary* summary = nullptr);

}  // namespace rv::calib
