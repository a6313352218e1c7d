#include "rv/firmware/skew.hpp"

#include "rv/firmware/gpio_events.hpp"

namespace rv::firmware {

std::string_view to_string(SkewVerdict verdict) noexcept {
  switch (verdict) {
    case SkewVerdict::within_window:
      return "within-window";
    case SkewVerdict::outside_window:
      return "outside-window";
    case SkewVerdict::not_measured:
      return "not-measured";
  }
  return "unknown";
}

SkewAssessment assess_skew(const std::vector<SyncObservation>& cameras, double window_ms) {
  SkewAssessment result;
  result.window_ns = milliseconds_to_ns(window_ms);
  std::int64_t earliest_ns = 0;
  std::int64_t latest_ns = 0;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const SyncObservation& camera = cameras[i];
    if (!camera.has_sync_line) {
      result.without_sync.push_back(i);
      continue;
    }
    if (!camera.exposure_start_ns) {
      result.missing.push_back(i);
      continue;
    }
    const std::int64_t t_ns = *camera.exposure_start_ns;
    if (result.reported.empty() || t_ns < earliest_ns) {
      earliest_ns = t_ns;
      result.earliest = i;
    }
    if (result.reported.empty() || t_ns > latest_ns) {
      latest_ns = t_ns;
      result.latest = i;
    }
    result.reported.push_back(i);
  }
  if (result.reported.size() < 2) {
    result.verdict = SkewVerdict::not_measured;
    result.earliest.reset();
    result.latest.reset();
    return result;
  }
  result.skew_ns = latest_ns - earliest_ns;
  result.verdict = *result.skew_ns <= result.window_ns ? SkewVerdict::within_window
                                                       : SkewVerdict::outside_window;
  return result;
}

}  // namespace rv::firmware
