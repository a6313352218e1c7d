#pragma once
// Seeded noise for the simulators. std::mt19937_64 is fully specified by the standard; the
// Gaussian is drawn here (Box-Muller) rather than with std::normal_distribution, whose
// algorithm differs between standard libraries, so a seed gives the same stream everywhere.
#include <cstdint>
#include <random>

namespace rv::firmware::sensor_sim {

class SimRandom {
 public:
  explicit SimRandom(std::uint64_t seed) : engine_(seed) {}

  double uniform() noexcept;  // [0, 1)
  double uniform(double low, double high) noexcept;
  double gaussian(double sigma) noexcept;  // mean 0

 private:
  std::mt19937_64 engine_;
};

// A first-order Gauss-Markov (discrete Ornstein-Uhlenbeck) process: x <- a x + w, with
// a = exp(-dt / tau) and w drawn so that the stationary standard deviation is `sigma`. Used
// for position jitter and slowly wandering weather, which are correlated in time.
class GaussMarkov {
 public:
  GaussMarkov(double sigma, double time_constant_s) : sigma_(sigma), tau_s_(time_constant_s) {}
  double step(SimRandom& random, double dt_s) noexcept;
  double value() const noexcept { return value_; }

 private:
  double sigma_;
  double tau_s_;
  double value_ = 0.0;
  bool started_ = false;
};

}  // namespace rv::firmware::sensor_sim
