#pragma once
// A simulated CLOCK_MONOTONIC in nanoseconds: it moves only when the test or the simulation
// advances it, so timing tests are exact and take no real time. Shared (std::shared_ptr)
// by every simulated part of one rig.
#include <cstdint>

namespace rv::firmware {

class SimulatedClock {
 public:
  explicit SimulatedClock(std::int64_t start_ns = 1'000'000'000) noexcept : now_ns_(start_ns) {}

  std::int64_t now_ns() const noexcept { return now_ns_; }
  // Moves the clock forward to `t_ns`; a time in the past leaves it where it is (the clock
  // never runs backwards).
  void advance_to(std::int64_t t_ns) noexcept {
    if (t_ns > now_ns_)
      now_ns_ = t_ns;
  }
  void advance_by(std::int64_t duration_ns) noexcept {
    if (duration_ns > 0)
      now_ns_ += duration_ns;
  }

 private:
  std::int64_t now_ns_;
};

}  // namespace rv::firmware
