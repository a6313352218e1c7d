#pragma once
// The dimensionless Planck integrals ∫ t^m / (e^t − 1) dt (m = 2, 3) between any two limits
// 0 ≤ a < b ≤ ∞, returned as natural logarithms so that neither overflow nor underflow can
// occur: at 1 K and 3 µm the limit is x ≈ 4796 and ∫_x^∞ ≈ e^−4771 (a 0–3 µm band at 1 K
// is L ≈ e^−4790 W m⁻² sr⁻¹), far below the smallest double, yet its log is ordinary.
//
// Three regimes (the series switched at x = 1.5, where both reach full double precision):
//  - small x: ∫_0^x t^m/(e^t−1) dt = Σ_k B_k x^(k+m) / (k! (k+m)), the generating function
//    of the Bernoulli numbers t/(e^t−1) = Σ B_k t^k / k! integrated term by term (converges
//    for x < 2π; Abramowitz & Stegun 23.1.1);
//  - large x: ∫_x^∞ t^m/(e^t−1) dt = Σ_n e^(−nx) Σ_j m!/(m−j)! x^(m−j) / n^(j+1), expanding
//    1/(e^t−1) = Σ e^(−nt) and integrating each term exactly (Widger & Woodall 1976, Bull.
//    Am. Meteorol. Soc. 57:1217; for m = 3: e^(−nx)(x³/n + 3x²/n² + 6x/n³ + 6/n⁴)),
//    kept in log form as −x + ln Σ_n e^(−(n−1)x)(…).
//  - narrow intervals (b − a ≤ 1), where a difference of two series would cancel: 20-point
//    Gauss–Legendre on the integrand scaled by e^a, exact to rounding there.
// The two series meet in the total ∫_0^∞ = m! ζ(m+1) (π⁴/15 for m = 3, 2ζ(3) for m = 2).
#include <limits>

namespace rv::thermal {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// ln ∫_a^b t^m / (e^t − 1) dt for m ∈ {2, 3}, 0 ≤ a < b ≤ +∞. rv::Error otherwise.
double log_planck_integral(double a, double b, int moment);
// The same with the width b − a given by the caller, for narrow intervals whose width is
// known more accurately than the difference of the rounded limits (x = c2/(λT) at two
// close wavelengths: width = c2 (λ2 − λ1) / (λ1 λ2 T)). `width` must be within 1e-12 of
// b − a relative to b.
double log_planck_integral(double a, double b, double width, int moment);

}  // namespace rv::thermal
