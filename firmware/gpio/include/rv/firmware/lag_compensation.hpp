#pragma once
// Shutter-lag compensation: learn each camera's release-to-exposure lag from its sync edges
// and release slower cameras earlier so that the exposures start together. Pure functions,
// no I/O.
//
// Estimate: per camera, the median of its last N accepted lags (lag = exposure start - the
// camera's release write time, BulkWriteTiming::midpoint_ns). The median ignores the odd
// outlier (a camera that refocused); lags below 0 or above max_plausible_lag_ns are
// rejected as mis-attributed edges. Until a camera has a sample its estimate is the
// nominal shutter_lag_ms from the rig file; a camera without a sync line keeps it forever.
//
// Offsets: the camera with the largest estimated lag is released first (delay 0); camera i
// is released (max_lag - lag_i) later, clipped to max_compensation_ms, so no camera is
// released more than max_compensation_ms before any other. Off: every delay is 0.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

namespace rv::firmware {

struct RigConfig;

class LagEstimator {
 public:
  static constexpr std::size_t kDefaultHistory = 10;
  static constexpr std::int64_t kDefaultMaxPlausibleLagNs = 2'000'000'000;  // 2 s

  // One nominal lag per camera (RigConfig::cameras[i].shutter_lag_ms).
  explicit LagEstimator(std::vector<double> nominal_lag_ms, std::size_t history = kDefaultHistory,
                        std::int64_t max_plausible_lag_ns = kDefaultMaxPlausibleLagNs);
  static LagEstimator from_config(const RigConfig& config, std::size_t history = kDefaultHistory);

  // Adds camera i's lag; false (and nothing stored) when it is implausible.
  bool add_lag(std::size_t camera, std::int64_t lag_ns);
  // Adds one capture: lag_i = exposure_start_ns[i] - release_ns[i] for every camera with
  // both. Returns how many lags were accepted.
  std::size_t add_capture(const std::vector<std::int64_t>& release_ns,
                          const std::vector<std::optional<std::int64_t>>& exposure_start_ns);

  std::int64_t estimate_ns(std::size_t camera) const;
  std::vector<std::int64_t> estimates_ns() const;
  std::size_t sample_count(std::size_t camera) const { return lags_ns_.at(camera).size(); }
  std::size_t camera_count() const noexcept { return nominal_ns_.size(); }

 private:
  std::vector<std::int64_t> nominal_ns_;
  std::vector<std::deque<std::int64_t>> lags_ns_;
  std::size_t history_;
  std::int64_t max_plausible_lag_ns_;
};

// Median of `values` (mean of the two middle ones for an even count); nullopt when empty.
std::optional<std::int64_t> median_ns(std::vector<std::int64_t> values);

// Release delays (ns after the first release write) that equalise exposure starts, given
// each camera's estimated lag. Every delay is in [0, max_compensation_ms]; all 0 when
// `enabled` is false.
std::vector<std::int64_t> compensation_delays_ns(const std::vector<std::int64_t>& lag_estimates_ns,
                                                 double max_compensation_ms, bool enabled);

}  // namespace rv::firmware
