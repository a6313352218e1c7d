#pragma once
// The simulated GPIO driver: the rig's lines on a simulated clock, a scripted trigger and
// simulated cameras. A camera answers the rising edge of its release line with a falling
// sync edge (X-contact) after a lag drawn from normal(mean, jitter) clipped at 0, seeded, or
// never (fires = false). Every output write and every line change is recorded with its
// simulated time, so tests can check "all release lines changed in one write" and "wake
// precedes release by wake_lead_ms".
//
// Time model: a write takes write_duration_ns (the clock advances by it) and the lines
// change at its midpoint; wait_edge and sleep_until_ns advance the clock to the next event
// or the deadline instead of sleeping.
#include "rv/firmware/rig_gpio.hpp"
#include "rv/firmware/simulated_clock.hpp"
#include "rv/firmware/trigger_debounce.hpp"

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string_view>
#include <vector>

namespace rv::firmware {

struct SimulatedCameraTiming {
  double lag_mean_ms = 0.0;    // release edge to sync edge
  double lag_jitter_ms = 0.0;  // standard deviation of the normal draw
  bool fires = true;           // false: the camera never answers (dead, asleep, unplugged)
};

struct SimulatedGpioOptions {
  // One per camera; empty: mean = the camera's shutter_lag_ms, jitter = default_jitter_ms.
  std::vector<SimulatedCameraTiming> cameras;
  double default_jitter_ms = 2.0;
  std::uint64_t seed = 1;
  std::int64_t write_duration_ns = 20'000;  // one bulk ioctl on a small ARM board
};

// The rig file's cameras as simulated cameras: mean = shutter_lag_ms, the given jitter.
std::vector<SimulatedCameraTiming> simulated_camera_timings(const RigConfig& config,
                                                            double jitter_ms);

enum class OutputRole { wake, release, status_led, buzzer };
std::string_view to_string(OutputRole role) noexcept;

// One bulk (or single-line) write call.
struct WriteRecord {
  std::size_t index = 0;     // 0, 1, 2, ... in call order
  std::int64_t time_ns = 0;  // when the lines changed (the write's midpoint)
  OutputRole role = OutputRole::wake;
  std::size_t lines_written = 0;
};

// One line that changed value in a write.
struct LineChange {
  std::size_t write_index = 0;
  std::int64_t time_ns = 0;
  OutputRole role = OutputRole::wake;
  std::size_t camera = 0;  // wake and release lines
  unsigned line = 0;
  bool value = false;
};

// A camera's answer to one release edge, as drawn (the truth tests compare against).
struct SimulatedResponse {
  std::size_t camera = 0;
  std::int64_t release_ns = 0;
  std::optional<std::int64_t> sync_ns;  // nullopt: the camera did not fire or has no sync line
};

class SimulatedRigGpio final : public RigGpio {
 public:
  SimulatedRigGpio(GpioLinePlan plan, SimulatedGpioOptions options,
                   std::shared_ptr<SimulatedClock> clock = nullptr);
  // Plan from the rig file; cameras from its shutter_lag_ms unless options say otherwise.
  SimulatedRigGpio(const RigConfig& config, SimulatedGpioOptions options = {},
                   std::shared_ptr<SimulatedClock> clock = nullptr);

  const GpioLinePlan& plan() const noexcept override { return plan_; }
  BulkWriteTiming set_wake(bool asserted) override;
  BulkWriteTiming set_release(const std::vector<bool>& asserted) override;
  void set_status_led(bool on) override;
  void set_buzzer(bool on) override;
  std::optional<EdgeEvent> wait_edge(std::int64_t timeout_ns) override;
  std::int64_t now_ns() override { return clock_->now_ns(); }
  void sleep_until_ns(std::int64_t deadline_ns) override { clock_->advance_to(deadline_ns); }

  // --- scripting ---
  // A press at `at_ns`: falling edge, then `bounces` extra edge pairs every bounce_period_ns
  // (contact chatter), and a rising edge (the button let go) hold_ns after the press. Edges
  // the request does not report (rising, with TriggerEdges::falling) are dropped, as the
  // kernel would.
  void press_trigger(std::int64_t at_ns, std::int64_t hold_ns = 150'000'000, int bounces = 0,
                     std::int64_t bounce_period_ns = 1'000'000);
  // Queues one raw edge (trigger or sync) as the kernel would report it.
  void inject_edge(const EdgeEvent& event);
  void set_camera_timing(std::size_t camera, const SimulatedCameraTiming& timing);

  // --- records ---
  const std::vector<WriteRecord>& writes() const noexcept { return writes_; }
  const std::vector<LineChange>& changes() const noexcept { return changes_; }
  const std::vector<SimulatedResponse>& responses() const noexcept { return responses_; }
  bool wake_level(std::size_t camera) const { return wake_.at(camera); }
  bool release_level(std::size_t camera) const { return release_.at(camera); }
  bool status_led_level() const noexcept { return led_; }
  bool buzzer_level() const noexcept { return buzzer_; }
  std::size_t pending_edges() const noexcept { return queue_.size(); }
  SimulatedClock& clock() noexcept { return *clock_; }
  std::shared_ptr<SimulatedClock> shared_clock() const noexcept { return clock_; }

 private:
  BulkWriteTiming begin_write(OutputRole role, std::size_t lines, std::int64_t& change_ns);
  void record_change(std::size_t write, std::int64_t t_ns, OutputRole role, std::size_t camera,
                     unsigned line, bool value);
  std::int64_t draw_lag_ns(const SimulatedCameraTiming& timing);
  bool reported(const EdgeEvent& event) const noexcept;

  GpioLinePlan plan_;
  SimulatedGpioOptions options_;
  std::shared_ptr<SimulatedClock> clock_;
  TriggerDebouncer debouncer_;
  std::mt19937_64 rng_;
  std::vector<bool> wake_;
  std::vector<bool> release_;
  bool led_ = false;
  bool buzzer_ = false;
  std::multimap<std::int64_t, EdgeEvent> queue_;  // by timestamp; equal times keep order
  std::vector<WriteRecord> writes_;
  std::vector<LineChange> changes_;
  std::vector<SimulatedResponse> responses_;
};

}  // namespace rv::firmware
