#include "rv/firmware/sensors/nmea_sentence.hpp"

#include <string>

namespace rv::firmware::sensors {
namespace {

int hex_value(char c) noexcept {
  if (c >= '0' && c <= '9')
    return c - '0';
  if (c >= 'A' && c <= 'F')
    return c - 'A' + 10;
  if (c >= 'a' && c <= 'f')
    return c - 'a' + 10;
  return -1;
}

std::string hex_byte(unsigned value) {
  static constexpr char digits[] = "0123456789ABCDEF";
  return {digits[(value >> 4U) & 0xFU], digits[value & 0xFU]};
}

bool is_upper_alnum(char c) noexcept {
  return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

Rejection reject(RejectReason reason, std::string detail) {
  return Rejection{.reason = reason, .field = 0, .detail = std::move(detail)};
}

}  // namespace

unsigned nmea_checksum(std::string_view text) noexcept {
  unsigned sum = 0;
  for (const char c : text) {
    sum ^= static_cast<unsigned char>(c);
  }
  return sum;
}

NmeaFramingResult parse_nmea_sentence(std::string_view line, const NmeaFramingOptions& options) {
  if (line.size() > options.max_line_bytes) {
    return reject(RejectReason::too_long, std::to_string(line.size()) + " bytes, limit " +
                                              std::to_string(options.max_line_bytes));
  }
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n' || line.back() == ' ')) {
    line.remove_suffix(1);
  }
  if (line.empty() || (line.front() != '$' && line.front() != '!')) {
    return reject(RejectReason::bad_framing, "expected '$' or '!' at the start");
  }
  for (const char c : line) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte > 0x7E) {
      return reject(RejectReason::bad_framing, "non-printable byte in the sentence");
    }
  }

  std::string_view body = line.substr(1);
  NmeaSentence sentence;
  const std::size_t star = body.rfind('*');
  if (star == std::string_view::npos) {
    if (options.require_checksum) {
      return reject(RejectReason::missing_checksum, "no '*hh' at the end");
    }
  } else {
    const std::string_view checksum_text = body.substr(star + 1);
    body = body.substr(0, star);
    if (checksum_text.size() < 2) {
      return reject(RejectReason::truncated, "checksum cut off after '*'");
    }
    const int high = hex_value(checksum_text[0]);
    const int low = hex_value(checksum_text[1]);
    if (checksum_text.size() != 2 || high < 0 || low < 0) {
      return reject(RejectReason::bad_checksum,
                    "expected two hex digits after '*', got '" + std::string(checksum_text) + "'");
    }
    const unsigned sent = static_cast<unsigned>(high * 16 + low);
    const unsigned computed = nmea_checksum(body);
    if (sent != computed) {
      return reject(RejectReason::bad_checksum,
                    "expected *" + hex_byte(computed) + ", got *" + std::string(checksum_text));
    }
    sentence.had_checksum = true;
  }
  if (body.find('*') != std::string_view::npos || body.find('$') != std::string_view::npos) {
    return reject(RejectReason::bad_framing, "'$' or '*' inside the sentence");
  }

  const std::size_t comma = body.find(',');
  const std::string_view address = body.substr(0, comma);
  if (address.empty()) {
    return reject(RejectReason::bad_framing, "no address field");
  }
  for (const char c : address) {
    if (!is_upper_alnum(c)) {
      return reject(RejectReason::bad_framing,
                    "address '" + std::string(address) + "' is not A-Z/0-9");
    }
  }
  if (address.front() == 'P') {
    sentence.proprietary = true;
    sentence.type = address;
  } else if (address.size() == 5) {
    sentence.talker = address.substr(0, 2);
    sentence.type = address.substr(2);
  } else {
    return reject(RejectReason::bad_framing,
                  "address '" + std::string(address) + "' is not talker (2) + type (3)");
  }

  if (comma != std::string_view::npos) {
    std::string_view rest = body.substr(comma + 1);
    while (true) {
      const std::size_t next = rest.find(',');
      sentence.fields.push_back(rest.substr(0, next));
      if (next == std::string_view::npos)
        break;
      rest = rest.substr(next + 1);
    }
  }
  return sentence;
}

}  // namespace rv::firmware::sensors
