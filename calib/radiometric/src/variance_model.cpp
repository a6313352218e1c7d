#include "variance_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "rv/core/error.hpp"

namespace rv::calib::detail {
namespace {

constexpr double kQuantisationVariance_dn2 = 1.0 / 12.0;

// Least squares for (a, b, c) over the selected points: 3 × 3 normal equations (Cramer).
std::array<double, 3> solve_quadratic(const std::vector<double>& s, const std::vector<double>& v,
                                      const std::vector<bool>& use, const std::vector<double>& w) {
  std::array<std::array<double, 3>, 3> m{};
  std::array<double, 3> rhs{};
  double scale = 1.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    scale = std::max(scale, std::abs(s[i]));
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!use[i])
      continue;
    const double x = s[i] / scale;
    const std::array<double, 3> basis{1.0, x, x * x};
    for (std::size_t r = 0; r < 3; ++r) {
      rhs[r] += w[i] * basis[r] * v[i];
      for (std::size_t c = 0; c < 3; ++c)
        m[r][c] += w[i] * basis[r] * basis[c];
    }
  }
  const auto det3 = [](const std::array<std::array<double, 3>, 3>& a) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
           a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  const double det = det3(m);
  std::array<double, 3> x{};
  if (std::abs(det) < 1e-12 * std::max(1.0, m[0][0] * m[1][1] * m[2][2])) {
    // Signals too alike for a slope: a constant variance.
    double sum = 0.0, n = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (use[i]) {
        sum += v[i];
        n += 1.0;
      }
    x[0] = n > 0.0 ? sum / n : kQuantisationVariance_dn2;
    return x;
  }
  for (std::size_t k = 0; k < 3; ++k) {
    auto mk = m;
    for (std::size_t r = 0; r < 3; ++r)
      mk[r][k] = rhs[r];
    x[k] = det3(mk) / det;
  }
  return {x[0], x[1] / scale, x[2] / (scale * scale)};
}

}  // namespace

double predicted_variance_dn2(const NoiseModel& model, double signal_dn) {
  const double s = std::max(0.0, signal_dn);
  return std::max(kQuantisationVariance_dn2, model.read_variance_dn2 + model.shot_dn_per_e * s +
                                                 model.prnu_rel * model.prnu_rel * s * s);
}

NoiseModel fit_variance_model(const std::vector<double>& signal_dn,
                              const std::vector<double>& variance_dn2) {
  if (signal_dn.empty() || signal_dn.size() != variance_dn2.size())
    throw Error({.field = "variance model", .expected = "block statistics"},
                "no blocks for the noise model");
  std::vector<bool> use(signal_dn.size(), true);
  std::vector<double> weight(signal_dn.size(), 1.0);
  NoiseModel model;
  // Iteratively reweighted least squares: a sample variance of n values scatters by
  // var × √(2/(n − 1)), so the weights are 1 / predicted². The first pass is unweighted;
  // the outlier cut (9 × predicted) is applied from the second pass on.
  for (int pass = 0; pass < 4; ++pass) {
    const std::array<double, 3> abc = solve_quadratic(signal_dn, variance_dn2, use, weight);
    model.read_variance_dn2 = std::max(kQuantisationVariance_dn2, abc[0]);
    model.shot_dn_per_e = std::max(0.0, abc[1]);
    model.prnu_rel = std::sqrt(std::max(0.0, abc[2]));
    for (std::size_t i = 0; i < use.size(); ++i) {
      const double predicted = predicted_variance_dn2(model, signal_dn[i]);
      use[i] = variance_dn2[i] <= 9.0 * predicted;
      weight[i] = 1.0 / (predicted * predicted);
    }
  }
  if (!std::isfinite(model.read_variance_dn2) || !std::isfinite(model.shot_dn_per_e) ||
      !std::isfinite(model.prnu_rel))
    throw Error({.field = "variance model", .expected = "finite coefficients"},
                "noise model fit failed");
  return model;
}

}  // namespace rv::calib::detail
