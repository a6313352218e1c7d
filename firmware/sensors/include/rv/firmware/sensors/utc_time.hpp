#pragma once
// Civil UTC date and time <-> milliseconds since the POSIX epoch (no leap seconds), for
// NMEA dates and gpsd's ISO 8601 "time" members.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "rv/firmware/sensors/nmea_fields.hpp"

namespace rv::firmware::sensors {

inline constexpr std::int64_t ms_per_day = 86'400'000;

// Days from 1970-01-01 to the date and back (the core's calendar, rv/core/civil_calendar.hpp).
std::int64_t days_from_civil(const CivilDate& date) noexcept;
CivilDate civil_from_days(std::int64_t days) noexcept;

std::int64_t unix_ms_from_utc(const CivilDate& date, std::int32_t time_of_day_ms) noexcept;

// "2005-06-08T10:34:48.283Z" (gpsd TPV time: always UTC, 'Z', fraction optional).
std::optional<std::int64_t> parse_iso8601_utc_ms(std::string_view text) noexcept;
// "2005-06-08T10:34:48.283Z"
std::string format_iso8601_utc_ms(std::int64_t unix_ms);

}  // namespace rv::firmware::sensors
