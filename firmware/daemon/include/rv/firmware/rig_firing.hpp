#pragma once
// The GPIO half of a capture, with the lag learning that goes with it: compensation delays
// from the LagEstimator, the release schedule, fire_capture, the skew assessment, then the
// new lags. Its result uses plain types only, so that the coordinator needs neither rv_gpio's
// SkewVerdict nor the store's StoredSkewVerdict.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rv/firmware/lag_compensation.hpp"
#include "rv/firmware/rig_config.hpp"

namespace rv::firmware {

class RigGpio;

enum class FiringVerdict { in_window, out_of_window, not_measured };

struct FiringResult {
  std::vector<std::int64_t> release_ns;              // per camera: its release write
  std::vector<std::optional<std::int64_t>> sync_ns;  // per camera: exposure start, if seen
  std::vector<std::size_t> missing_sync;             // cameras with a sync line, no edge
  std::optional<double> skew_ms;                     // max - min, when >= 2 reported
  FiringVerdict verdict = FiringVerdict::not_measured;
  std::size_t trigger_edges_meanwhile = 0;  // presses during the capture (ignored)
};

class RigFiring {
 public:
  RigFiring(const RigConfig& config, RigGpio& gpio);
  // `during_wake_lead`: see fire_capture (the coordinator commits the journal row there).
  FiringResult fire(const std::function<void()>& during_wake_lead = {});
  const LagEstimator& lag_estimator() const noexcept { return lags_; }

 private:
  const RigConfig& config_;
  RigGpio& gpio_;
  LagEstimator lags_;
};

}  // namespace rv::firmware
