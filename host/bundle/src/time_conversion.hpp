#pragma once
// UTC nanoseconds since 1970-01-01T00:00:00Z (no leap seconds, as the session stores them)
// to a civil UTC date and time, and its ISO 8601 text; days to a civil date by the core's
// calendar (rv/core/civil_calendar.hpp).
#include <cstdint>
#include <string>

#include "rv/sun/iso8601.hpp"

namespace rv::bundle {

sun::CivilTime civil_utc_from_ns(std::int64_t utc_ns);
std::string format_utc(const sun::CivilTime& utc);  // "YYYY-MM-DDThh:mm:ss.sssZ"

}  // namespace rv::bundle
