#include "rv/calib/colour_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ceres/ceres.h>
#include <spdlog/fmt/fmt.h>
#include <Eigen/Dense>

#include "rv/color/delta_e.hpp"
#include "rv/core/error.hpp"

namespace rv::calib {
namespace {

// Residual of one patch in XYZ for a model with kTerms terms: (M f − XYZ), 3 values.
// Parameter block: M column-major per term, m[3 j + i] = M(i, j), dimensionless.
template <int kTerms>
struct XyzResidual {
  std::array<double, static_cast<std::size_t>(kTerms)> f;
  color::XYZ target;
  template <typename T>
  bool operator()(const T* m, T* r) const {
    const std::array<double, 3> t{target.X, target.Y, target.Z};
    for (int i = 0; i < 3; ++i) {
      T sum = T(0);
      for (int j = 0; j < kTerms; ++j)
        sum += m[3 * j + i] * f[static_cast<std::size_t>(j)];
      r[i] = sum - t[static_cast<std::size_t>(i)];
    }
    return true;
  }
};

// Residual ΔE00(Lab(M f), Lab_ref): one value per patch (ΔE00 units).
template <int kTerms>
struct De00Residual {
  std::array<double, static_cast<std::size_t>(kTerms)> f;
  color::Lab target;
  color::XYZ white;
  bool operator()(const double* m, double* r) const {
    std::array<double, 3> xyz{};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < kTerms; ++j)
        xyz[static_cast<std::size_t>(i)] += m[3 * j + i] * f[static_cast<std::size_t>(j)];
    }
    if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
      return false;
    const auto lab = color::xyz_to_lab({xyz[0], xyz[1], xyz[2]}, white);
    r[0] = color::delta_e_ciede2000(lab, target);
    return true;
  }
};

struct Problem {
  std::vector<std::vector<double>> terms;  // f(x_p) per used patch
  std::vector<color::XYZ> targets;
  color::XYZ white;
};

template <int kTerms>
void solve_with_ceres(const Problem& p, FitObjective objective, std::vector<double>& m,
                      ColourFit* report) {
  ceres::Problem problem;
  for (std::size_t i = 0; i < p.terms.size(); ++i) {
    std::array<double, static_cast<std::size_t>(kTerms)> f{};
    std::copy(p.terms[i].begin(), p.terms[i].end(), f.begin());
    if (objective == FitObjective::xyz_least_squares) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<XyzResidual<kTerms>, 3, 3 * kTerms>(
                                   new XyzResidual<kTerms>{f, p.targets[i]}),
                               nullptr, m.data());
    } else {
      const auto lab = color::xyz_to_lab(p.targets[i], p.white);
      problem.AddResidualBlock(
          new ceres::NumericDiffCostFunction<De00Residual<kTerms>, ceres::CENTRAL, 1, 3 * kTerms>(
              new De00Residual<kTerms>{f, lab, p.white}),
          nullptr, m.data());
    }
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 200;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-14;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (report) {
    report->iterations = static_cast<int>(summary.iterations.size());
    report->initial_cost = summary.initial_cost;
    report->final_cost = summary.final_cost;
    report->solver_message = summary.BriefReport();
  }
}

// Exact least squares (column-pivoting QR), then Ceres on the chosen objective.
ColourModel fit_model(const Problem& p, const FitOptions& o, double input_scale,
                      ColourFit* report) {
  const std::size_t t = term_count(o.kind);
  Eigen::MatrixXd a(static_cast<Eigen::Index>(p.terms.size()), static_cast<Eigen::Index>(t));
  Eigen::MatrixXd y(static_cast<Eigen::Index>(p.terms.size()), 3);
  for (std::size_t i = 0; i < p.terms.size(); ++i) {
    for (std::size_t j = 0; j < t; ++j)
      a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = p.terms[i][j];
    y.row(static_cast<Eigen::Index>(i)) << p.targets[i].X, p.targets[i].Y, p.targets[i].Z;
  }
  const Eigen::MatrixXd mt = a.colPivHouseholderQr().solve(y);  // t × 3
  std::vector<double> m(3 * t);
  for (std::size_t j = 0; j < t; ++j) {
    for (std::size_t i = 0; i < 3; ++i)
      m[3 * j + i] = mt(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i));
  }
  switch (o.kind) {
    case ColourModelKind::linear3x3:
      solve_with_ceres<3>(p, o.objective, m, report);
      break;
    case ColourModelKind::root_polynomial2:
      solve_with_ceres<6>(p, o.objective, m, report);
      break;
    case ColourModelKind::polynomial2:
      solve_with_ceres<9>(p, o.objective, m, report);
      break;
  }
  ColourModel model{.kind = o.kind, .input_scale = input_scale, .columns = {}};
  for (std::size_t j = 0; j < t; ++j) {
    const std::array<double, 3> col{m[3 * j], m[3 * j + 1], m[3 * j + 2]};
    if (!std::isfinite(col[0]) || !std::isfinite(col[1]) || !std::isfinite(col[2])) {
      throw Error({.field = to_string(o.kind), .expected = "finite coefficients"},
                  "the colour fit diverged");
    }
    model.columns.push_back(col);
  }
  return model;
}

