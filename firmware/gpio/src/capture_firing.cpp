#include "rv/firmware/capture_firing.hpp"

#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/rig_gpio.hpp"

#include <algorithm>

namespace rv::firmware {

FireTiming fire_timing_from_config(const TimingConfig& timing) {
  FireTiming out;
  out.wake_lead_ns = milliseconds_to_ns(timing.wake_lead_ms);
  return out;
}

FireRecord fire_capture(RigGpio& gpio, const ReleaseSchedule& schedule, const FireTiming& timing,
                        const std::function<void()>& during_wake_lead) {
  const std::size_t cameras = gpio.camera_count();
  FireRecord record;
  record.sync.resize(cameras);
  std::size_t awaited = 0;
  for (std::size_t i = 0; i < cameras; ++i) {
    record.sync[i].has_sync_line = gpio.plan().has_sync(i);
    if (record.sync[i].has_sync_line)
      ++awaited;
  }

  record.wake_on = gpio.set_wake(true);
  if (during_wake_lead) {
    try {
      during_wake_lead();
    } catch (...) {
      gpio.set_wake(false);
      throw;
    }
  }
  gpio.sleep_until_ns(record.wake_on.after_ns + timing.wake_lead_ns);
  record.release = execute_release_schedule(gpio, schedule);

  // A camera's sync edge cannot precede the write that released it.
  std::vector<std::int64_t> released_from_ns(cameras, 0);
  for (std::size_t k = 0; k < schedule.steps.size(); ++k) {
    for (std::size_t camera : schedule.steps[k].cameras) {
      released_from_ns[camera] = record.release.writes[k].before_ns;
    }
  }
  const std::int64_t last_write_ns =
      record.release.writes.empty() ? gpio.now_ns() : record.release.writes.back().after_ns;
  const std::int64_t hold_end_ns = last_write_ns + timing.release_hold_ns;
  const std::int64_t sync_deadline_ns = last_write_ns + timing.sync_timeout_ns;

  bool release_asserted = true;
  for (;;) {
    const std::int64_t now_ns = gpio.now_ns();
    if (release_asserted && now_ns >= hold_end_ns) {
      record.release_off = gpio.set_release(std::vector<bool>(cameras, false));
      release_asserted = false;
      continue;
    }
    if (awaited == 0 || now_ns >= sync_deadline_ns) {
      if (!release_asserted)
        break;
      gpio.sleep_until_ns(hold_end_ns);
      continue;
    }
    const std::int64_t deadline_ns =
        release_asserted ? std::min(hold_end_ns, sync_deadline_ns) : sync_deadline_ns;
    const std::optional<EdgeEvent> edge =
        gpio.wait_edge(std::max<std::int64_t>(0, deadline_ns - now_ns));
    if (!edge)
      continue;
    const bool first_sync = edge->source == EdgeSource::sync && edge->camera < cameras &&
                            record.sync[edge->camera].has_sync_line &&
                            !record.sync[edge->camera].exposure_start_ns &&
                            edge->direction == EdgeDirection::falling &&
                            edge->timestamp_ns >= released_from_ns[edge->camera];
    if (first_sync) {
      record.sync[edge->camera].exposure_start_ns = edge->timestamp_ns;
      --awaited;
    } else {
      record.other_edges.push_back(*edge);
    }
  }
  record.wake_off = gpio.set_wake(false);
  return record;
}

}  // namespace rv::firmware
