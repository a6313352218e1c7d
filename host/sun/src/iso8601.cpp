// A strict ISO-8601 (extended format) date-time reader for the solar position inputs.
#include "rv/sun/iso8601.hpp"

#include <spdlog/fmt/fmt.h>

#include <charconv>
#include <cmath>
#include <optional>

namespace rv::sun {
namespace {

class Reader {
 public:
  Reader(std::string_view text, ErrorContext context) : text_(text), context_(std::move(context)) {}

  [[noreturn]] void fail(const std::string& what) const {
    ErrorContext context = context_;
    context.expected = "an ISO-8601 time like 2003-10-17T12:30:30-07:00 or ...Z";
    context.got = "'" + std::string(text_) + "'";
    throw Error(std::move(context), "malformed date-time (" + what + ")");
  }

  bool at_end() const { return pos_ == text_.size(); }
  std::optional<char> peek() const {
    if (at_end())
      return std::nullopt;
    return text_[pos_];
  }
  void expect(char c, const char* what) {
    if (peek() != c)
      fail(std::string("expected '") + c + "' " + what);
    ++pos_;
  }
  // Exactly `digits` decimal digits.
  int number(std::size_t digits, const char* what) {
    if (pos_ + digits > text_.size())
      fail(std::string("missing ") + what);
    int value = 0;
    for (std::size_t i = 0; i < digits; ++i) {
      const char c = text_[pos_ + i];
      if (c < '0' || c > '9')
        fail(std::string("bad digit in ") + what);
      value = value * 10 + (c - '0');
    }
    pos_ += digits;
    return value;
  }
  // A run of 4-6 digits (the year).
  int year_digits() {
    std::size_t count = 0;
    while (pos_ + count < text_.size() && text_[pos_ + count] >= '0' && text_[pos_ + count] <= '9')
      ++count;
    if (count < 4 || count > 6)
      fail("year must have 4 to 6 digits");
    return number(count, "year");
  }
  double fraction() {  // ".ddd" after the seconds, if present
    if (peek() != '.' && peek() != ',')
      return 0.0;
    ++pos_;
    const std::size_t start = pos_;
    double value = 0.0;
    double scale = 0.1;
    while (!at_end() && text_[pos_] >= '0' && text_[pos_] <= '9') {
      value += scale * (text_[pos_] - '0');
      scale /= 10.0;
      ++pos_;
    }
    if (pos_ == start)
      fail("digits expected after the decimal mark");
    return value;
  }

 private:
  std::string_view text_;
  ErrorContext context_;
  std::size_t pos_ = 0;
};

bool leap(int year) {
  if (year <= 1582)
    return year % 4 == 0;  // Julian calendar, as in the SPA's Eq. 4
  return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

}  // namespace

CivilTime parse_iso8601(std::string_view text, ErrorContext context) {
  Reader in(text, context);
  CivilTime t;
  int sign = 1;
  if (in.peek() == '-' || in.peek() == '+') {
    sign = in.peek() == '-' ? -1 : 1;
    in.expect(in.peek().value_or('+'), "");
  }
  t.year = sign * in.year_digits();
  in.expect('-', "after the year");
  t.month = in.number(2, "month");
  in.expect('-', "after the month");
  t.day = in.number(2, "day");
  if (in.peek() != 'T' && in.peek() != 't' && in.peek() != ' ')
    in.fail("expected 'T' before the time");
  in.expect(*in.peek(), "");
  t.hour = in.number(2, "hour");
  in.expect(':', "after the hour");
  t.minute = in.number(2, "minute");
  if (in.peek() == ':') {
    in.expect(':', "");
    t.second = in.number(2, "second") + in.fraction();
  }
  if (in.peek() == 'Z' || in.peek() == 'z') {
    in.expect(*in.peek(), "");
    t.timezone_h = 0.0;
  } else if (in.peek() == '+' || in.peek() == '-') {
    const double offset_sign = *in.peek() == '-' ? -1.0 : 1.0;
    in.expect(*in.peek(), "");
    const int offset_hours = in.number(2, "offset hours");
    int offset_minutes = 0;
    if (in.peek() == ':') {
      in.expect(':', "");
      offset_minutes = in.number(2, "offset minutes");
    } else if (!in.at_end()) {
      offset_minutes = in.number(2, "offset minutes");
    }
    if (offset_hours > 18 || offset_minutes > 59)
      in.fail("UTC offset out of range");
    t.timezone_h = offset_sign * (offset_hours + offset_minutes / 60.0);
  } else {
    in.fail(in.at_end() ? "UTC offset missing: add Z or +hh:mm" : "unexpected text after the time");
  }
  if (!in.at_end())
    in.fail("unexpected text after the UTC offset");

  constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (t.month < 1 || t.month > 12)
    in.fail("month must be 01-12");
  const int month_days = (t.month == 2 && leap(t.year)) ? 29 : kDays[t.month - 1];
  if (t.day < 1 || t.day > month_days)
    in.fail("no such day in that month");
  if (t.hour > 24 || t.minute > 59 || t.second >= 60.0)
    in.fail("time of day out of range");
  if (t.hour == 24 && (t.minute > 0 || t.second > 0.0))
    in.fail("24 is allowed only as 24:00:00");
  return t;
}

CivilTime add_days(CivilTime time, int days) {
  constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const auto month_days = [&](int year, int month) {
    return (month == 2 && leap(year)) ? 29 : kDays[month - 1];
  };
  for (; days > 0; --days) {
    if (++time.day > month_days(time.year, time.month)) {
      time.day = 1;
      if (++time.month > 12) {
        time.month = 1;
        ++time.year;
      }
    }
  }
  for (; days < 0; ++days) {
    if (--time.day < 1) {
      if (--time.month < 1) {
        time.month = 12;
        --time.year;
      }
      time.day = month_days(time.year, time.month);
    }
  }
  return time;
}

std::string format_iso8601_local(const CivilTime& date, double local_hours) {
  if (!std::isfinite(local_hours) || local_hours < 0.0 || local_hours >= 24.0)
    throw Error(ErrorContext{.field = "local_hours",
                             .expected = "0 <= hours < 24",
                             .got = fmt::format("{}", local_hours)},
                "cannot format a time of day");
  const long total_s = static_cast<long>(std::floor(local_hours * 3600.0));
  const long hh = total_s / 3600;
  const long mm = (total_s / 60) % 60;
  const long ss = total_s % 60;
  const double abs_offset_h = std::abs(date.timezone_h);
  const long offset_min = std::lround(abs_offset_h * 60.0);
  const std::string year =
      date.year >= 0 && date.year <= 9999
          ? fmt::format("{:04d}", date.year)
          : fmt::format("{}{:06d}", date.year < 0 ? '-' : '+', std::abs(date.year));
  return fmt::format("{}-{:02d}-{:02d}T{:02d}:{:02d}:{:02d}{}{:02d}:{:02d}", year, date.month,
                     date.day, hh, mm, ss, date.timezone_h < 0.0 ? '-' : '+', offset_min / 60,
                     offset_min % 60);
}

}  // namespace rv::sun
