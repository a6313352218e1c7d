#include "rv/sim/gauss_legendre.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "rv/core/error.hpp"

namespace rv::sim {

QuadratureRule gauss_legendre_unit_interval(std::size_t n) {
  if (n == 0 || n > 1000) {
    throw Error({.field = "nodes", .expected = "1 to 1000 nodes", .got = std::to_string(n)},
                "Gauss-Legendre rule undefined");
  }
  const double count = static_cast<double>(n);
  QuadratureRule rule{std::vector<double>(n), std::vector<double>(n)};
  for (std::size_t i = 0; i < (n + 1) / 2; ++i) {
    // i-th root of P_n on [−1, 1], counted from +1.
    double x = std::cos(std::numbers::pi * (static_cast<double>(i) + 0.75) / (count + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      // P_n(x) by the three-term recurrence (j+1) P_{j+1} = (2j+1) x P_j − j P_{j−1}.
      double p_previous = 1.0;
      double p = x;
      for (std::size_t j = 1; j < n; ++j) {
        const double jj = static_cast<double>(j);
        const double p_next = ((2.0 * jj + 1.0) * x * p - jj * p_previous) / (jj + 1.0);
        p_previous = p;
        p = p_next;
      }
      if (n == 1) {
        p = x;
        p_previous = 1.0;
      }
      derivative = count * (x * p - p_previous) / (x * x - 1.0);  // P_n'(x)
      const double step = p / derivative;
      x -= step;
      if (std::abs(step) < 1e-16)
        break;
    }
    const double weight = 2.0 / ((1.0 - x * x) * derivative * derivative);
    // Map [−1, 1] to [0, 1]: node (1 ± x)/2, weight w/2; store ascending.
    rule.nodes[n - 1 - i] = 0.5 * (1.0 + x);
    rule.weights[n - 1 - i] = 0.5 * weight;
    rule.nodes[i] = 0.5 * (1.0 - x);
    rule.weights[i] = 0.5 * weight;
  }
  return rule;
}

}  // namespace rv::sim
