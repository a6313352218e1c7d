#include "rv/firmware/gpio_line_plan.hpp"

#include <algorithm>

namespace rv::firmware {

bool GpioLinePlan::any_sync() const noexcept {
  return std::any_of(cameras.begin(), cameras.end(),
                     [](const CameraLinePlan& camera) { return camera.sync.has_value(); });
}

GpioLinePlan plan_gpio_lines(const RigConfig& config, const GpioRequestOptions& options) {
  GpioLinePlan plan;
  plan.chip = config.gpio.chip;
  plan.trigger = config.gpio.trigger_line;
  plan.debounce_ms = config.gpio.debounce_ms;
  plan.status_led = config.gpio.status_led_line;
  plan.buzzer = config.gpio.buzzer_line;
  plan.options = options;
  plan.cameras.reserve(config.cameras.size());
  for (const CameraConfig& camera : config.cameras) {
    plan.cameras.push_back(CameraLinePlan{.camera_id = camera.id,
                                          .wake = camera.lines.wake,
                                          .release = camera.lines.release,
                                          .sync = camera.lines.sync});
  }
  return plan;
}

std::string describe_line(const GpioLinePlan& plan, unsigned offset) {
  if (offset == plan.trigger)
    return "trigger";
  if (plan.status_led && *plan.status_led == offset)
    return "status LED";
  if (plan.buzzer && *plan.buzzer == offset)
    return "buzzer";
  for (const CameraLinePlan& camera : plan.cameras) {
    if (camera.wake == offset)
      return "wake of camera '" + camera.camera_id + "'";
    if (camera.release == offset)
      return "release of camera '" + camera.camera_id + "'";
    if (camera.sync && *camera.sync == offset)
      return "sync of camera '" + camera.camera_id + "'";
  }
  return "unused";
}

}  // namespace rv::firmware
