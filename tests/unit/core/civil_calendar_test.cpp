#include <doctest/doctest.h>

#include <chrono>

#include "rv/core/civil_calendar.hpp"

// The reference is the standard library's own calendar (C++20 <chrono>: year_month_day and
// sys_days), an implementation independent of ours.
TEST_CASE("civil calendar agrees with <chrono> both ways, across eras and leap days") {
  using namespace std::chrono;
  const std::int64_t first_day = rv::days_from_civil(-4000, 1, 1),
                     last_day = rv::days_from_civil(4000, 12, 31);
  // Every day from 1600 to 2400 (all leap rules: 1700, 1900, 2100 not leap; 2000 leap), and a
  // stride through ±4000 years.
  for (std::int64_t d = rv::days_from_civil(1600, 1, 1); d <= rv::days_from_civil(2400, 12, 31);
       ++d) {
    const year_month_day ymd{sys_days{days{d}}};
    const rv::CivilDay ours = rv::civil_from_days(d);
    REQUIRE(ours.year == static_cast<int>(ymd.year()));
    REQUIRE(ours.month == static_cast<int>(static_cast<unsigned>(ymd.month())));
    REQUIRE(ours.day == static_cast<int>(static_cast<unsigned>(ymd.day())));
    REQUIRE(rv::days_from_civil(ours.year, ours.month, ours.day) == d);
  }
  for (std::int64_t d = first_day; d <= last_day; d += 997) {
    const year_month_day ymd{sys_days{days{d}}};
    REQUIRE(rv::civil_from_days(d).year == static_cast<int>(ymd.year()));
    const rv::CivilDay c = rv::civil_from_days(d);
    REQUIRE(rv::days_from_civil(c.year, c.month, c.day) == d);
  }
  CHECK(rv::days_from_civil(1970, 1, 1) == 0);
  CHECK(rv::days_from_civil(1969, 12, 31) == -1);
  CHECK(rv::days_from_civil(2000, 3, 1) == 11017);
  CHECK(rv::days_from_civil(2024, 2, 29) - rv::days_from_civil(2024, 2, 28) == 1);
  CHECK(rv::days_from_civil(2100, 3, 1) - rv::days_from_civil(2100, 2, 28) == 1);  // 2100 not leap
}

TEST_CASE("floor division rounds toward minus infinity, for times before 1970") {
  CHECK(rv::floor_div(-1, 86'400'000) == -1);
  CHECK(rv::floor_div(-86'400'000, 86'400'000) == -1);
  CHECK(rv::floor_div(-86'400'001, 86'400'000) == -2);
  CHECK(rv::floor_div(0, 86'400'000) == 0);
  CHECK(rv::floor_div(86'399'999, 86'400'000) == 0);
}
