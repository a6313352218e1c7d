#include "rv/firmware/simulated_rig_gpio.hpp"

#include "rv/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rv::firmware {

std::string_view to_string(OutputRole role) noexcept {
  switch (role) {
    case OutputRole::wake:
      return "wake";
    case OutputRole::release:
      return "release";
    case OutputRole::status_led:
      return "status-led";
    case OutputRole::buzzer:
      return "buzzer";
  }
  return "unknown";
}

std::vector<SimulatedCameraTiming> simulated_camera_timings(const RigConfig& config,
                                                            double jitter_ms) {
  std::vector<SimulatedCameraTiming> out;
  out.reserve(config.cameras.size());
  for (const CameraConfig& camera : config.cameras) {
    out.push_back(SimulatedCameraTiming{
        .lag_mean_ms = camera.shutter_lag_ms, .lag_jitter_ms = jitter_ms, .fires = true});
  }
  return out;
}

SimulatedRigGpio::SimulatedRigGpio(GpioLinePlan plan, SimulatedGpioOptions options,
                                   std::shared_ptr<SimulatedClock> clock)
    : plan_(std::move(plan)),
      options_(std::move(options)),
      clock_(clock ? std::move(clock) : std::make_shared<SimulatedClock>()),
      debouncer_(TriggerDebouncer::from_milliseconds(plan_.debounce_ms)),
      rng_(options_.seed),
      wake_(plan_.camera_count(), false),
      release_(plan_.camera_count(), false) {
  if (options_.cameras.empty()) {
    options_.cameras.assign(
        plan_.camera_count(),
        SimulatedCameraTiming{
            .lag_mean_ms = 0.0, .lag_jitter_ms = options_.default_jitter_ms, .fires = true});
  }
  if (options_.cameras.size() != plan_.camera_count()) {
    throw Error("simulated GPIO: " + std::to_string(options_.cameras.size()) +
                " simulated camera timings for a rig with " + std::to_string(plan_.camera_count()) +
                " cameras");
  }
}

SimulatedRigGpio::SimulatedRigGpio(const RigConfig& config, SimulatedGpioOptions options,
                                   std::shared_ptr<SimulatedClock> clock)
    : SimulatedRigGpio(
          plan_gpio_lines(config),
          [&] {
            if (options.cameras.empty()) {
              options.cameras = simulated_camera_timings(config, options.default_jitter_ms);
            }
            return std::move(options);
          }(),
          std::move(clock)) {}

void SimulatedRigGpio::set_camera_timing(std::size_t camera, const SimulatedCameraTiming& timing) {
  options_.cameras.at(camera) = timing;
}

BulkWriteTiming SimulatedRigGpio::begin_write(OutputRole role, std::size_t lines,
                                              std::int64_t& change_ns) {
  BulkWriteTiming timing;
  timing.before_ns = clock_->now_ns();
  clock_->advance_by(options_.write_duration_ns);
  timing.after_ns = clock_->now_ns();
  change_ns = timing.midpoint_ns();
  writes_.push_back(WriteRecord{
      .index = writes_.size(), .time_ns = change_ns, .role = role, .lines_written = lines});
  return timing;
}

void SimulatedRigGpio::record_change(std::size_t write, std::int64_t t_ns, OutputRole role,
                                     std::size_t camera, unsigned line, bool value) {
  changes_.push_back(LineChange{.write_index = write,
                                .time_ns = t_ns,
                                .role = role,
                                .camera = camera,
                                .line = line,
                                .value = value});
}

BulkWriteTiming SimulatedRigGpio::set_wake(bool asserted) {
  std::int64_t change_ns = 0;
  const BulkWriteTiming timing = begin_write(OutputRole::wake, wake_.size(), change_ns);
  const std::size_t write = writes_.back().index;
  for (std::size_t i = 0; i < wake_.size(); ++i) {
    if (wake_[i] == asserted)
      continue;
    wake_[i] = asserted;
    record_change(write, change_ns, OutputRole::wake, i, plan_.cameras[i].wake, asserted);
  }
  return timing;
}

