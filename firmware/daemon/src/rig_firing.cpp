#include "rv/firmware/rig_firing.hpp"

#include "rv/firmware/capture_firing.hpp"
#include "rv/firmware/release_schedule.hpp"
#include "rv/firmware/rig_gpio.hpp"
#include "rv/firmware/skew.hpp"

#include <algorithm>

namespace rv::firmware {

RigFiring::RigFiring(const RigConfig& config, RigGpio& gpio)
    : config_(config), gpio_(gpio), lags_(LagEstimator::from_config(config)) {}

FiringResult RigFiring::fire(const std::function<void()>& during_wake_lead) {
  const auto delays_ns = compensation_delays_ns(
      lags_.estimates_ns(), config_.timing.max_compensation_ms, config_.timing.lag_compensation);
  const ReleaseSchedule schedule = plan_release_schedule(delays_ns);
  const FireRecord record =
      fire_capture(gpio_, schedule, fire_timing_from_config(config_.timing), during_wake_lead);

  FiringResult result;
  result.release_ns = record.release.release_ns;
  for (const auto& observation : record.sync)
    result.sync_ns.push_back(observation.exposure_start_ns);
  for (const auto& edge : record.other_edges)
    if (edge.source == EdgeSource::trigger)
      ++result.trigger_edges_meanwhile;

  const SkewAssessment skew = assess_skew(record.sync, config_.timing.window_ms);
  result.missing_sync = skew.missing;
  if (skew.skew_ns) {
    result.skew_ms = ns_to_milliseconds(*skew.skew_ns);
    result.verdict = skew.verdict == SkewVerdict::within_window ? FiringVerdict::in_window
                                                                : FiringVerdict::out_of_window;
  }
  lags_.add_capture(result.release_ns, result.sync_ns);
  return result;
}

}  // namespace rv::firmware
