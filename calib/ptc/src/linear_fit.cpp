#include "rv/calib/linear_fit.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "rv/core/error.hpp"

namespace rv::calib {
namespace {

// r = w (y − (a x + b)): residual in the unit of y times the (relative) weight.
// Parameter blocks: slope a [1], intercept b [1].
struct LineResidual {
  double x, y, w;
  template <typename T>
  bool operator()(const T* slope, const T* intercept, T* residual) const {
    residual[0] = T(w) * (T(y) - (slope[0] * T(x) + intercept[0]));
    return true;
  }
  static ceres::CostFunction* Create(double x, double y, double w) {
    return new ceres::AutoDiffCostFunction<LineResidual, 1, 1, 1>(new LineResidual{x, y, w});
  }
};

// r = w (y − a x): the line through the origin. Parameter block: slope a [1].
struct OriginResidual {
  double x, y, w;
  template <typename T>
  bool operator()(const T* slope, T* residual) const {
    residual[0] = T(w) * (T(y) - slope[0] * T(x));
    return true;
  }
  static ceres::CostFunction* Create(double x, double y, double w) {
    return new ceres::AutoDiffCostFunction<OriginResidual, 1, 1>(new OriginResidual{x, y, w});
  }
};

class TraceCallback : public ceres::IterationCallback {
 public:
  explicit TraceCallback(std::vector<FitIteration>& trace) : trace_(trace) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    trace_.push_back({.iteration = summary.iteration,
                      .cost = summary.cost,
                      .time_s = summary.cumulative_time_in_seconds,
                      .step_norm = summary.step_norm});
    return ceres::SOLVER_CONTINUE;
  }

 private:
  std::vector<FitIteration>& trace_;
};

void fail(const std::string& what, const std::string& expected, const std::string& got,
          const std::string& description) {
  throw Error({.field = what, .expected = expected, .got = got}, description);
}

}  // namespace

LinearFitResult fit_line(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& w, bool through_origin,
                         const std::string& what) {
  const std::size_t n = x.size();
  if (y.size() != n || (!w.empty() && w.size() != n))
    fail(what, "x, y and weights of equal length",
         std::to_string(x.size()) + ", " + std::to_string(y.size()) + ", " +
             std::to_string(w.size()),
         "inconsistent fit data");
  const std::size_t parameters = through_origin ? 1 : 2;
  if (n <= parameters)
    fail(what, "more than " + std::to_string(parameters) + " points", std::to_string(n),
         "too few points to fit and estimate an uncertainty");
  for (std::size_t i = 0; i < n; ++i) {
    const double wi = w.empty() ? 1.0 : w[i];
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(wi) || wi <= 0.0)
      fail(what + "[" + std::to_string(i) + "]", "finite x, y and a weight > 0",
           std::to_string(x[i]) + ", " + std::to_string(y[i]) + ", " + std::to_string(wi),
           "invalid fit point");
  }
  const auto [min_x, max_x] = std::minmax_element(x.begin(), x.end());
  if (through_origin ? (*min_x == 0.0 && *max_x == 0.0) : (*min_x == *max_x))
    fail(what, through_origin ? "some x ≠ 0" : "at least two distinct x",
         "every x = " + std::to_string(*min_x), "degenerate fit: the slope is unidentifiable");

  LinearFitResult result;
  result.through_origin = through_origin;
  result.points = n;
  double slope = 0.0;
  double intercept = 0.0;
  ceres::Problem problem;
  for (std::size_t i = 0; i < n; ++i) {
    const double wi = w.empty() ? 1.0 : w[i];
    if (through_origin)
      problem.AddResidualBlock(OriginResidual::Create(x[i], y[i], wi), nullptr, &slope);
    else
      problem.AddResidualBlock(LineResidual::Create(x[i], y[i], wi), nullptr, &slope, &intercept);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 50;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-16;
  options.parameter_tolerance = 1e-14;
  options.logging_type = ceres::SILENT;
  TraceCallback callback(result.trace);
  options.callbacks.push_back(&callback);
  options.update_state_every_iteration = false;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  result.solver_message = summary.message;
  if (!summary.IsSolutionUsable() || !std::isfinite(slope) || !std::isfinite(intercept))
    fail(what, "a converged fit", summary.message, "the linear fit failed");

  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(covariance_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{&slope, &slope}};
  if (!through_origin) {
    blocks.emplace_back(&intercept, &intercept);
    blocks.emplace_back(&slope, &intercept);
  }
  if (!covariance.Compute(blocks, &problem))
    fail(what, "an invertible normal matrix", "rank deficient", "no parameter covariance");
  const double dof = static_cast<double>(n - parameters);
  result.reduced_chi_square = 2.0 * summary.final_cost / dof;
  double c_ss = 0.0;
  covariance.GetCovarianceBlock(&slope, &slope, &c_ss);
  result.slope = slope;
  result.slope_sigma = std::sqrt(std::max(0.0, c_ss * result.reduced_chi_square));
  if (!through_origin) {
    double c_bb = 0.0;
    double c_sb = 0.0;
    covariance.GetCovarianceBlock(&intercept, &intercept, &c_bb);
    covariance.GetCovarianceBlock(&slope, &intercept, &c_sb);
    result.intercept = intercept;
    result.intercept_sigma = std::sqrt(std::max(0.0, c_bb * result.reduced_chi_square));
    result.slope_intercept_covariance = c_sb * result.reduced_chi_square;
  }
  if (!std::isfinite(result.slope_sigma) || !std::isfinite(result.intercept_sigma))
    fail(what, "finite uncertainties", "non-finite", "the covariance is not finite");
  return result;
}

}  // namespace rv::calib
