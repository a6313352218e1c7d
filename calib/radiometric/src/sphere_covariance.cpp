#include "sphere_covariance.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "rv/core/error.hpp"

namespace rv::calib::detail {

namespace {

// Row-major products of dense matrices: (n × k)(k × m).
std::vector<double> multiply(const std::vector<double>& a, const std::vector<double>& b,
                             std::size_t n, std::size_t k, std::size_t m) {
  std::vector<double> out(n * m, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t l = 0; l < k; ++l) {
      const double v = a[i * k + l];
      if (v == 0.0)
        continue;
      for (std::size_t j = 0; j < m; ++j)
        out[i * m + j] += v * b[l * m + j];
    }
  return out;
}

std::vector<double> transpose(const std::vector<double>& a, std::size_t n, std::size_t m) {
  std::vector<double> out(m * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j)
      out[j * n + i] = a[i * m + j];
  return out;
}

}  // namespace

CovarianceOutcome parameter_covariance(ceres::Problem& problem, const std::vector<double*>& blocks,
                                       const std::vector<ceres::ResidualBlockId>& residual_ids,
                                       const std::vector<std::size_t>& cluster_of,
                                       std::size_t clusters, double reduced_chi_square) {
  // Everything in the tangent space of the blocks' manifolds (a SubsetManifold holds some of
  // a block's entries): Problem::Evaluate's Jacobian has one column per tangent coordinate,
  // so the bread must too. The results are mapped back to the ambient (physical) coordinates
  // with each manifold's plus-Jacobian P: C = P C_t Pᵀ, zero rows for held entries.
  std::size_t pa = 0, pt = 0;
  for (double* b : blocks) {
    pa += static_cast<std::size_t>(problem.ParameterBlockSize(b));
    pt += static_cast<std::size_t>(problem.ParameterBlockTangentSize(b));
  }
  std::vector<double> plus(pa * pt, 0.0);  // P, pa × pt
  {
    std::size_t row = 0, col = 0;
    for (double* b : blocks) {
      const auto na = static_cast<std::size_t>(problem.ParameterBlockSize(b));
      const auto nt = static_cast<std::size_t>(problem.ParameterBlockTangentSize(b));
      std::vector<double> j(na * nt, 0.0);
      if (const ceres::Manifold* m = problem.GetManifold(b); m != nullptr) {
        m->PlusJacobian(b, j.data());
      } else {
        for (std::size_t i = 0; i < na; ++i)
          j[i * nt + i] = 1.0;
      }
      for (std::size_t i = 0; i < na; ++i)
        for (std::size_t k = 0; k < nt; ++k)
          plus[(row + i) * pt + col + k] = j[i * nt + k];
      row += na;
      col += nt;
    }
  }
  CovarianceOutcome out;
  std::vector<double> bread(pt * pt, 0.0);
  std::vector<const double*> const_blocks(blocks.begin(), blocks.end());
  {
    ceres::Covariance::Options options;
    options.algorithm_type = ceres::DENSE_SVD;
    ceres::Covariance covariance(options);
    if (covariance.Compute(const_blocks, &problem)) {
      out.method = "ceres::Covariance DENSE_SVD";
      covariance.GetCovarianceMatrixInTangentSpace(const_blocks, bread.data());
    } else {
      // Rank-deficient: the Moore–Penrose pseudo-inverse (null space dropped).
      options.null_space_rank = -1;
      ceres::Covariance pseudo(options);
      if (!pseudo.Compute(const_blocks, &problem))
        throw Error({.field = "covariance", .expected = "a computable normal matrix"},
                    "the parameter covariance cannot be computed");
      out.rank_deficient = true;
      out.method = "ceres::Covariance DENSE_SVD pseudo-inverse (rank-deficient)";
      pseudo.GetCovarianceMatrixInTangentSpace(const_blocks, bread.data());
    }
  }

  // Meat: per-cluster score u_g = Σ J_iᵀ r_i from the (robustified) residuals and Jacobian.
  ceres::Problem::EvaluateOptions evaluate;
  evaluate.parameter_blocks = blocks;
  evaluate.residual_blocks = residual_ids;
  evaluate.apply_loss_function = true;
  std::vector<double> residuals;
  ceres::CRSMatrix jacobian;
  double cost = 0.0;
  if (!problem.Evaluate(evaluate, &cost, &residuals, nullptr, &jacobian))
    throw Error({.field = "covariance", .expected = "an evaluable problem"},
                "residual evaluation failed");
  if (static_cast<std::size_t>(jacobian.num_cols) != pt)
    throw Error({.field = "covariance",
                 .expected = std::to_string(pt) + " Jacobian columns (tangent space)",
                 .got = std::to_string(jacobian.num_cols)},
                "the Jacobian does not match the parameter blocks");
  std::vector<double> score(clusters * pt, 0.0);
  for (int row = 0; row < jacobian.num_rows; ++row) {
    const auto r = static_cast<std::size_t>(row);
    double* u = &score[cluster_of[r] * pt];
    for (int k = jacobian.rows[r]; k < jacobian.rows[r + 1]; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      u[static_cast<std::size_t>(jacobian.cols[ku])] += jacobian.values[ku] * residuals[r];
    }
  }
  std::vector<double> meat(pt * pt, 0.0);
  std::size_t used = 0;
  for (std::size_t g = 0; g < clusters; ++g) {
    const double* u = &score[g * pt];
    bool any = false;
    for (std::size_t i = 0; i < pt; ++i)
      any = any || u[i] != 0.0;
    if (!any)
      continue;
    ++used;
    for (std::size_t i = 0; i < pt; ++i)
      for (std::size_t j = 0; j < pt; ++j)
        meat[i * pt + j] += u[i] * u[j];
  }
  const double correction =
      used > 1 ? static_cast<double>(used) / static_cast<double>(used - 1) : 1.0;
  std::vector<double> sandwich = multiply(multiply(bread, meat, pt, pt, pt), bread, pt, pt, pt);
  for (double& v : sandwich)
    v *= correction;
  std::vector<double> model = bread;
  for (double& v : model)
    v *= reduced_chi_square;
  const std::vector<double> plus_t = transpose(plus, pa, pt);
  out.model = multiply(multiply(plus, model, pa, pt, pt), plus_t, pa, pt, pa);
  out.cluster = multiply(multiply(plus, sandwich, pa, pt, pt), plus_t, pa, pt, pa);
  for (std::size_t i = 0; i < pa * pa; ++i)
    if (!std::isfinite(out.model[i]) || !std::isfinite(out.cluster[i]))
      throw Error({.field = "covariance", .expected = "finite values"},
                  "the parameter covariance is not finite");
  return out;
}

}  // namespace rv::calib::detail
