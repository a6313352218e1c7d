// The sphere fit's analytic Jacobians against numeric differentiation (ceres::GradientChecker).
#include <doctest/doctest.h>

#include <ceres/ceres.h>
#include <ceres/gradient_checker.h>

#include <vector>

#include "sphere_residuals.hpp"

TEST_CASE("analytic Jacobians of the sphere residuals match numeric differentiation") {
  using rv::calib::detail::LitResidual;
  // An off-centre block, non-zero non-linearity and dark current, so every term matters.
  const LitResidual data{.scale_dn = 1800.0,
                         .t_s = 0.25,
                         .x_px = 70.5,
                         .y_px = 12.5,
                         .position_variance_px2 = 5.0,
                         .x_ref_px = 48.0,
                         .y_ref_px = 32.0,
                         .h_px = 57.7,
                         .span_dn = 3967.0,
                         .mean_dn = 1700.0,
                         .inv_sigma = 0.2};
  double level[2] = {128.3, 0.7};
  double gain = 1.01, beta = -0.02, tau = 0.995;
  double vign[5] = {0.05, -0.03, -0.25, 0.04, -0.01};
  std::vector<double*> parameters{level, &gain, &beta, vign, &tau};
  const rv::calib::detail::LitCost lit(data);
  ceres::NumericDiffOptions numeric;
  ceres::GradientChecker checker(
      &lit, static_cast<const std::vector<const ceres::Manifold*>*>(nullptr), numeric);
  ceres::GradientChecker::ProbeResults results;
  CHECK_MESSAGE(checker.Probe(parameters.data(), 1e-7, &results), results.error_log);

  const rv::calib::detail::DarkCost dark(30.0, 131.0, 3.0);
  std::vector<double*> dark_parameters{level, &tau};
  ceres::GradientChecker dark_checker(
      &dark, static_cast<const std::vector<const ceres::Manifold*>*>(nullptr), numeric);
  CHECK_MESSAGE(dark_checker.Probe(dark_parameters.data(), 1e-7, &results), results.error_log);
}
