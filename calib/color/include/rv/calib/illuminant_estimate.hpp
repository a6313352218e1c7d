#pragma once
// The illuminant at the chart, estimated from the neutral patches (white and the grey ramp,
// patches 19–24). A calibrated image holds L_pk = c_pk E_k / π (checker_prediction.hpp), so
//   from the white patch:   E_k = π L_white,k / c_white,k
//   from the grey ramp:     E_k = π Σ_p L_pk c_pk / Σ_p c_pk²   (least squares through the
//                           origin over the usable neutral patches)
// in W m⁻² nm⁻¹ when L is band radiance. Consistency: the relative spread of the per-patch
// estimates π L_pk / c_pk along the ramp (a non-linear or offset camera, flare or a wrong
// illuminant make it grow), the relative difference white − ramp, and the chromaticity of the
// estimate against the assumed illuminant: (E_R/E_G) and (E_B/E_G) estimated over assumed;
// 1 means the assumed spectrum has the right colour at the chart.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rv/calib/checker_prediction.hpp"
#include "rv/calib/patch_sampling.hpp"

namespace rv::calib {

struct IlluminantEstimate {
  // E_k from the white patch alone; absent (JSON null) when the white patch is left out.
  std::optional<std::array<double, 3>> from_white{};
  std::array<double, 3> from_ramp{};                         // E_k
  std::array<double, 3> ramp_spread_rel{};                   // std/mean of the per-patch estimates
  std::optional<std::array<double, 3>> white_vs_ramp_rel{};  // absent with from_white
  double red_green_ratio_vs_assumed = 1.0;
  double blue_green_ratio_vs_assumed = 1.0;
  std::size_t neutral_patches_used = 0;
  std::vector<std::string> warnings{};
};

// rv::Error when fewer than two neutral patches are usable or a reference value is ≤ 0.
IlluminantEstimate estimate_illuminant(const std::vector<PatchSample>& samples,
                                       const CheckerReference& reference,
                                       double consistency_warning_rel = 0.03);

}  // namespace rv::calib
