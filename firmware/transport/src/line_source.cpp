#include "rv/firmware/transport/line_source.hpp"

#include <time.h>

#include <nlohmann/json.hpp>

namespace rv::firmware::transport {

std::int64_t monotonic_now_ns() noexcept {
  ::timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

std::string_view to_string(LinkState state) noexcept {
  switch (state) {
    case LinkState::stopped:
      return "stopped";
    case LinkState::connecting:
      return "connecting";
    case LinkState::connected:
      return "connected";
    case LinkState::disconnected:
      return "disconnected";
  }
  return "unknown";
}

nlohmann::json to_json(const LineSourceStats& stats) {
  nlohmann::json out;
  out["source"] = stats.source;
  out["state"] = std::string(to_string(stats.status.state));
  out["state_reason"] = stats.status.reason;
  out["state_since_ns"] = stats.status.since_ns;
  out["bytes"] = stats.bytes;
  out["lines"] = stats.lines;
  out["overlong_lines"] = stats.overlong_lines;
  out["partial_lines"] = stats.partial_lines;
  out["connects"] = stats.connects;
  out["reconnects"] = stats.reconnects;
  out["failures"] = stats.failures;
  out["last_error"] =
      stats.last_error.empty() ? nlohmann::json() : nlohmann::json(stats.last_error);
  out["last_line_ns"] = stats.last_line_ns ? nlohmann::json(*stats.last_line_ns) : nlohmann::json();
  return out;
}

}  // namespace rv::firmware::transport
