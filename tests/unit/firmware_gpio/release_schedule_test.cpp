#include "rv/firmware/release_schedule.hpp"

#include "rv/core/error.hpp"

#include <doctest/doctest.h>

using namespace rv::firmware;

TEST_CASE("schedule: equal delays are one write") {
  const ReleaseSchedule s = plan_release_schedule({0, 0, 0});
  REQUIRE(s.steps.size() == 1);
  CHECK(s.steps[0].offset_ns == 0);
  CHECK(s.steps[0].cameras == std::vector<std::size_t>{0, 1, 2});
}

TEST_CASE("schedule: staggered delays, merged within the tolerance") {
  const ReleaseSchedule s = plan_release_schedule({50'000'000, 0, 70'000'000, 50'400'000}, 500'000);
  REQUIRE(s.steps.size() == 3);
  CHECK(s.steps[0].offset_ns == 0);
  CHECK(s.steps[0].cameras == std::vector<std::size_t>{1});
  CHECK(s.steps[1].offset_ns == 50'000'000);
  CHECK(s.steps[1].cameras == std::vector<std::size_t>{0, 3});  // 0.4 ms apart: one write
  CHECK(s.steps[2].offset_ns == 70'000'000);
  CHECK(s.steps[2].cameras == std::vector<std::size_t>{2});
}

TEST_CASE("schedule: offsets count from the earliest delay, negative delays are refused") {
  const ReleaseSchedule s = plan_release_schedule({10'000'000, 10'000'000});
  REQUIRE(s.steps.size() == 1);
  CHECK(s.steps[0].offset_ns == 0);
  CHECK(plan_release_schedule({}).steps.empty());
  CHECK_THROWS_WITH_AS(plan_release_schedule({0, -1}),
                       "release schedule: camera 1 has a negative delay (-1 ns); delays count from "
                       "the first release",
                       rv::Error);
}
