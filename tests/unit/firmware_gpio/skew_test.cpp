#include "rv/firmware/skew.hpp"

#include <doctest/doctest.h>

using namespace rv::firmware;

namespace {
SyncObservation at(std::int64_t t_ns) {
  return SyncObservation{.has_sync_line = true, .exposure_start_ns = t_ns};
}
SyncObservation missing() {
  return SyncObservation{.has_sync_line = true, .exposure_start_ns = std::nullopt};
}
SyncObservation no_line() {
  return SyncObservation{};
}
}  // namespace

TEST_CASE("skew: max minus min over the cameras that reported") {
  const SkewAssessment a =
      assess_skew({at(1'010'000'000), at(1'000'000'000), at(1'030'000'000)}, 35.0);
  CHECK(a.verdict == SkewVerdict::within_window);
  REQUIRE(a.skew_ns);
  CHECK(*a.skew_ns == 30'000'000);
  CHECK(a.earliest == 1u);
  CHECK(a.latest == 2u);
  CHECK(a.missing.empty());
  CHECK(a.acceptable());
  CHECK(to_string(a.verdict) == "within-window");
}

TEST_CASE("skew: exactly at the window is within, one nanosecond more is outside") {
  struct Row {
    std::int64_t skew_ns;
    double window_ms;
    SkewVerdict expected;
  };
  const Row rows[] = {
      {35'000'000, 35.0, SkewVerdict::within_window},
      {35'000'001, 35.0, SkewVerdict::outside_window},
      {34'999'999, 35.0, SkewVerdict::within_window},
      {0, 35.0, SkewVerdict::within_window},
      {1'000'000, 1.0, SkewVerdict::within_window},
      {1'000'001, 1.0, SkewVerdict::outside_window},
      {12'500'000, 12.5, SkewVerdict::within_window},  // fractional window, exact in ns
      {12'500'001, 12.5, SkewVerdict::outside_window},
  };
  for (const Row& row : rows) {
    CAPTURE(row.skew_ns);
    CAPTURE(row.window_ms);
    const SkewAssessment a =
        assess_skew({at(5'000'000'000), at(5'000'000'000 + row.skew_ns)}, row.window_ms);
    CHECK(a.verdict == row.expected);
    CHECK(a.skew_ns == row.skew_ns);
  }
}

TEST_CASE("skew: missing sync edges are reported, not taken as zero") {
  const SkewAssessment a = assess_skew({at(100), missing(), at(40'000'100)}, 35.0);
  CHECK(a.verdict == SkewVerdict::outside_window);
  CHECK(a.missing == std::vector<std::size_t>{1});
  CHECK(a.reported == std::vector<std::size_t>{0, 2});

  const SkewAssessment b = assess_skew({at(100), missing(), at(200)}, 35.0);
  CHECK(b.verdict == SkewVerdict::within_window);
  CHECK_FALSE(b.acceptable());  // within the window, but camera 1 never fired

  const SkewAssessment c = assess_skew({missing(), missing(), at(200)}, 35.0);
  CHECK(c.verdict == SkewVerdict::not_measured);
  CHECK_FALSE(c.skew_ns);
  CHECK(c.missing == std::vector<std::size_t>{0, 1});
}

TEST_CASE("skew: cameras without sync lines are not measured, and say so") {
  const SkewAssessment a = assess_skew({no_line(), no_line(), no_line()}, 35.0);
  CHECK(a.verdict == SkewVerdict::not_measured);
  CHECK(a.without_sync.size() == 3);
  CHECK(a.missing.empty());
  CHECK(to_string(a.verdict) == "not-measured");

  const SkewAssessment b = assess_skew({at(0), no_line(), at(1'000'000)}, 35.0);
  CHECK(b.verdict == SkewVerdict::within_window);
  CHECK(b.without_sync == std::vector<std::size_t>{1});
  CHECK(b.acceptable());
}
