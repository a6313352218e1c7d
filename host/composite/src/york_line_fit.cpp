#include "rv/composite/york_line_fit.hpp"

#include <cmath>
#include <string>

#include "rv/core/error.hpp"

namespace rv::composite {
namespace {

constexpr std::size_t kMaxIterations = 200;
constexpr double kSlopeTolerance = 1e-14;

void check_points(std::span<const YorkPoint> points) {
  if (points.size() < 2) {
    throw Error(
        {.field = "points", .expected = "at least 2 points", .got = std::to_string(points.size())},
        "a straight-line fit needs two points or more");
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.sigma_x) &&
                        std::isfinite(p.sigma_y) && std::isfinite(p.correlation);
    if (!finite || p.sigma_x < 0.0 || p.sigma_y < 0.0 || std::abs(p.correlation) > 1.0) {
      throw Error({.field = "points[" + std::to_string(i) + "]",
                   .expected = "finite x, y, standard errors ≥ 0 and |r| ≤ 1"},
                  "invalid point for the straight-line fit");
    }
  }
}

// W_i = 1 / (σ_y² + b² σ_x² − 2 b r σ_x σ_y): York 2004 eq. (3) written with variances
// instead of the weights ω = 1/σ², so that an exact coordinate (σ = 0) needs no infinity.
double point_weight(const YorkPoint& p, double slope, std::size_t index) {
  const double variance = p.sigma_y * p.sigma_y + slope * slope * p.sigma_x * p.sigma_x -
                          2.0 * slope * p.correlation * p.sigma_x * p.sigma_y;
  if (!(variance > 0.0) || !std::isfinite(1.0 / variance)) {
    throw Error({.field = "points[" + std::to_string(index) + "]",
                 .expected = "a non-zero error in y − b x"},
                "the straight-line fit cannot weight a point without error");
  }
  return 1.0 / variance;
}

}  // namespace

YorkLineFit york_line_fit(std::span<const YorkPoint> points) {
  check_points(points);
  const std::size_t n = points.size();
  // Step 1: a first guess from ordinary least squares.
  double x_mean = 0.0, y_mean = 0.0;
  for (const auto& p : points) {
    x_mean += p.x;
    y_mean += p.y;
  }
  x_mean /= static_cast<double>(n);
  y_mean /= static_cast<double>(n);
  double sxx = 0.0, sxy = 0.0;
  for (const auto& p : points) {
    sxx += (p.x - x_mean) * (p.x - x_mean);
    sxy += (p.x - x_mean) * (p.y - y_mean);
  }
  if (!(sxx > 0.0)) {
    throw Error({.field = "points", .expected = "x values that differ"},
                "a straight line cannot be fitted when every x is the same");
  }
  double slope = sxy / sxx;

  YorkLineFit fit;
  std::vector<double> w(n), beta(n);
  double x_bar = 0.0, y_bar = 0.0, w_sum = 0.0;
  // Steps 3–4: the weights W_i at slope b and the weighted centroid (X̄, Ȳ), eq. (4).
  const auto weigh = [&](double b) {
    w_sum = 0.0;
    x_bar = 0.0;
    y_bar = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      w[i] = point_weight(points[i], b, i);
      w_sum += w[i];
      x_bar += w[i] * points[i].x;
      y_bar += w[i] * points[i].y;
    }
    x_bar /= w_sum;
    y_bar /= w_sum;
  };
  // Step 5: β_i = W_i [U_i/ω_Y + b V_i/ω_X − (b U_i + V_i) r_i/α_i], eq. (6), with 1/ω = σ²
  // and 1/α = σ_x σ_y; U_i, V_i about the centroid.
  const auto beta_of = [&](std::size_t i, double b) {
    const auto& p = points[i];
    const double u = p.x - x_bar, v = p.y - y_bar;
    return w[i] * (u * p.sigma_y * p.sigma_y + b * v * p.sigma_x * p.sigma_x -
                   (b * u + v) * p.correlation * p.sigma_x * p.sigma_y);
  };
  bool converged = false;
  for (std::size_t iteration = 1; iteration <= kMaxIterations; ++iteration) {
    weigh(slope);
    // Step 6: the improved slope b = Σ W β V / Σ W β U, eq. (5).
    double numerator = 0.0, denominator = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      beta[i] = beta_of(i, slope);
      numerator += w[i] * beta[i] * (points[i].y - y_bar);
      denominator += w[i] * beta[i] * (points[i].x - x_bar);
    }
    if (!(std::abs(denominator) > 0.0) || !std::isfinite(numerator / denominator)) {
      throw Error({.field = "points", .expected = "x values that differ beyond their errors"},
                  "the straight-line fit is ill-conditioned");
    }
    const double next = numerator / denominator;
    fit.iterations = iteration;
    const bool small_step = std::abs(next - slope) <= kSlopeTolerance * std::abs(next);
    slope = next;
    if (small_step || next == 0.0) {
      converged = true;
      break;
    }
  }
  if (!converged) {
    throw Error({.field = "points", .expected = "a slope that converges within 200 iterations"},
                "the straight-line fit did not converge");
  }
  // Final weights and β at the converged slope, then steps 7–8: a = Ȳ − b X̄, the adjusted
  // x_i = X̄ + β_i, and σ_b² = 1 / Σ W_i u_i², σ_a² = 1/ΣW + x̄² σ_b², eq. (13).
  weigh(slope);
  double x_adjusted_bar = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    beta[i] = beta_of(i, slope);
    x_adjusted_bar += w[i] * (x_bar + beta[i]);
  }
  x_adjusted_bar /= w_sum;
  double wuu = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = x_bar + beta[i] - x_adjusted_bar;
    wuu += w[i] * u * u;
  }
  if (!(wuu > 0.0)) {
    throw Error({.field = "points", .expected = "x values that differ beyond their errors"},
                "the straight-line fit is ill-conditioned");
  }
  fit.slope = slope;
  fit.intercept = y_bar - slope * x_bar;
  const double var_slope = 1.0 / wuu;
  fit.sigma_slope = std::sqrt(var_slope);
  fit.sigma_intercept = std::sqrt(1.0 / w_sum + x_adjusted_bar * x_adjusted_bar * var_slope);
  fit.covariance = -x_adjusted_bar * var_slope;
  fit.weights = w;
  fit.residuals.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    fit.residuals[i] = points[i].y - fit.intercept - slope * points[i].x;
    fit.chi_square += w[i] * fit.residuals[i] * fit.residuals[i];
  }
  fit.degrees_of_freedom = n - 2;
  fit.reduced_chi_square =
      n > 2 ? fit.chi_square / static_cast<double>(fit.degrees_of_freedom) : 0.0;
  const bool finite = std::isfinite(fit.slope) && std::isfinite(fit.intercept) &&
                      std::isfinite(fit.sigma_slope) && std::isfinite(fit.sigma_intercept) &&
                      std::isfinite(fit.covariance) && std::isfinite(fit.chi_square);
  if (!finite) {
    throw Error({.field = "points", .expected = "values whose fit stays finite"},
                "the straight-line fit overflowed");
  }
  return fit;
}

}  // namespace rv::composite
