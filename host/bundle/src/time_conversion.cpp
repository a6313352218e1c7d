#include "time_conversion.hpp"

#include <spdlog/fmt/fmt.h>

#include <cmath>

#include "rv/core/civil_calendar.hpp"

namespace rv::bundle {

sun::CivilTime civil_utc_from_ns(std::int64_t utc_ns) {
  // Floor division, so that times before 1970 work too.
  std::int64_t days = utc_ns / 86'400'000'000'000;
  std::int64_t rest_ns = utc_ns % 86'400'000'000'000;
  if (rest_ns < 0) {
    rest_ns += 86'400'000'000'000;
    --days;
  }
  const CivilDay date = civil_from_days(days);
  sun::CivilTime t;
  t.day = date.day;
  t.month = date.month;
  t.year = static_cast<int>(date.year);
  t.hour = static_cast<int>(rest_ns / 3'600'000'000'000);
  t.minute = static_cast<int>(rest_ns / 60'000'000'000 % 60);
  t.second = static_cast<double>(rest_ns % 60'000'000'000) * 1e-9;
  t.timezone_h = 0.0;
  return t;
}

std::string format_utc(const sun::CivilTime& t) {
  return fmt::format("{:04d}-{:02d}-{:02d}T{:02d}:{:02d}:{:06.3f}Z", t.year, t.month, t.day, t.hour,
                     t.minute, t.second);
}

}  // namespace rv::bundle
