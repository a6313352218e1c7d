#pragma once
// Weighted linear least squares solved with Ceres, with the parameters' standard
// uncertainties and the solver's progress per iteration (cost and run time, for the report:
// DESIGN.md, "Numbers to report"). EMVA 1288 fits straight lines by ordinary least squares,
// so the loss is the plain squared loss: no robust loss.
#include <string>
#include <vector>

#include "rv/core/fit_iteration.hpp"

namespace rv::calib {

struct LinearFitResult {
  bool through_origin = false;
  double slope = 0.0;
  double intercept = 0.0;  // 0 when through_origin
  // Standard uncertainties: the covariance (JᵀJ)⁻¹ (ceres::Covariance, dense SVD) scaled by
  // the reduced chi-square s² = Σ r² / (n − p), since the weights are relative, not 1/σ².
  double slope_sigma = 0.0;
  double intercept_sigma = 0.0;
  double slope_intercept_covariance = 0.0;
  std::size_t points = 0;
  double reduced_chi_square = 0.0;
  std::vector<FitIteration> trace{};
  std::string solver_message{};
};

// Minimises Σ (w_i (y_i − (a x_i + b)))² (b = 0 if through_origin). x, y and w (empty: all
// 1) have one entry per point, all finite, w > 0. rv::Error (field `what`) if the lengths
// disagree, a value is not finite, there are no more points than parameters, the design is
// degenerate (all x equal for a line; all x zero through the origin) or Ceres fails.
LinearFitResult fit_line(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& w, bool through_origin,
                         const std::string& what);

}  // namespace rv::calib
