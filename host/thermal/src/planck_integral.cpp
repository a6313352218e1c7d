// ln ∫_a^b t^m/(e^t − 1) dt by the Bernoulli series below x = 1.5 and the exponential
// (Widger & Woodall 1976) series above it; see planck_integral.hpp.
#include "rv/thermal/planck_integral.hpp"

#include <spdlog/fmt/fmt.h>

#include <array>
#include <cmath>
#include <numbers>

#include "rv/core/error.hpp"

namespace rv::thermal {
namespace {

// Where the two series meet. At 1.5 the Bernoulli series' terms fall as (1.5/2π)² ≈ 0.057
// per order (15 even orders reach 1e-20) and the exponential series' as e^−1.5 ≈ 0.22 per
// term (about 30 terms reach 1e-20).
constexpr double kSwitchX = 1.5;
// Intervals at most this wide in x are integrated directly (log_narrow): wider ones lose
// nothing to cancellation (F(b)/F(a) < e^−1 above the switch, and G(b) − G(a) is O(0.1)
// below it), narrower ones would lose log10(x / (b − a)) digits in a series difference.
constexpr double kNarrowWidth = 1.0;

// Even Bernoulli numbers B_2 … B_30 (Abramowitz & Stegun, Table 23.2), as exact fractions.
constexpr std::array<double, 15> kEvenBernoulli = {1.0 / 6.0,
                                                   -1.0 / 30.0,
                                                   1.0 / 42.0,
                                                   -1.0 / 30.0,
                                                   5.0 / 66.0,
                                                   -691.0 / 2730.0,
                                                   7.0 / 6.0,
                                                   -3617.0 / 510.0,
                                                   43867.0 / 798.0,
                                                   -174611.0 / 330.0,
                                                   854513.0 / 138.0,
                                                   -236364091.0 / 2730.0,
                                                   8553103.0 / 6.0,
                                                   -23749461029.0 / 870.0,
                                                   8615841276005.0 / 14322.0};

// ∫_0^x t^m/(e^t−1) dt = Σ_k B_k x^(k+m)/(k!(k+m)) for 0 ≤ x ≤ kSwitchX; only B_0 = 1,
// B_1 = −1/2 and the even B_k are non-zero.
double lower_series(double x, int moment) {
  if (x == 0.0)
    return 0.0;
  const double m = moment;
  const double xm = std::pow(x, m);
  double sum = xm / m - 0.5 * xm * x / (m + 1.0);
  double power_over_factorial = xm;  // x^(k+m) / k!, k even, updated below
  for (std::size_t j = 0; j < kEvenBernoulli.size(); ++j) {
    const double k = 2.0 * static_cast<double>(j + 1);
    power_over_factorial *= x * x / ((k - 1.0) * k);
    const double term = kEvenBernoulli[j] * power_over_factorial / (k + m);
    sum += term;
    if (std::abs(term) < 1e-20 * std::abs(sum))
      break;
  }
  return sum;
}

// ln S(x) where ∫_x^∞ t^m/(e^t−1) dt = e^−x S(x), S(x) = Σ_n e^(−(n−1)x) P_n(x),
// P_n(x) = Σ_j m!/(m−j)! x^(m−j) / n^(j+1); for x ≥ kSwitchX (all terms positive).
double log_upper_scaled(double x, int moment) {
  const double decay = std::exp(-x);
  double sum = 0.0;
  double weight = 1.0;  // e^(−(n−1)x)
  for (int n = 1; n <= 200; ++n) {
    const double inv_n = 1.0 / n;
    // Horner form of Σ_j m!/(m−j)! x^(m−j) n^−(j+1).
    double p = 0.0;
    if (moment == 3)
      p = inv_n * (x * x * x + inv_n * (3.0 * x * x + inv_n * (6.0 * x + inv_n * 6.0)));
    else
      p = inv_n * (x * x + inv_n * (2.0 * x + inv_n * 2.0));
    const double term = weight * p;
    sum += term;
    if (term < 1e-20 * sum)
      break;
    weight *= decay;
  }
  return std::log(sum);
}

// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n from the Chebyshev guess).
struct GaussLegendreRule {
  std::array<double, 20> nodes{}, weights{};
  GaussLegendreRule() {
    const int n = static_cast<int>(nodes.size());
    for (int i = 0; i < n; ++i) {
      double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
      double derivative = 1.0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        double p0 = 1.0, p1 = x;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        derivative = n * (x * p1 - p0) / (x * x - 1.0);
        const double step = p1 / derivative;
        x -= step;
        if (std::abs(step) < 1e-17)
          break;
      }
      nodes[static_cast<std::size_t>(i)] = x;
      weights[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * derivative * derivative);
    }
  }
};

// ln ∫_a^b for a narrow interval (b − a ≤ 1), where a difference of two series would
// cancel: 20-point Gauss–Legendre on e^−a ∫_a^b t^m e^−(t−a) / (1 − e^−t) dt. The integrand
// is analytic with its nearest poles at t = ±2πi, at least 4π half-widths away, so the rule
// is exact to rounding (Bernstein-ellipse bound: error ∝ ρ^−40, ρ ≈ 25 for width 1).
double log_narrow(double a, double width, int moment) {
  static const GaussLegendreRule rule;
  const double half = 0.5 * width, mid = a + half;
  double sum = 0.0;
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
    const double t = mid + half * rule.nodes[i];
    sum += rule.weights[i] * std::pow(t, moment) * std::exp(a - t) / -std::expm1(-t);
  }
  return -a + std::log(sum * half);
}

