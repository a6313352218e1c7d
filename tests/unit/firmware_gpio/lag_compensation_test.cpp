#include "rv/firmware/lag_compensation.hpp"

#include "rv/core/error.hpp"

#include <doctest/doctest.h>

using namespace rv::firmware;

TEST_CASE("lag: median of the last N, nominal until a sample arrives") {
  LagEstimator estimator({80.0, 60.0}, 5);
  CHECK(estimator.estimate_ns(0) == 80'000'000);
  CHECK(estimator.estimate_ns(1) == 60'000'000);
  for (std::int64_t lag_ms : {100, 102, 98, 500, 101})
    CHECK(estimator.add_lag(0, lag_ms * 1'000'000));
  CHECK(estimator.estimate_ns(0) == 101'000'000);  // the 500 ms outlier does not move it
  for (std::int64_t lag_ms : {90, 90, 90, 90, 90})
    estimator.add_lag(0, lag_ms * 1'000'000);
  CHECK(estimator.sample_count(0) == 5);
  CHECK(estimator.estimate_ns(0) == 90'000'000);  // the window forgot the older ones
  CHECK(estimator.estimate_ns(1) == 60'000'000);
}

TEST_CASE("lag: implausible lags are rejected") {
  LagEstimator estimator({80.0});
  CHECK_FALSE(estimator.add_lag(0, -1));
  CHECK_FALSE(estimator.add_lag(0, 2'000'000'001));
  CHECK(estimator.sample_count(0) == 0);
  CHECK(estimator.add_lag(0, 0));
}

TEST_CASE("lag: add_capture takes the cameras that reported") {
  LagEstimator estimator({80.0, 80.0, 80.0});
  const std::size_t accepted =
      estimator.add_capture({1'000, 1'000, 2'000}, {1'000 + 70'000'000, std::nullopt, 1'000});
  CHECK(accepted == 1);  // camera 2's edge precedes its release: rejected
  CHECK(estimator.estimate_ns(0) == 70'000'000);
  CHECK(estimator.estimate_ns(1) == 80'000'000);
  CHECK_THROWS_WITH_AS(
      estimator.add_capture({1}, {std::nullopt}),
      "lag estimator: a capture has 1 release times and 1 exposure starts for 3 cameras",
      rv::Error);
}

TEST_CASE("lag: median of even and odd counts, empty") {
  CHECK_FALSE(median_ns({}));
  CHECK(median_ns({7}) == 7);
  CHECK(median_ns({4, 1, 3}) == 3);
  CHECK(median_ns({4, 1, 3, 2}) == 2);  // (2 + 3) / 2 rounded down
  CHECK(median_ns({10, 20}) == 15);
}

TEST_CASE("compensation: slowest first, others later by the lag difference, bounded, switchable") {
  const std::vector<std::int64_t> lags{80'000'000, 130'000'000, 60'000'000};
  CHECK(compensation_delays_ns(lags, 100.0, true) ==
        std::vector<std::int64_t>{50'000'000, 0, 70'000'000});
  CHECK(compensation_delays_ns(lags, 60.0, true) ==
        std::vector<std::int64_t>{50'000'000, 0, 60'000'000});
  CHECK(compensation_delays_ns(lags, 0.0, true) == std::vector<std::int64_t>{0, 0, 0});
  CHECK(compensation_delays_ns(lags, 100.0, false) == std::vector<std::int64_t>{0, 0, 0});
  CHECK(compensation_delays_ns({}, 100.0, true).empty());
}
