#include "rv/firmware/trigger_debounce.hpp"

#include <doctest/doctest.h>

using rv::firmware::TriggerDebouncer;

TEST_CASE("debounce: the first edge is accepted, edges inside the window are ignored") {
  auto debouncer = TriggerDebouncer::from_milliseconds(20.0);
  CHECK(debouncer.debounce_ns() == 20'000'000);
  CHECK(debouncer.accept(1'000'000'000));
  CHECK_FALSE(debouncer.accept(1'000'000'001));
  CHECK_FALSE(debouncer.accept(1'019'999'999));  // 1 ns short of the window
  CHECK(debouncer.accept(1'020'000'000));        // exactly the window: accepted
  CHECK(debouncer.last_accepted_ns() == 1'020'000'000);
}

TEST_CASE("debounce: ignored edges do not extend the window") {
  auto debouncer = TriggerDebouncer::from_milliseconds(20.0);
  CHECK(debouncer.accept(0));
  for (std::int64_t t = 1'000'000; t < 20'000'000; t += 1'000'000)
    CHECK_FALSE(debouncer.accept(t));
  CHECK(debouncer.accept(20'000'000));
}

TEST_CASE("debounce: out-of-order edges are ignored, zero disables, reset forgets") {
  auto debouncer = TriggerDebouncer::from_milliseconds(0.0);
  CHECK(debouncer.accept(100));
  CHECK(debouncer.accept(100));  // same instant: 0 ns apart is not less than 0
  CHECK_FALSE(debouncer.accept(99));
  debouncer.reset();
  CHECK(debouncer.accept(5));
  CHECK(TriggerDebouncer(-5).debounce_ns() == 0);
}
