#include "rv/firmware/sensor_sim/nmea_format.hpp"

#include <cmath>
#include <cstdio>

#include "rv/firmware/sensor_sim/utc_clock.hpp"

namespace rv::firmware::sensor_sim {

namespace {

std::string two_digits(int value) {
  char text[8];
  std::snprintf(text, sizeof text, "%02d", value % 100);
  return text;
}

NmeaCoordinate coordinate(double angle_deg, int degree_digits, int minute_decimals,
                          const char* positive, const char* negative) {
  const double magnitude = std::fabs(angle_deg);
  const double scale = std::pow(10.0, minute_decimals);
  // Whole units of the last minute digit, so rounding never gives "60.00000" minutes.
  const auto units = static_cast<long long>(std::llround(magnitude * 60.0 * scale));
  const long long per_degree = static_cast<long long>(60.0 * scale);
  const long long degrees = units / per_degree;
  const double minutes = static_cast<double>(units % per_degree) / scale;
  char text[32];
  std::snprintf(text, sizeof text, "%0*lld%0*.*f", degree_digits, degrees, minute_decimals + 3,
                minute_decimals, minutes);
  return {text, angle_deg < 0.0 ? negative : positive};
}

}  // namespace

std::uint8_t nmea_checksum(std::string_view body) noexcept {
  std::uint8_t sum = 0;
  for (const char c : body)
    sum = static_cast<std::uint8_t>(sum ^ static_cast<std::uint8_t>(c));
  return sum;
}

std::string nmea_sentence(std::string_view talker, std::string_view type,
                          const std::vector<std::string>& fields) {
  std::string body;
  body.append(talker).append(type);
  for (const std::string& field : fields)
    body.append(",").append(field);
  char tail[8];
  std::snprintf(tail, sizeof tail, "*%02X", nmea_checksum(body));
  return "$" + body + tail;
}

std::string fixed(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  if (std::fabs(value) * scale < 0.5)
    value = 0.0;  // no "-0.0"
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

NmeaCoordinate nmea_latitude(double latitude_deg, int minute_decimals) {
  return coordinate(latitude_deg, 2, minute_decimals, "N", "S");
}

NmeaCoordinate nmea_longitude(double longitude_deg, int minute_decimals) {
  return coordinate(longitude_deg, 3, minute_decimals, "E", "W");
}

std::string nmea_time(std::int64_t unix_ms) {
  const UtcBreakdown t = utc_breakdown(unix_ms);
  return two_digits(t.hour) + two_digits(t.minute) + two_digits(t.second) + "." +
         two_digits(t.millisecond / 10);
}

std::string nmea_date(std::int64_t unix_ms) {
  const UtcBreakdown t = utc_breakdown(unix_ms);
  return two_digits(t.day) + two_digits(t.month) + two_digits(t.year % 100);
}

}  // namespace rv::firmware::sensor_sim