double upper(double x, int moment) {  // ∫_x^∞, x ≥ kSwitchX; 0 for x = ∞ or underflow
  if (std::isinf(x))
    return 0.0;
  return std::exp(-x + log_upper_scaled(x, moment));
}

}  // namespace

double log_planck_integral(double a, double b, int moment) {
  return log_planck_integral(a, b, b - a, moment);
}

double log_planck_integral(double a, double b, double width, int moment) {
  if (moment != 2 && moment != 3)
    throw Error(
        ErrorContext{.field = "moment", .expected = "2 or 3", .got = fmt::format("{}", moment)},
        "unsupported Planck integral");
  if (std::isnan(a) || std::isnan(b) || a < 0.0 || !(a < b))
    throw Error(ErrorContext{.field = "limits",
                             .expected = "0 <= a < b <= inf",
                             .got = fmt::format("a = {}, b = {}", a, b)},
                "bad Planck integral limits");
  if (!std::isinf(b) && !(std::abs(width - (b - a)) <= 1e-12 * b))
    throw Error(ErrorContext{.field = "width",
                             .expected = fmt::format("b - a = {}", b - a),
                             .got = fmt::format("{}", width)},
                "inconsistent Planck integral width");
  double result = 0.0;
  if (width <= kNarrowWidth) {
    result = log_narrow(a, width, moment);
  } else if (b <= kSwitchX) {
    // Both limits in the small-x regime: difference of the lower integrals.
    result = std::log(lower_series(b, moment) - lower_series(a, moment));
  } else if (a >= kSwitchX) {
    // Both in the large-x regime: ∫_a^b = F(a) (1 − F(b)/F(a)) with F(x) = e^−x S(x), all
    // in logs; F(b)/F(a) = exp(−(b − a) + ln S(b) − ln S(a)).
    const double log_fa = -a + log_upper_scaled(a, moment);
    if (std::isinf(b))
      return log_fa;
    const double log_ratio = -width + log_upper_scaled(b, moment) - log_upper_scaled(a, moment);
    result = log_fa + std::log(-std::expm1(log_ratio));
  } else {
    // Straddling the switch: [a, 1.5] by the lower series, [1.5, b] by the upper one.
    // Both parts are O(0.1 … 1), so plain doubles are safe.
    const double low = lower_series(kSwitchX, moment) - lower_series(a, moment);
    const double high = upper(kSwitchX, moment) - upper(b, moment);
    result = std::log(low + high);
  }
  if (!std::isfinite(result))
    throw Error(ErrorContext{.field = "limits",
                             .expected = "a band wide enough to resolve",
                             .got = fmt::format("a = {}, b = {}", a, b)},
                "Planck integral lost all precision");
  return result;
}

}  // namespace rv::thermal
