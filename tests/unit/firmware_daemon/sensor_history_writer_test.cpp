// The sensor history writer (issue 22 item 4): a store that refuses writes for a while loses
// nothing it can hold, writes nothing twice, records a gap for what it had to drop, and says
// why while it refuses.
#include <doctest/doctest.h>

#include <stdexcept>

#include "rv/firmware/sensor_history_writer.hpp"

namespace fw = rv::firmware;

namespace {
struct FakeStore final : fw::HistoryStore {
  bool full = false;
  int refuse_met_only = 0;  // the next N met writes fail (after the fixes were written)
  std::vector<rv::firmware::sensors::GnssFix> fixes;
  std::vector<rv::firmware::sensors::MetSample> met;
  struct Gap {
    fw::HistorySensor sensor;
    std::int64_t start, end;
    std::string reason;
  };
  std::vector<Gap> gaps;
  void check() const {
    if (full)
      throw std::runtime_error("disk full");
  }
  void record_gnss(const std::vector<rv::firmware::sensors::GnssFix>& f) override {
    check();
    fixes.insert(fixes.end(), f.begin(), f.end());
  }
  void record_met(const std::vector<rv::firmware::sensors::MetSample>& m) override {
    check();
    if (refuse_met_only > 0) {
      --refuse_met_only;
      throw std::runtime_error("disk full");
    }
    met.insert(met.end(), m.begin(), m.end());
  }
  void record_time_offsets(const std::vector<rv::firmware::sensors::PpsSample>&) override {
    check();
  }
  void open_gap(fw::HistorySensor, std::int64_t, std::string_view) override { check(); }
  void close_gap(fw::HistorySensor, std::int64_t) override { check(); }
  void record_gap(fw::HistorySensor sensor, std::int64_t start, std::int64_t end,
                  std::string_view reason) override {
    check();
    gaps.push_back({sensor, start, end, std::string(reason)});
  }
};

fw::SensorBatch second(std::int64_t t) {
  fw::SensorBatch b;
  b.fixes.push_back({.monotonic_ns = t});
  if (t % 5 == 0)
    b.met.push_back({.monotonic_ns = t});
  return b;
}
}  // namespace

TEST_CASE(
    "sensor history: a store that refuses for a while loses nothing and writes nothing twice") {
  FakeStore store;
  fw::SensorHistoryWriter writer(store, 100);
  for (std::int64_t t = 0; t < 10; ++t)
    writer.store(second(t));
  store.full = true;
  for (std::int64_t t = 10; t < 30; ++t)
    writer.store(second(t));
  CHECK(writer.problem().has_value());
  CHECK(writer.problem()->find("disk full") != std::string::npos);
  CHECK(writer.held_fixes() == 20);
  store.full = false;
  writer.store(second(30));
  CHECK_FALSE(writer.problem().has_value());
  REQUIRE(store.fixes.size() == 31);
  for (std::size_t i = 0; i < store.fixes.size(); ++i)
    CHECK(store.fixes[i].monotonic_ns == std::int64_t(i));
  CHECK(store.met.size() == 7);  // 0, 5, …, 30
  CHECK(store.gaps.empty());
  // A refusal after the fixes were written: they are not written again.
  store.refuse_met_only = 1;
  writer.store(second(35));
  CHECK(writer.problem().has_value());
  writer.store(second(36));
  CHECK(store.fixes.size() == 33);
  CHECK(store.met.size() == 8);
}

TEST_CASE(
    "sensor history: past what it holds, the oldest are dropped and their span recorded as a gap") {
  FakeStore store;
  fw::SensorHistoryWriter writer(store, 10);
  store.full = true;
  for (std::int64_t t = 0; t < 25; ++t)
    writer.store(second(t));
  CHECK(writer.held_fixes() == 10);
  CHECK(writer.dropped_samples() == 15);  // fixes 0 … 14 (the 5 met samples fit)
  store.full = false;
  writer.store(second(25));
  CHECK(store.fixes.size() == 11);  // 15 … 25
  CHECK(store.fixes.front().monotonic_ns == 15);
  REQUIRE_FALSE(store.gaps.empty());
  const auto& gap = store.gaps.front();
  CHECK(gap.sensor == fw::HistorySensor::gnss);
  CHECK(gap.start == 0);
  CHECK(gap.end == 14);
  CHECK(gap.reason.find("15 sample(s) received but not stored (disk full)") != std::string::npos);
}
