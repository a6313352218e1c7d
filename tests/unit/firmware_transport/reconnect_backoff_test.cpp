#include <doctest/doctest.h>

#include <vector>

#include "rv/core/error.hpp"
#include "rv/firmware/transport/reconnect_backoff.hpp"

using rv::firmware::transport::BackoffPolicy;
using rv::firmware::transport::ReconnectBackoff;

TEST_CASE("backoff doubles from the initial delay up to the cap, and reset starts over") {
  ReconnectBackoff backoff;  // 250 ms, x2, 5 s
  std::vector<long> delays;
  for (int i = 0; i < 8; ++i)
    delays.push_back(static_cast<long>(backoff.next_delay_ms()));
  CHECK(delays == std::vector<long>{250, 500, 1000, 2000, 4000, 5000, 5000, 5000});
  backoff.reset();
  CHECK(backoff.next_delay_ms() == 250);
}

TEST_CASE("factor 1 keeps a constant delay") {
  ReconnectBackoff backoff(BackoffPolicy{.initial_ms = 100, .max_ms = 100, .factor = 1.0});
  CHECK(backoff.next_delay_ms() == 100);
  CHECK(backoff.next_delay_ms() == 100);
}

TEST_CASE("an invalid policy is one clear error") {
  CHECK_THROWS_WITH_AS(ReconnectBackoff(BackoffPolicy{.initial_ms = 0}),
                       doctest::Contains("backoff.initial_ms must be at least 1"), rv::Error);
  CHECK_THROWS_WITH_AS(ReconnectBackoff(BackoffPolicy{.initial_ms = 500, .max_ms = 100}),
                       doctest::Contains("backoff.max_ms"), rv::Error);
  CHECK_THROWS_WITH_AS(ReconnectBackoff(BackoffPolicy{.factor = 0.5}),
                       doctest::Contains("backoff.factor"), rv::Error);
}
