#include "rv/firmware/trigger_debounce.hpp"

#include "rv/firmware/gpio_events.hpp"

namespace rv::firmware {

TriggerDebouncer::TriggerDebouncer(std::int64_t debounce_ns) noexcept
    : debounce_ns_(debounce_ns < 0 ? 0 : debounce_ns) {}

TriggerDebouncer TriggerDebouncer::from_milliseconds(double debounce_ms) noexcept {
  return TriggerDebouncer(milliseconds_to_ns(debounce_ms));
}

bool TriggerDebouncer::accept(std::int64_t timestamp_ns) noexcept {
  if (last_accepted_ns_) {
    const std::int64_t since_ns = timestamp_ns - *last_accepted_ns_;
    if (since_ns < 0 || since_ns < debounce_ns_)
      return false;
  }
  last_accepted_ns_ = timestamp_ns;
  return true;
}

}  // namespace rv::firmware