BulkWriteTiming SimulatedRigGpio::set_release(const std::vector<bool>& asserted) {
  if (asserted.size() != release_.size()) {
    throw Error("simulated GPIO: set_release got " + std::to_string(asserted.size()) +
                " values for " + std::to_string(release_.size()) + " release lines");
  }
  std::int64_t change_ns = 0;
  const BulkWriteTiming timing = begin_write(OutputRole::release, release_.size(), change_ns);
  const std::size_t write = writes_.back().index;
  for (std::size_t i = 0; i < release_.size(); ++i) {
    if (release_[i] == asserted[i])
      continue;
    release_[i] = asserted[i];
    record_change(write, change_ns, OutputRole::release, i, plan_.cameras[i].release, asserted[i]);
    if (!asserted[i])
      continue;
    // The camera answers the full press.
    const SimulatedCameraTiming& camera = options_.cameras[i];
    SimulatedResponse response{.camera = i, .release_ns = change_ns, .sync_ns = std::nullopt};
    if (camera.fires) {
      const std::int64_t lag_ns = draw_lag_ns(camera);  // drawn even without a sync line
      if (plan_.cameras[i].sync) {
        response.sync_ns = change_ns + lag_ns;
        queue_.emplace(*response.sync_ns, EdgeEvent{.source = EdgeSource::sync,
                                                    .camera = i,
                                                    .direction = EdgeDirection::falling,
                                                    .timestamp_ns = *response.sync_ns});
      }
    }
    responses_.push_back(response);
  }
  return timing;
}

void SimulatedRigGpio::set_status_led(bool on) {
  if (!plan_.status_led)
    return;
  std::int64_t change_ns = 0;
  begin_write(OutputRole::status_led, 1, change_ns);
  if (led_ != on)
    record_change(writes_.back().index, change_ns, OutputRole::status_led, 0, *plan_.status_led,
                  on);
  led_ = on;
}

void SimulatedRigGpio::set_buzzer(bool on) {
  if (!plan_.buzzer)
    return;
  std::int64_t change_ns = 0;
  begin_write(OutputRole::buzzer, 1, change_ns);
  if (buzzer_ != on)
    record_change(writes_.back().index, change_ns, OutputRole::buzzer, 0, *plan_.buzzer, on);
  buzzer_ = on;
}

std::int64_t SimulatedRigGpio::draw_lag_ns(const SimulatedCameraTiming& timing) {
  // Box–Muller on mt19937_64's exactly specified sequence: the same draws on every
  // standard library (std::normal_distribution's algorithm is implementation-defined).
  const auto uniform = [this] {
    return (static_cast<double>(rng_() >> 11) + 0.5) * 0x1.0p-53;  // in (0, 1)
  };
  const double u1 = uniform();
  const double u2 = uniform();
  const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  const double lag_ms = std::max(0.0, timing.lag_mean_ms + timing.lag_jitter_ms * z);
  return milliseconds_to_ns(lag_ms);
}

bool SimulatedRigGpio::reported(const EdgeEvent& event) const noexcept {
  if (event.source == EdgeSource::sync) {
    return event.camera < plan_.camera_count() && plan_.cameras[event.camera].sync &&
           event.direction == EdgeDirection::falling;
  }
  return plan_.options.trigger_edges == TriggerEdges::both ||
         event.direction == EdgeDirection::falling;
}

void SimulatedRigGpio::inject_edge(const EdgeEvent& event) {
  if (reported(event))
    queue_.emplace(event.timestamp_ns, event);
}

void SimulatedRigGpio::press_trigger(std::int64_t at_ns, std::int64_t hold_ns, int bounces,
                                     std::int64_t bounce_period_ns) {
  const auto edge = [](EdgeDirection direction, std::int64_t t_ns) {
    return EdgeEvent{
        .source = EdgeSource::trigger, .camera = 0, .direction = direction, .timestamp_ns = t_ns};
  };
  inject_edge(edge(EdgeDirection::falling, at_ns));
  std::int64_t t_ns = at_ns;
  for (int b = 0; b < bounces; ++b) {
    t_ns += bounce_period_ns;
    inject_edge(edge(EdgeDirection::rising, t_ns));
    t_ns += bounce_period_ns;
    inject_edge(edge(EdgeDirection::falling, t_ns));
  }
  inject_edge(edge(EdgeDirection::rising, at_ns + hold_ns));
}

std::optional<EdgeEvent> SimulatedRigGpio::wait_edge(std::int64_t timeout_ns) {
  const std::int64_t deadline_ns = clock_->now_ns() + std::max<std::int64_t>(0, timeout_ns);
  while (!queue_.empty() && queue_.begin()->first <= deadline_ns) {
    const EdgeEvent event = queue_.begin()->second;
    queue_.erase(queue_.begin());
    clock_->advance_to(event.timestamp_ns);  // an edge already in the past is delivered now
    if (event.source == EdgeSource::trigger && !debouncer_.accept(event.timestamp_ns))
      continue;
    return event;
  }
  clock_->advance_to(deadline_ns);
  return std::nullopt;
}

}  // namespace rv::firmware
