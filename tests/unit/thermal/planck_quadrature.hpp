#pragma once
// An independent reference for the Planck tests: B_λ integrated over wavelength (not over
// the reduced frequency x the library uses) by composite 20-point Gauss–Legendre quadrature
// in long double, the number of panels doubled until two successive results agree to
// 1e-16. On x86-64 long double has a 64-bit mantissa (1e-19) and exponents to 1e±4931, so
// even 1 K at 3 µm (B ≈ e^−4800) is an ordinary number here.
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

namespace rv::thermal::test {

using real = long double;

inline constexpr bool kLongDoubleHasRange = std::numeric_limits<real>::max_exponent10 > 4900;

// Nodes and weights of n-point Gauss–Legendre on [−1, 1] by Newton on P_n.
struct GaussLegendre {
  std::vector<real> nodes, weights;
  explicit GaussLegendre(int n) {
    for (int i = 1; i <= n; ++i) {
      real x = std::cos(std::numbers::pi_v<real> * (i - 0.25L) / (n + 0.5L));
      real derivative = 0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        real p0 = 1, p1 = x;
        for (int k = 2; k <= n; ++k) {
          const real p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        derivative = n * (x * p1 - p0) / (x * x - 1);
        const real dx = p1 / derivative;
        x -= dx;
        if (std::abs(dx) < 1e-19L)
          break;
      }
      nodes.push_back(x);
      weights.push_back(2 / ((1 - x * x) * derivative * derivative));
    }
  }
};

// B_λ in W m⁻² sr⁻¹ per metre of wavelength, λ in m.
inline real planck_per_m(real lambda_m, real temperature_k) {
  const real h = 6.62607015e-34L, c = 299792458.0L, k = 1.380649e-23L;
  return 2 * h * c * c / std::pow(lambda_m, 5) / std::expm1(h * c / (lambda_m * k * temperature_k));
}

// ∫_{lo}^{hi} f(λ) dλ (λ in m) to ~1e-16 relative.
inline real integrate(const std::function<real(real)>& f, real lo_m, real hi_m) {
  static const GaussLegendre rule(20);
  real previous = -1;
  for (int panels = 16; panels <= (1 << 18); panels *= 2) {
    const real width = (hi_m - lo_m) / panels;
    real sum = 0;
    for (int p = 0; p < panels; ++p) {
      const real mid = lo_m + (p + 0.5L) * width;
      for (std::size_t i = 0; i < rule.nodes.size(); ++i)
        sum += rule.weights[i] * f(mid + 0.5L * width * rule.nodes[i]);
    }
    sum *= 0.5L * width;
    if (previous > 0 && std::abs(sum - previous) <= 1e-16L * sum)
      return sum;
    previous = sum;
  }
  return std::numeric_limits<real>::quiet_NaN();  // did not converge: the test fails
}

inline real band_radiance_reference(real lo_nm, real hi_nm, real temperature_k) {
  return integrate([&](real l) { return planck_per_m(l, temperature_k); }, lo_nm * 1e-9L,
                   hi_nm * 1e-9L);
}

}  // namespace rv::thermal::test
