#include "rv/firmware/gpio_events.hpp"

#include <cstdio>

namespace rv::firmware {

std::string_view to_string(EdgeSource source) noexcept {
  switch (source) {
    case EdgeSource::trigger:
      return "trigger";
    case EdgeSource::sync:
      return "sync";
  }
  return "unknown";
}

std::string_view to_string(EdgeDirection direction) noexcept {
  switch (direction) {
    case EdgeDirection::rising:
      return "rising";
    case EdgeDirection::falling:
      return "falling";
  }
  return "unknown";
}

std::string describe(const EdgeEvent& event) {
  std::string out(to_string(event.source));
  if (event.source == EdgeSource::sync)
    out += " of camera " + std::to_string(event.camera);
  char time[48];
  const std::int64_t seconds = event.timestamp_ns / 1'000'000'000;
  const std::int64_t fraction = event.timestamp_ns % 1'000'000'000;
  std::snprintf(time, sizeof time, "%lld.%09lld s", static_cast<long long>(seconds),
                static_cast<long long>(fraction < 0 ? -fraction : fraction));
  out += ", ";
  out += to_string(event.direction);
  out += " edge at ";
  out += time;
  return out;
}

}  // namespace rv::firmware
