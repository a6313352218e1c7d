#include "rv/firmware/sensors/utc_time.hpp"

#include <charconv>
#include <cstdio>

#include "rv/core/civil_calendar.hpp"

namespace rv::firmware::sensors {

std::int64_t days_from_civil(const CivilDate& date) noexcept {
  return rv::days_from_civil(date.year, date.month, date.day);
}

CivilDate civil_from_days(std::int64_t days) noexcept {
  const CivilDay d = rv::civil_from_days(days);
  return CivilDate{.year = static_cast<int>(d.year), .month = d.month, .day = d.day};
}

std::int64_t unix_ms_from_utc(const CivilDate& date, std::int32_t time_of_day_ms) noexcept {
  return days_from_civil(date) * ms_per_day + time_of_day_ms;
}

std::optional<std::int64_t> parse_iso8601_utc_ms(std::string_view text) noexcept {
  // YYYY-MM-DDThh:mm:ss[.fff...]Z
  if (text.size() < 20 || text[4] != '-' || text[7] != '-' || text[10] != 'T' || text[13] != ':' ||
      text[16] != ':' || text.back() != 'Z') {
    return std::nullopt;
  }
  auto number = [&](std::size_t at, std::size_t length, int& out) {
    for (std::size_t i = at; i < at + length; ++i) {
      if (text[i] < '0' || text[i] > '9')
        return false;
    }
    std::from_chars(text.data() + at, text.data() + at + length, out);
    return true;
  };
  CivilDate date;
  int hours = 0;
  int minutes = 0;
  int seconds = 0;
  if (!number(0, 4, date.year) || !number(5, 2, date.month) || !number(8, 2, date.day) ||
      !number(11, 2, hours) || !number(14, 2, minutes) || !number(17, 2, seconds) ||
      !valid_civil_date(date) || hours > 23 || minutes > 59 || seconds > 60) {
    return std::nullopt;
  }
  std::string_view fraction = text.substr(19, text.size() - 20);
  std::int64_t fraction_ms = 0;
  if (!fraction.empty()) {
    if (fraction.front() != '.')
      return std::nullopt;
    fraction.remove_prefix(1);
    std::int64_t scale = 100;
    for (const char c : fraction) {
      if (c < '0' || c > '9')
        return std::nullopt;
      fraction_ms += (c - '0') * scale;  // truncated to ms
      scale /= 10;
    }
  }
  const std::int32_t time_of_day_ms = ((hours * 60 + minutes) * 60 + seconds) * 1000;
  return unix_ms_from_utc(date, time_of_day_ms) + fraction_ms;
}

std::string format_iso8601_utc_ms(std::int64_t unix_ms) {
  std::int64_t days = unix_ms / ms_per_day;
  std::int64_t ms_of_day = unix_ms % ms_per_day;
  if (ms_of_day < 0) {
    ms_of_day += ms_per_day;
    --days;
  }
  const CivilDate date = civil_from_days(days);
  char text[32];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", date.year, date.month,
                date.day, static_cast<int>(ms_of_day / 3'600'000),
                static_cast<int>(ms_of_day / 60'000 % 60), static_cast<int>(ms_of_day / 1000 % 60),
                static_cast<int>(ms_of_day % 1000));
  return text;
}

}  // namespace rv::firmware::sensors
