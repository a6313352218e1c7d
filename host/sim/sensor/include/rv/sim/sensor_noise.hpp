#pragma once
// Random numbers for the sensor model. The engine (SplitMix64) and the distributions are
// written here rather than taken from <random>, whose distribution algorithms differ between
// standard libraries, so a seed gives the same frame with any compiler and library.
#include <cstdint>

#include "rv/core/splitmix64.hpp"

namespace rv::sim {

// The SplitMix64 mixer (rv/core/splitmix64.hpp) derives independent seeds.
inline constexpr std::uint64_t kGoldenGamma = kSplitMix64Gamma;
constexpr std::uint64_t splitmix_finalizer(std::uint64_t z) noexcept {
  return splitmix64_finalizer(z);
}
constexpr std::uint64_t mix64(std::uint64_t z) noexcept {
  return splitmix64(z);
}
constexpr std::uint64_t hash_combine(std::uint64_t a, std::uint64_t b) noexcept {
  return mix64(a ^ mix64(b));
}
using rv::unit_interval;
// A standard normal from two independent 64-bit words (Box & Muller, Ann. Math. Stat. 29,
// 610, 1958): z = √(−2 ln u₁) cos(2π u₂), u₁ in (0, 1].
double normal_from_bits(std::uint64_t bits1, std::uint64_t bits2) noexcept;

// Poisson means above this are drawn from the normal approximation with a continuity
// correction (see NoiseStream::poisson); below it the draw is exact.
inline constexpr double kPoissonNormalAbove = 1.0e6;

// One stream of random draws (one per image row, so rows can run in parallel). The engine is
// SplitMix64 (Steele, Lea & Flood 2014): state += 0x9e3779b97f4a7c15, output mix64(state);
// period 2⁶⁴, passes BigCrush, and costs about a nanosecond a draw (std::mt19937_64 took a
// sixth of the frame time).
class NoiseStream {
 public:
  explicit NoiseStream(std::uint64_t seed) : state_(mix64(seed)) {}

  std::uint64_t next_bits() noexcept {
    state_ += kGoldenGamma;
    return splitmix_finalizer(state_);
  }
  double uniform() noexcept { return unit_interval(next_bits()); }  // [0, 1)
  // Standard normal, Marsaglia polar method (Marsaglia & Bray, SIAM Review 6, 260, 1964).
  double normal() noexcept;
  // A Poisson count with mean `mean` (≥ 0, finite), returned as a double because saturated
  // photosites can be asked for far more than 2⁶³ electrons:
  //   mean < 10          multiplication method (Knuth, TAOCP vol. 2, 3rd ed., §3.4.1 F);
  //   10 ≤ mean ≤ 1e6    transformed rejection PTRS (Hörmann, "The transformed rejection
  //                      method for generating Poisson random variables", Insurance: Math.
  //                      and Economics 12, 39–45, 1993), exact;
  //   mean > 1e6         round(mean + √mean · z) clipped at 0, the normal approximation with
  //                      continuity correction (rounding to the nearest integer). Its
  //                      skewness error is 1/√mean ≤ 1e-3; only saturated photosites of
  //                      sensors with full wells below 1e6 e go there.
  double poisson(double mean) noexcept;

 private:
  std::uint64_t state_;
  double spare_normal_ = 0.0;
  bool has_spare_ = false;
};

// ln Γ(x) for x ≥ 1 by the Stirling series (Abramowitz & Stegun 6.1.41) after shifting the
// argument to x ≥ 10 with Γ(x + 1) = x Γ(x); absolute error below 1e-12. (std::lgamma
// writes the global signgam in glibc, a data race when rows run in parallel.)
double log_gamma(double x) noexcept;

}  // namespace rv::sim
