#pragma once
// Standard normal deviates by Box–Muller (Box & Muller 1958, Ann. Math. Stat. 29, 610) on
// the raw output of mt19937_64, whose sequence the C++ standard fixes: the same numbers on
// every platform (std::normal_distribution's are implementation-defined).
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace rv::test {

class NormalDeviates {
 public:
  explicit NormalDeviates(std::uint64_t seed) : engine_(seed) {}
  double operator()() {
    const double u1 = (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53;  // (0, 1)
    const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;          // [0, 1)
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace rv::test
