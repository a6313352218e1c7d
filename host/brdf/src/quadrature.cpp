#include "rv/brdf/quadrature.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "rv/core/error.hpp"

namespace rv::brdf {

GaussLegendreRule gauss_legendre_rule(int n) {
  if (n < 1)
    throw Error({.field = "n", .expected = ">= 1", .got = std::to_string(n)},
                "Gauss–Legendre rule needs at least one node");
  GaussLegendreRule rule;
  const auto count = static_cast<std::size_t>(n);
  rule.nodes.resize(count);
  rule.weights.resize(count);
  const double nd = n;
  for (int i = 0; i < (n + 1) / 2; ++i) {
    // Initial guess (Tricomi): the i-th root of P_n near cos(π (i + 3/4) / (n + 1/2)).
    double x = std::cos(std::numbers::pi * (i + 0.75) / (nd + 0.5));
    double derivative = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      // Three-term recurrence (k+1) P_{k+1} = (2k+1) x P_k − k P_{k−1}.
      double p0 = 1.0;
      double p1 = x;
      for (int k = 1; k < n; ++k) {
        const double p2 = ((2.0 * k + 1.0) * x * p1 - k * p0) / (k + 1.0);
        p0 = p1;
        p1 = p2;
      }
      const double pn = n == 1 ? x : p1;
      const double pn_1 = n == 1 ? 1.0 : p0;
      derivative = nd * (x * pn - pn_1) / (x * x - 1.0);
      const double step = pn / derivative;
      x -= step;
      if (std::abs(step) < 1e-16)
        break;
    }
    const double w = 2.0 / ((1.0 - x * x) * derivative * derivative);
    const auto lo = static_cast<std::size_t>(i);
    const auto hi = count - 1 - lo;
    rule.nodes[lo] = -x;
    rule.nodes[hi] = x;
    rule.weights[lo] = w;
    rule.weights[hi] = w;
  }
  if (n % 2 == 1)
    rule.nodes[count / 2] = 0.0;
  return rule;
}

namespace {

// QUADPACK QK15: Kronrod abscissae (positive half, the G7 nodes are the odd-indexed ones),
// the K15 weights and the G7 weights.
constexpr std::array<double, 8> kXgk = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr std::array<double, 8> kWgk = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kWg = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Estimate {
  double kronrod;
  double gauss;
};

Estimate qk15(const std::function<double(double)>& f, double a, double b) {
  const double centre = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  auto value = [&](double x) {
    const double v = f(x);
    if (!std::isfinite(v)) {
      throw Error({.field = "integrand",
                   .expected = "a finite value",
                   .got = std::to_string(v) + " at x = " + std::to_string(x)},
                  "adaptive quadrature: integrand is not finite");
    }
    return v;
  };
  const double fc = value(centre);
  double kronrod = kWgk[7] * fc;
  double gauss = kWg[3] * fc;
  for (std::size_t j = 0; j < 7; ++j) {
    const double dx = half * kXgk[j];
    const double sum = value(centre - dx) + value(centre + dx);
    kronrod += kWgk[j] * sum;
    if (j % 2 == 1)
      gauss += kWg[j / 2] * sum;
  }
  return {kronrod * half, gauss * half};
}

double adaptive(const std::function<double(double)>& f, double a, double b, double tolerance,
                int depth, const AdaptiveOptions& options) {
  const Estimate e = qk15(f, a, b);
  if (std::abs(e.kronrod - e.gauss) <= tolerance)
    return e.kronrod;
  if (depth >= options.max_depth) {
    throw Error({.field = "integrand",
                 .expected = "convergence to " + std::to_string(tolerance),
                 .got = "error estimate " + std::to_string(std::abs(e.kronrod - e.gauss)) +
                        " on [" + std::to_string(a) + ", " + std::to_string(b) + "]"},
                "adaptive quadrature did not converge");
  }
  const double mid = 0.5 * (a + b);
  return adaptive(f, a, mid, 0.5 * tolerance, depth + 1, options) +
         adaptive(f, mid, b, 0.5 * tolerance, depth + 1, options);
}

}  // namespace

double integrate_adaptive(const std::function<double(double)>& f, double a, double b,
                          const AdaptiveOptions& options) {
  if (a == b)
    return 0.0;
  // The tolerance is set from a first coarse estimate so that the relative target applies to
  // the whole integral, not to each piece.
  const Estimate first = qk15(f, a, b);
  const double tolerance =
      std::max(options.absolute_tolerance, options.relative_tolerance * std::abs(first.kronrod));
  return adaptive(f, a, b, tolerance, 0, options);
}

}  // namespace rv::brdf
