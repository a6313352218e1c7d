#include "rv/firmware/sensor_history_writer.hpp"

#include <exception>

#include <spdlog/spdlog.h>

namespace rv::firmware {

SensorHistoryWriter::SensorHistoryWriter(HistoryStore& store, std::size_t max_held)
    : store_(&store), max_held_(max_held) {}

// After a refused write: past `limit` samples of a kind the oldest go, their span merged with
// the span dropped just before it (so one outage is one gap).
void SensorHistoryWriter::hold_at_most(std::size_t limit) {
  const auto bound = [&](auto& samples, HistorySensor sensor) {
    if (samples.size() <= limit)
      return;
    const std::size_t drop = samples.size() - limit;
    const std::int64_t start = samples.front().monotonic_ns, end = samples[drop - 1].monotonic_ns;
    if (!lost_.empty() && lost_.back().sensor == sensor && lost_.back().end_ns <= start) {
      lost_.back().end_ns = end;
      lost_.back().samples += drop;
    } else {
      lost_.push_back({sensor, start, end, drop});
    }
    dropped_ += drop;
    samples.erase(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(drop));
  };
  bound(held_.fixes, HistorySensor::gnss);
  bound(held_.met, HistorySensor::met);
  if (held_.offsets.size() > limit)  // clock offsets are a diagnostic, not the sensor history
    held_.offsets.erase(held_.offsets.begin(),
                        held_.offsets.end() - static_cast<std::ptrdiff_t>(limit));
}

void SensorHistoryWriter::store(const SensorBatch& batch) {
  const auto append = [](auto& to, const auto& from) {
    to.insert(to.end(), from.begin(), from.end());
  };
  append(held_.fixes, batch.fixes);
  append(held_.met, batch.met);
  append(held_.offsets, batch.offsets);
  append(held_.gaps, batch.gaps);
  if (held_.empty() && lost_.empty())
    return;
  try {
    if (!held_.fixes.empty())
      store_->record_gnss(held_.fixes);
    held_.fixes.clear();
    if (!held_.met.empty())
      store_->record_met(held_.met);
    held_.met.clear();
    if (!held_.offsets.empty())
      store_->record_time_offsets(held_.offsets);
    held_.offsets.clear();
    while (!held_.gaps.empty()) {
      const GapChange& gap = held_.gaps.front();
      if (gap.opened)
        store_->open_gap(gap.sensor, gap.at_ns, gap.reason);
      else
        store_->close_gap(gap.sensor, gap.at_ns);
      held_.gaps.erase(held_.gaps.begin());
    }
    while (!lost_.empty()) {
      const LostSpan& span = lost_.front();
      store_->record_gap(span.sensor, span.start_ns, span.end_ns,
                         std::to_string(span.samples) + " sample(s) received but not stored (" +
                             problem_.value_or("the store refused them") +
                             "): more than rigd holds in memory");
      lost_.erase(lost_.begin());
    }
    if (problem_) {
      spdlog::info("rigd: the sensor history is stored again");
      problem_.reset();
    }
  } catch (const std::exception& error) {
    hold_at_most(max_held_);
    if (!problem_)
      spdlog::error(
          "rigd: cannot store the sensor history ({}); holding it in memory (up to {} samples a "
          "sensor) "
          "until the store takes it",
          error.what(), max_held_);
    problem_ = error.what();
  }
}

}  // namespace rv::firmware
