#include "rv/firmware/sensors/nmea_fields.hpp"

#include <charconv>
#include <cmath>

namespace rv::firmware::sensors {
namespace {

bool all_digits(std::string_view text) noexcept {
  if (text.empty())
    return false;
  for (const char c : text) {
    if (c < '0' || c > '9')
      return false;
  }
  return true;
}

int two_digits(std::string_view text, std::size_t at) noexcept {
  return (text[at] - '0') * 10 + (text[at + 1] - '0');
}

}  // namespace

bool parse_optional_number(std::string_view text, std::optional<double>& out) noexcept {
  out.reset();
  if (text.empty())
    return true;
  if (text.front() == '+')
    text.remove_prefix(1);
  bool seen_digit = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c >= '0' && c <= '9') {
      seen_digit = true;
    } else if (!(c == '.' || (c == '-' && i == 0))) {
      return false;  // no exponent, no "inf"/"nan", no white space
    }
  }
  if (!seen_digit)
    return false;
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || !std::isfinite(value)) {
    return false;
  }
  out = value;
  return true;
}

bool parse_optional_int(std::string_view text, std::optional<int>& out) noexcept {
  out.reset();
  if (text.empty())
    return true;
  if (!all_digits(text) || text.size() > 9)
    return false;
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size())
    return false;
  out = value;
  return true;
}

bool parse_time_of_day_ms(std::string_view text, std::optional<std::int32_t>& out) noexcept {
  out.reset();
  if (text.empty())
    return true;
  if (text.size() < 6 || !all_digits(text.substr(0, 6)))
    return false;
  const int hours = two_digits(text, 0);
  const int minutes = two_digits(text, 2);
  const int seconds = two_digits(text, 4);
  if (hours > 23 || minutes > 59 || seconds > 60)
    return false;
  int fraction_ms = 0;
  if (text.size() > 6) {
    if (text[6] != '.')
      return false;
    const std::string_view fraction = text.substr(7);
    if (!fraction.empty() && !all_digits(fraction))
      return false;
    // Round the fraction to milliseconds from at most four digits (receivers send 0 to 3).
    double scale = 100.0;
    double value_ms = 0.0;
    for (std::size_t i = 0; i < fraction.size() && i < 4; ++i) {
      value_ms += (fraction[i] - '0') * scale;
      scale /= 10.0;
    }
    fraction_ms = static_cast<int>(std::lround(value_ms));
  }
  out = static_cast<std::int32_t>(((hours * 60 + minutes) * 60 + seconds) * 1000 + fraction_ms);
  return true;
}

bool parse_coordinate(std::string_view value, std::string_view hemisphere, bool is_latitude,
                      std::optional<double>& out) noexcept {
  out.reset();
  if (value.empty() && hemisphere.empty())
    return true;
  if (value.empty() || hemisphere.size() != 1)
    return false;
  const std::size_t degree_digits = is_latitude ? 2 : 3;
  const std::size_t dot = value.find('.');
  const std::size_t integer_digits = dot == std::string_view::npos ? value.size() : dot;
  // Degrees are the digits before the last two integer digits (the whole minutes).
  if (integer_digits < 3 || integer_digits > degree_digits + 2 ||
      !all_digits(value.substr(0, integer_digits))) {
    return false;
  }
  std::optional<double> minutes;
  if (!parse_optional_number(value.substr(integer_digits - 2), minutes) || !minutes)
    return false;
  int degrees = 0;
  std::from_chars(value.data(), value.data() + integer_digits - 2, degrees);
  if (*minutes >= 60.0)
    return false;
  double result = degrees + *minutes / 60.0;
  if (result > (is_latitude ? 90.0 : 180.0))
    return false;
  const char side = hemisphere.front();
  if (is_latitude ? side == 'S' : side == 'W') {
    result = -result;
  } else if (is_latitude ? side != 'N' : side != 'E') {
    return false;
  }
  out = result;
  return true;
}

bool valid_civil_date(const CivilDate& date) noexcept {
  static constexpr int days_in_month[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (date.year < 1970 || date.year > 9999 || date.month < 1 || date.month > 12 || date.day < 1) {
    return false;
  }
  const bool leap = (date.year % 4 == 0 && date.year % 100 != 0) || date.year % 400 == 0;
  const int limit = days_in_month[date.month - 1] + (date.month == 2 && leap ? 1 : 0);
  return date.day <= limit;
}

bool parse_ddmmyy(std::string_view text, std::optional<CivilDate>& out) noexcept {
  out.reset();
  if (text.empty())
    return true;
  if (text.size() != 6 || !all_digits(text))
    return false;
  const int yy = two_digits(text, 4);
  const CivilDate date{.year = yy >= 80 ? 1900 + yy : 2000 + yy,
                       .month = two_digits(text, 2),
                       .day = two_digits(text, 0)};
  if (!valid_civil_date(date))
    return false;
  out = date;
  return true;
}

}  // namespace rv::firmware::sensors
