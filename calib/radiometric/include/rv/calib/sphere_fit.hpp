#pragma once
// Absolute radiometric calibration from a Hoffman (integrating) sphere series, fitted with
// Ceres to block means (sphere_blocks.hpp). Per CFA colour c, block b of frame f (nominal
// exposure t_f at shutter speed k(f), source setting s(f) with band radiance L_cs):
//   μ = B_c + D_c τ_k t_f + S (1 + β_c S / W_c),    S = R_c L_cs τ_k t_f V_c(x_b, y_b)
// B black level (DN), D dark current (DN/s), τ_k the actual/nominal exposure of speed k
// relative to the longest speed, R the responsivity (DN s⁻¹ per W m⁻² sr⁻¹ nm⁻¹ of band
// radiance, at the optical centre), V the vignetting (vignetting_model.hpp), β a quadratic
// non-linearity over the span W = white − black. Dark frames have L = 0. The derivation,
// sources, gauges and identifiability: docs/reference/radiometric-calibration.md.
//
// Residuals are (mean − μ) / σ with σ² = (a + b S + c S²) / n from a variance model fitted
// to the blocks' sample variances (read noise, shot noise, PRNU), under a robust loss so
// that dust and hot pixels do not pull the fit. Uncertainties: ceres::Covariance (dense SVD)
// scaled by the reduced chi-square, and a cluster-robust (block-wise) sandwich on the same
// Covariance, because the fixed pattern of a block repeats in every frame.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rv/calib/radiometric_calibration.hpp"
#include "rv/calib/sphere_blocks.hpp"

namespace rv::calib {

struct SphereFitOptions {
  std::size_t block_px = 16;  // even; 0: the smallest even size ≥ 16 with ≤ 2000 blocks a frame
  enum class Loss { huber, cauchy, squared };
  Loss loss = Loss::huber;
  double loss_scale = 3.0;  // in units of σ
  int max_iterations = 100;
  bool fit_vignetting_centre = true;
  int threads = 1;
  // rv::Error (field named) unless block_px is 0 or even ≥ 2, loss_scale > 0, iterations ≥ 1.
  void validate() const;
};

// band_radiance[s][c]: L of colour c for source setting s (> 0, finite). rv::Error when the
// series has no lit frame, a frame names a setting that does not exist, no block is usable,
// or Ceres fails.
SphereFitResult fit_sphere(
    const std::vector<SphereFrame>& frames,
    const std::vector<std::array<double, kRadiometricChannels>>& band_radiance,
    const SphereFitOptions& options = {});

}  // namespace rv::calib
