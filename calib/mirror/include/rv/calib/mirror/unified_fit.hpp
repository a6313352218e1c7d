#pragma once
// The best unified-model approximation of an exact mirror model for the sky at infinity, and
// how far apart the two are. Pixels on a grid over the mirror are traced through the exact
// model (back_project) to their world directions d; the unified intrinsics and a rotation R
// minimise Σ ‖π_unified(R S d) − pixel‖² (Ceres, Levenberg–Marquardt), where
// S = diag(1, 1, −1): the mirror reverses handedness, and the unified model's axis points out
// of the mirror, towards the camera (unified_model.hpp). The difference is then measured as
// the angle between d and the unified model's lifted direction Sᵀ Rᵀ lift(pixel) at every
// sample.
#include <cstddef>

#include "rv/calib/mirror/exact_mirror_model.hpp"
#include "rv/calib/mirror/unified_model.hpp"

namespace rv::calib::mirror {

struct UnifiedApproximation {
  UnifiedIntrinsics intrinsics;
  double rotation[3] = {0, 0, 0};  // angle–axis R, rad
  std::size_t samples = 0;
  double rms_px = 0, max_px = 0;
  double rms_angle_deg = 0, max_angle_deg = 0;
};

struct UnifiedFitOptions {
  int grid = 48;               // samples per image side
  bool fit_distortion = true;  // k1, k2, p1, p2 free (else zero)
  bool fix_xi = false;         // keep ξ = 1
};

// rv::Error for an invalid model, an image size ≤ 0, fewer than 20 pixels that see the mirror,
// or a fit that does not converge to finite numbers.
UnifiedApproximation fit_unified_to_exact(const ExactMirrorModel& model, int width_px,
                                          int height_px, const UnifiedFitOptions& options = {});

}  // namespace rv::calib::mirror
