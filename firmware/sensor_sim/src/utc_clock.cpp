#include "rv/firmware/sensor_sim/utc_clock.hpp"

#include <time.h>

#include "rv/core/civil_calendar.hpp"

namespace rv::firmware::sensor_sim {

std::int64_t realtime_now_ms() noexcept {
  ::timespec now{};
  ::clock_gettime(CLOCK_REALTIME, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1000 + now.tv_nsec / 1'000'000;
}

UtcBreakdown utc_breakdown(std::int64_t unix_ms) noexcept {
  const std::int64_t days = floor_div(unix_ms, 86'400'000);
  const std::int64_t ms_of_day = unix_ms - days * 86'400'000;
  const CivilDay date = civil_from_days(days);
  UtcBreakdown out;
  out.day = date.day;
  out.month = date.month;
  out.year = static_cast<int>(date.year);
  out.hour = static_cast<int>(ms_of_day / 3'600'000);
  out.minute = static_cast<int>(ms_of_day / 60'000 % 60);
  out.second = static_cast<int>(ms_of_day / 1000 % 60);
  out.millisecond = static_cast<int>(ms_of_day % 1000);
  out.day_of_year = static_cast<int>(days - days_from_civil(out.year, 1, 1) + 1);
  return out;
}

std::int64_t unix_ms_of_date(int year, int month, int day) noexcept {
  return days_from_civil(year, month, day) * 86'400'000;
}

}  // namespace rv::firmware::sensor_sim
