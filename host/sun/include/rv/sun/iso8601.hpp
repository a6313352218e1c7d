#pragma once
// ISO-8601 date-times with an explicit UTC offset, as `rview sun --time` takes them:
//   2003-10-17T12:30:30-07:00   2003-10-17T19:30:30Z   2003-10-17T12:30:30.25-0700
// The offset is required: a time without one would be ambiguous for a sun position.
#include <string>
#include <string_view>

#include "rv/core/error.hpp"

namespace rv::sun {

struct CivilTime {
  int year = 2000;  // four digits, or a sign and 4-6 digits for the expanded form (−2000)
  int month = 1;
  int day = 1;
  int hour = 0;  // 0 … 24 (24 only as 24:00:00)
  int minute = 0;
  double second = 0;      // [0, 60), fractional seconds allowed
  double timezone_h = 0;  // local − UTC in hours (−07:00 → −7)
};

// Parses "YYYY-MM-DDThh:mm[:ss[.fff]](Z|±hh[:mm])" (a space may stand for 'T'). Throws
// rv::Error whose field is `context.field` (e.g. "--time") on malformed text or an
// impossible date.
CivilTime parse_iso8601(std::string_view text, ErrorContext context = {});

// The same clock time `days` (−1, 0 or +1 typically) calendar days later, across month and
// year ends (Julian calendar up to 1582, Gregorian after; the 1582 gap is not skipped).
CivilTime add_days(CivilTime time, int days);

// Formats a local time of day in hours [0, 24) on the date of `date` (its year, month,
// day and offset) as "YYYY-MM-DDThh:mm:ss±hh:mm"; seconds are truncated, as the paper's
// Table A5.2 prints sunrise and sunset.
std::string format_iso8601_local(const CivilTime& date, double local_hours);

}  // namespace rv::sun
