#pragma once
// SplitMix64, the project's one counter-based random-number mixer (issue 23: it was written
// out in four places). G. L. Steele, D. Lea and C. H. Flood, "Fast splittable pseudorandom
// number generators", OOPSLA 2014; the constants of S. Vigna's splitmix64.c. A bijective
// 64-bit mixer: hashing (seed, pixel, sample, …) through it gives draws that depend only on
// those numbers, never on thread count or visiting order, and are the same with every
// compiler and standard library (unlike <random>'s distributions).
#include <cstdint>

namespace rv {

// The Weyl increment: 2⁶⁴ / φ, odd.
inline constexpr std::uint64_t kSplitMix64Gamma = 0x9e3779b97f4a7c15ULL;

// The output function alone (the "finaliser", a variant of MurmurHash3's fmix64).
constexpr std::uint64_t splitmix64_finalizer(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30U)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27U)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31U);
}

// One SplitMix64 step from state z: the finaliser of z + γ.
constexpr std::uint64_t splitmix64(std::uint64_t z) noexcept {
  return splitmix64_finalizer(z + kSplitMix64Gamma);
}

// The top 53 bits of `bits` as a double in [0, 1).
constexpr double unit_interval(std::uint64_t bits) noexcept {
  return static_cast<double>(bits >> 11U) * 0x1.0p-53;
}

}  // namespace rv
