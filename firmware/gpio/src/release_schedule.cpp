#include "rv/firmware/release_schedule.hpp"

#include "rv/core/error.hpp"
#include "rv/firmware/rig_gpio.hpp"

#include <algorithm>
#include <numeric>

namespace rv::firmware {

ReleaseSchedule plan_release_schedule(const std::vector<std::int64_t>& delays_ns,
                                      std::int64_t merge_tolerance_ns) {
  ReleaseSchedule schedule;
  schedule.camera_count = delays_ns.size();
  if (delays_ns.empty())
    return schedule;
  for (std::size_t i = 0; i < delays_ns.size(); ++i) {
    if (delays_ns[i] < 0) {
      throw Error("release schedule: camera " + std::to_string(i) + " has a negative delay (" +
                  std::to_string(delays_ns[i]) + " ns); delays count from the first release");
    }
  }
  std::vector<std::size_t> order(delays_ns.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return delays_ns[a] < delays_ns[b]; });
  const std::int64_t first_ns = delays_ns[order.front()];
  const std::int64_t tolerance_ns = std::max<std::int64_t>(0, merge_tolerance_ns);
  for (std::size_t camera : order) {
    const std::int64_t offset_ns = delays_ns[camera] - first_ns;
    if (schedule.steps.empty() || offset_ns - schedule.steps.back().offset_ns > tolerance_ns) {
      schedule.steps.push_back(ReleaseStep{.offset_ns = offset_ns, .cameras = {}});
    }
    schedule.steps.back().cameras.push_back(camera);
  }
  for (ReleaseStep& step : schedule.steps)
    std::sort(step.cameras.begin(), step.cameras.end());
  return schedule;
}

ReleaseResult execute_release_schedule(RigGpio& gpio, const ReleaseSchedule& schedule) {
  if (schedule.camera_count != gpio.camera_count()) {
    throw Error("release schedule for " + std::to_string(schedule.camera_count) +
                " cameras run on a rig with " + std::to_string(gpio.camera_count()));
  }
  ReleaseResult result;
  result.release_ns.assign(schedule.camera_count, 0);
  std::vector<bool> asserted(schedule.camera_count, false);
  std::int64_t start_ns = 0;
  for (std::size_t k = 0; k < schedule.steps.size(); ++k) {
    const ReleaseStep& step = schedule.steps[k];
    if (k > 0)
      gpio.sleep_until_ns(start_ns + step.offset_ns);
    for (std::size_t camera : step.cameras)
      asserted.at(camera) = true;
    const BulkWriteTiming timing = gpio.set_release(asserted);
    if (k == 0)
      start_ns = timing.before_ns;
    for (std::size_t camera : step.cameras)
      result.release_ns[camera] = timing.midpoint_ns();
    result.writes.push_back(timing);
  }
  return result;
}

}  // namespace rv::firmware
