#include "rv/firmware/lag_compensation.hpp"

#include "rv/core/error.hpp"
#include "rv/firmware/gpio_events.hpp"
#include "rv/firmware/rig_config.hpp"

#include <algorithm>

namespace rv::firmware {

LagEstimator::LagEstimator(std::vector<double> nominal_lag_ms, std::size_t history,
                           std::int64_t max_plausible_lag_ns)
    : lags_ns_(nominal_lag_ms.size()),
      history_(history == 0 ? 1 : history),
      max_plausible_lag_ns_(max_plausible_lag_ns) {
  nominal_ns_.reserve(nominal_lag_ms.size());
  for (double lag_ms : nominal_lag_ms)
    nominal_ns_.push_back(milliseconds_to_ns(lag_ms));
}

LagEstimator LagEstimator::from_config(const RigConfig& config, std::size_t history) {
  std::vector<double> nominal_ms;
  nominal_ms.reserve(config.cameras.size());
  for (const CameraConfig& camera : config.cameras)
    nominal_ms.push_back(camera.shutter_lag_ms);
  return LagEstimator(std::move(nominal_ms), history);
}

bool LagEstimator::add_lag(std::size_t camera, std::int64_t lag_ns) {
  std::deque<std::int64_t>& lags = lags_ns_.at(camera);
  if (lag_ns < 0 || lag_ns > max_plausible_lag_ns_)
    return false;
  lags.push_back(lag_ns);
  while (lags.size() > history_)
    lags.pop_front();
  return true;
}

std::size_t LagEstimator::add_capture(
    const std::vector<std::int64_t>& release_ns,
    const std::vector<std::optional<std::int64_t>>& exposure_start_ns) {
  if (release_ns.size() != camera_count() || exposure_start_ns.size() != camera_count()) {
    throw Error("lag estimator: a capture has " + std::to_string(release_ns.size()) +
                " release times and " + std::to_string(exposure_start_ns.size()) +
                " exposure starts for " + std::to_string(camera_count()) + " cameras");
  }
  std::size_t accepted = 0;
  for (std::size_t i = 0; i < camera_count(); ++i) {
    if (exposure_start_ns[i] && add_lag(i, *exposure_start_ns[i] - release_ns[i]))
      ++accepted;
  }
  return accepted;
}

std::optional<std::int64_t> median_ns(std::vector<std::int64_t> values) {
  if (values.empty())
    return std::nullopt;
  const std::size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle),
                   values.end());
  const std::int64_t upper = values[middle];
  if (values.size() % 2 == 1)
    return upper;
  const std::int64_t lower =
      *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle));
  return lower + (upper - lower) / 2;
}

std::int64_t LagEstimator::estimate_ns(std::size_t camera) const {
  const std::deque<std::int64_t>& lags = lags_ns_.at(camera);
  const auto median = median_ns(std::vector<std::int64_t>(lags.begin(), lags.end()));
  return median ? *median : nominal_ns_[camera];
}

std::vector<std::int64_t> LagEstimator::estimates_ns() const {
  std::vector<std::int64_t> out;
  out.reserve(camera_count());
  for (std::size_t i = 0; i < camera_count(); ++i)
    out.push_back(estimate_ns(i));
  return out;
}

std::vector<std::int64_t> compensation_delays_ns(const std::vector<std::int64_t>& lag_estimates_ns,
                                                 double max_compensation_ms, bool enabled) {
  std::vector<std::int64_t> delays(lag_estimates_ns.size(), 0);
  if (!enabled || lag_estimates_ns.empty())
    return delays;
  const std::int64_t bound_ns = std::max<std::int64_t>(0, milliseconds_to_ns(max_compensation_ms));
  const std::int64_t slowest_ns =
      *std::max_element(lag_estimates_ns.begin(), lag_estimates_ns.end());
  for (std::size_t i = 0; i < delays.size(); ++i) {
    delays[i] = std::min(slowest_ns - lag_estimates_ns[i], bound_ns);
  }
  return delays;
}

}  // namespace rv::firmware
