#pragma once
// Writes the sensor hub's batches into the session store without losing what it cannot write
// yet (issue 22): a batch the store refuses (a full disk) is kept, with those before it, and
// written with the next batch it takes; each kind is its own transaction, so what was written
// is taken out and nothing is written twice. Past `max_held` samples of a kind the oldest are
// dropped and their span recorded as a gap ("N sample(s) received but not stored …") once
// the store takes writes again. While it is refusing, problem() says why — rigd reports it as
// a reason the rig is not ready. Rig thread only.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rv/firmware/sensor_hub.hpp"

namespace rv::firmware {

// Where the history goes (the session store; a fake in the tests).
class HistoryStore {
 public:
  virtual ~HistoryStore() = default;
  virtual void record_gnss(const std::vector<sensors::GnssFix>& fixes) = 0;
  virtual void record_met(const std::vector<sensors::MetSample>& samples) = 0;
  virtual void record_time_offsets(const std::vector<sensors::PpsSample>& samples) = 0;
  virtual void open_gap(HistorySensor sensor, std::int64_t at_ns, std::string_view reason) = 0;
  virtual void close_gap(HistorySensor sensor, std::int64_t at_ns) = 0;
  virtual void record_gap(HistorySensor sensor, std::int64_t start_ns, std::int64_t end_ns,
                          std::string_view reason) = 0;
};

class SensorHistoryWriter {
 public:
  static constexpr std::size_t kDefaultMaxHeld = 7200;  // two hours of 1 Hz fixes
  explicit SensorHistoryWriter(HistoryStore& store, std::size_t max_held = kDefaultMaxHeld);

  // Adds `batch` to what is held and tries to write all of it. Never throws.
  void store(const SensorBatch& batch);
  // Why the store refuses writes, while it does.
  const std::optional<std::string>& problem() const noexcept { return problem_; }
  std::size_t held_fixes() const noexcept { return held_.fixes.size(); }
  std::size_t held_met() const noexcept { return held_.met.size(); }
  std::size_t dropped_samples() const noexcept {
    return dropped_;
  }  // in total, each recorded as a gap

 private:
  struct LostSpan {
    HistorySensor sensor;
    std::int64_t start_ns, end_ns;
    std::size_t samples;
  };
  void hold_at_most(std::size_t limit);
  HistoryStore* store_;
  std::size_t max_held_;
  SensorBatch held_;
  std::vector<LostSpan> lost_;
  std::optional<std::string> problem_;
  std::size_t dropped_ = 0;
};

}  // namespace rv::firmware
