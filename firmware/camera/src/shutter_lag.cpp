#include "rv/firmware/shutter_lag.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "rv/core/error.hpp"

namespace rv::firmware {

ShutterLagModel::ShutterLagModel(double mean_ms, double jitter_ms, std::uint64_t seed)
    : mean_ms_(mean_ms), jitter_ms_(jitter_ms), engine_(seed) {
  if (!std::isfinite(mean_ms) || mean_ms < 0.0) {
    throw Error(ErrorContext{.field = "shutter lag mean",
                             .expected = "a finite lag >= 0 ms",
                             .got = std::to_string(mean_ms)},
                "invalid simulated shutter lag");
  }
  if (!std::isfinite(jitter_ms) || jitter_ms < 0.0) {
    throw Error(ErrorContext{.field = "shutter lag jitter",
                             .expected = "a finite standard deviation >= 0 ms",
                             .got = std::to_string(jitter_ms)},
                "invalid simulated shutter lag");
  }
}

double ShutterLagModel::uniform_open() {
  // 53 random bits → [0, 1) on a 2^-53 grid; 1 − u is in (0, 1], safe for log.
  const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  return 1.0 - u;
}

double ShutterLagModel::standard_normal() {
  if (spare_) {
    const double value = *spare_;
    spare_.reset();
    return value;
  }
  // Box & Muller (1958), Ann. Math. Statist. 29(2):610: two uniforms → two N(0,1).
  const double radius = std::sqrt(-2.0 * std::log(uniform_open()));
  const double angle = 2.0 * std::numbers::pi * uniform_open();
  spare_ = radius * std::sin(angle);
  return radius * std::cos(angle);
}

double ShutterLagModel::draw_ms() {
  if (jitter_ms_ == 0.0)
    return mean_ms_;
  for (;;) {
    const double lag_ms = mean_ms_ + jitter_ms_ * standard_normal();
    if (lag_ms >= 0.0)
      return lag_ms;
  }
}

std::int64_t ShutterLagModel::draw_ns() {
  return std::llround(draw_ms() * 1e6);
}

}  // namespace rv::firmware
