#include "rv/firmware/transport/reconnect_backoff.hpp"

#include <algorithm>
#include <cmath>

#include "rv/core/error.hpp"

namespace rv::firmware::transport {

std::string BackoffPolicy::validate() const {
  if (initial_ms < 1)
    return "backoff.initial_ms must be at least 1, got " + std::to_string(initial_ms);
  if (max_ms < initial_ms)
    return "backoff.max_ms must be at least backoff.initial_ms (" + std::to_string(initial_ms) +
           "), got " + std::to_string(max_ms);
  if (!std::isfinite(factor) || factor < 1.0)
    return "backoff.factor must be a finite number >= 1, got " + std::to_string(factor);
  return {};
}

ReconnectBackoff::ReconnectBackoff(BackoffPolicy policy)
    : policy_(policy), next_ms_(policy.initial_ms) {
  if (const std::string problem = policy_.validate(); !problem.empty())
    throw Error("invalid reconnect backoff: " + problem);
}

std::int64_t ReconnectBackoff::next_delay_ms() noexcept {
  const std::int64_t delay_ms = next_ms_;
  const double grown = static_cast<double>(next_ms_) * policy_.factor;
  next_ms_ = grown >= static_cast<double>(policy_.max_ms) ? policy_.max_ms
                                                          : static_cast<std::int64_t>(grown);
  next_ms_ = std::max(next_ms_, policy_.initial_ms);
  return delay_ms;
}

}  // namespace rv::firmware::transport