double scaled_condition_number(const Problem& p, std::size_t t) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(p.terms.size()), static_cast<Eigen::Index>(t));
  for (std::size_t i = 0; i < p.terms.size(); ++i) {
    for (std::size_t j = 0; j < t; ++j)
      a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = p.terms[i][j];
  }
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    const double norm = a.col(j).norm();
    if (norm > 0)
      a.col(j) /= norm;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a);
  const auto& s = svd.singularValues();
  const double smax = s(0);
  const double smin = s(s.size() - 1);
  // A rank-deficient matrix is reported at 1/ε (ε = 2.2e-16), not as infinity.
  const double floor = smax * std::numeric_limits<double>::epsilon();
  return smax > 0 ? smax / std::max(smin, floor) : 1.0 / std::numeric_limits<double>::epsilon();
}

}  // namespace

std::string to_string(FitObjective objective) {
  return objective == FitObjective::xyz_least_squares ? "xyz-least-squares" : "ciede2000";
}
ErrorSummary summarise(std::vector<double> v) {
  if (v.empty())
    throw Error("summarise: no values");
  for (const double x : v) {
    if (!std::isfinite(x))
      throw Error("summarise: a colour difference is not finite");
  }
  std::sort(v.begin(), v.end());
  const auto quantile = [&v](double q) {
    const double h = q * static_cast<double>(v.size() - 1);  // Hyndman & Fan type 7
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  double sum = 0;
  for (const double x : v)
    sum += x;
  return {.mean = sum / static_cast<double>(v.size()),
          .median = quantile(0.5),
          .p95 = quantile(0.95),
          .max = v.back(),
          .count = v.size()};
}

ColourFit fit_colour_model(const std::vector<std::array<double, 3>>& measured,
                           const std::vector<color::XYZ>& reference, const color::XYZ& white,
                           const std::vector<bool>& used, const FitOptions& options) {
  const std::size_t n = measured.size();
  const std::size_t t = term_count(options.kind);
  if (reference.size() != n || used.size() != n) {
    throw Error({.field = "patches", .expected = "as many references and flags as measurements"},
                "colour fit: inconsistent inputs");
  }
  std::vector<std::size_t> train;
  double scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < 3; ++c) {
      if (!std::isfinite(measured[i][c])) {
        throw Error({.field = "patch " + std::to_string(i + 1), .expected = "finite camera values"},
                    "colour fit: non-finite measurement");
      }
    }
    if (!used[i])
      continue;
    train.push_back(i);
    scale = std::max({scale, measured[i][0], measured[i][1], measured[i][2]});
  }
  if (train.size() < t) {
    throw Error({.field = to_string(options.kind),
                 .expected = "at least " + std::to_string(t) + " usable patches",
                 .got = std::to_string(train.size())},
                "too few usable patches for the colour model");
  }
  if (!(scale > 0.0))
    throw Error("colour fit: every usable patch is black");

  const auto problem_of = [&](const std::vector<std::size_t>& idx) {
    Problem p{.terms = {}, .targets = {}, .white = white};
    for (const std::size_t i : idx) {
      const std::array<double, 3> x{measured[i][0] / scale, measured[i][1] / scale,
                                    measured[i][2] / scale};
      p.terms.push_back(model_terms(options.kind, x));
      p.targets.push_back(reference[i]);
    }
    return p;
  };

  ColourFit fit;
  fit.options = options;
  const Problem all = problem_of(train);
  fit.model = fit_model(all, options, scale, &fit);
  fit.condition_number = scaled_condition_number(all, t);
  if (options.kind == ColourModelKind::linear3x3 &&
      options.objective == FitObjective::xyz_least_squares && all.terms.size() > 3) {
    Eigen::Matrix3d xtx = Eigen::Matrix3d::Zero();
    double rss = 0.0;
    for (std::size_t i = 0; i < all.terms.size(); ++i) {
      const Eigen::Vector3d x(all.terms[i][0], all.terms[i][1], all.terms[i][2]);
      xtx += x * x.transpose();
      const double predicted = fit.model.columns[0][1] * x[0] + fit.model.columns[1][1] * x[1] +
                               fit.model.columns[2][1] * x[2];
      rss += (all.targets[i].Y - predicted) * (all.targets[i].Y - predicted);
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(xtx);
    if (lu.isInvertible()) {
      const Eigen::Matrix3d cov = rss / static_cast<double>(all.terms.size() - 3) * lu.inverse();
      std::array<std::array<double, 3>, 3> c{};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          c[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = cov(i, j);
      fit.model.y_row_covariance = c;
    }
  }

  std::vector<double> ab, e00, loo_ab, loo_00, half;
  for (std::size_t i = 0; i < n; ++i) {
    PatchFitError e{.index = i, .used = used[i]};
    e.predicted = color::xyz_to_lab(fit.model.apply(measured[i]), white);
    const auto ref_lab = color::xyz_to_lab(reference[i], white);
    e.de_ab = color::delta_e_cie76(e.predicted, ref_lab);
    e.de_00 = color::delta_e_ciede2000(e.predicted, ref_lab);
    if (used[i]) {
      ab.push_back(e.de_ab);
      e00.push_back(e.de_00);
      const std::array<double, 3> h{0.5 * measured[i][0], 0.5 * measured[i][1],
                                    0.5 * measured[i][2]};
      const auto xyz_half = fit.model.apply(h);
      const auto lab_half =
          color::xyz_to_lab({2 * xyz_half.X, 2 * xyz_half.Y, 2 * xyz_half.Z}, white);
      half.push_back(color::delta_e_ciede2000(lab_half, ref_lab));
    }
    fit.patches.push_back(e);
  }
  fit.train_ab = summarise(ab);
  fit.train_00 = summarise(e00);
  fit.half_exposure_mean_de00 = summarise(half).mean;
  fit.exposure_change_de00 = fit.half_exposure_mean_de00 - fit.train_00.mean;
  fit.exposure_invariant = std::abs(fit.exposure_change_de00) <= 1e-6;

  if (options.leave_one_out && train.size() > t) {
    for (const std::size_t left : train) {
      std::vector<std::size_t> rest;
      for (const std::size_t i : train) {
        if (i != left)
          rest.push_back(i);
      }
      const ColourModel m = fit_model(problem_of(rest), options, scale, nullptr);
      const auto lab = color::xyz_to_lab(m.apply(measured[left]), white);
      const auto ref_lab = color::xyz_to_lab(reference[left], white);
      fit.patches[left].loo_de_ab = color::delta_e_cie76(lab, ref_lab);
      fit.patches[left].loo_de_00 = color::delta_e_ciede2000(lab, ref_lab);
      loo_ab.push_back(*fit.patches[left].loo_de_ab);
      loo_00.push_back(*fit.patches[left].loo_de_00);
    }
    fit.loo_ab = summarise(loo_ab);
    fit.loo_00 = summarise(loo_00);
  } else if (options.leave_one_out) {
    fit.warnings.push_back("leave-one-out skipped: no more usable patches than model terms");
  }
  if (fit.condition_number > options.condition_warning) {
    fit.warnings.push_back(fmt::format(
        "ill-conditioned: scaled condition number {:.3g} > {:.3g} (training colours nearly "
        "collinear; coefficients poorly determined)",
        fit.condition_number, options.condition_warning));
  }
  if (train.size() < 2 * t) {
    fit.warnings.push_back(fmt::format("only {} usable patches for {} terms", train.size(), t));
  }
  if (!fit.exposure_invariant) {
    fit.warnings.push_back(
        fmt::format("exposure-dependent: halving the exposure changes the mean ΔE00 by {:+.3g}",
                    fit.exposure_change_de00));
  }
  return fit;
}

}  // namespace rv::calib
