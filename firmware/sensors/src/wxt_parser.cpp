#include "rv/firmware/sensors/wxt_parser.hpp"

#include <string>

#include "rv/core/parse.hpp"
#include "rv/firmware/sensors/nmea_fields.hpp"
#include "rv/firmware/sensors/unit_conversions.hpp"

namespace rv::firmware::sensors {
namespace {

bool is_address(char c) noexcept {
  return (c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

// The meaning of one parameter's value with its unit letter, or nullopt for a unit the
// parameter does not have.
enum class Quantity {
  direction,
  speed,
  temperature,
  humidity,
  pressure,
  rain,
  duration,
  intensity,
  heating,
  supply,
  solar,
  unused
};

Quantity quantity_of(std::string_view key) noexcept {
  if (key == "Dn" || key == "Dm" || key == "Dx")
    return Quantity::direction;
  if (key == "Sn" || key == "Sm" || key == "Sx")
    return Quantity::speed;
  if (key == "Ta")
    return Quantity::temperature;
  if (key == "Ua")
    return Quantity::humidity;
  if (key == "Pa")
    return Quantity::pressure;
  if (key == "Rc")
    return Quantity::rain;
  if (key == "Rd")
    return Quantity::duration;
  if (key == "Ri")
    return Quantity::intensity;
  if (key == "Th")
    return Quantity::heating;
  if (key == "Vs")
    return Quantity::supply;
  if (key == "Sr")
    return Quantity::solar;
  return Quantity::unused;
}

std::optional<double> to_si(Quantity quantity, double value, char unit) noexcept {
  switch (quantity) {
    case Quantity::direction:
      if (unit == 'D')
        return value;
      break;
    case Quantity::speed:
      if (unit == 'M')
        return value;
      if (unit == 'K')
        return value * units::km_h_m_s;
      if (unit == 'S')
        return value * units::mph_m_s;
      if (unit == 'N')
        return value * units::knot_m_s;
      break;
    case Quantity::temperature:
    case Quantity::heating:
      if (unit == 'C')
        return value;
      if (unit == 'F')
        return units::fahrenheit_to_celsius(value);
      break;
    case Quantity::humidity:
      if (unit == 'P')
        return value;
      break;
    case Quantity::pressure:
      if (unit == 'H')
        return value * units::hpa_pa;
      if (unit == 'P')
        return value;
      if (unit == 'B')
        return value * units::bar_pa;
      if (unit == 'M')
        return value * units::mmhg_pa;
      if (unit == 'I')
        return value * units::inhg_pa;
      break;
    case Quantity::rain:
      if (unit == 'M')
        return value;
      if (unit == 'I')
        return value * units::inch_mm;
      break;
    case Quantity::duration:
      if (unit == 's')
        return value;
      break;
    case Quantity::intensity:
      if (unit == 'M')
        return value;
      if (unit == 'I')
        return value * units::inch_mm;
      break;
    case Quantity::supply:
    case Quantity::solar:
      if (unit == 'V')
        return value;
      break;
    case Quantity::unused:
      return value;
  }
  return std::nullopt;
}

std::optional<double>* slot_of(std::string_view key, MetSample& m) noexcept {
  if (key == "Dn")
    return &m.wind_direction_min_deg;
  if (key == "Dm")
    return &m.wind_direction_deg;
  if (key == "Dx")
    return &m.wind_direction_max_deg;
  if (key == "Sn")
    return &m.wind_speed_min_m_s;
  if (key == "Sm")
    return &m.wind_speed_m_s;
  if (key == "Sx")
    return &m.wind_speed_max_m_s;
  if (key == "Ta")
    return &m.air_temperature_c;
  if (key == "Ua")
    return &m.relative_humidity_percent;
  if (key == "Pa")
    return &m.pressure_pa;
  if (key == "Rc")
    return &m.rain_accumulation_mm;
  if (key == "Rd")
    return &m.rain_duration_s;
  if (key == "Ri")
    return &m.rain_intensity_mm_h;
  if (key == "Th")
    return &m.heating_temperature_c;
  if (key == "Vs")
    return &m.supply_voltage_v;
  if (key == "Sr")
    return &m.global_horizontal_irradiance_w_m2;
  return nullptr;
}

WxtDecoded reject(RejectReason reason, int field, std::string detail) {
  WxtDecoded decoded;
  decoded.decode = DecodeResult::reject(reason, field, "WXT " + std::move(detail));
  return decoded;
}

}  // namespace

std::uint16_t wxt_crc16(std::string_view text) noexcept {
  // WXT520 User's Guide, appendix "CRC-16 computation": initial value 0; per byte XOR, then
  // 8 times: shift right, XOR 0xA001 when the bit shifted out was 1.
  unsigned crc = 0;
  for (const char c : text) {
    crc ^= static_cast<unsigned char>(c);
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 1U) != 0 ? (crc >> 1U) ^ 0xA001U : crc >> 1U;
    }
  }
  return static_cast<std::uint16_t>(crc);
}

std::string wxt_crc_characters(std::uint16_t crc) {
  return {static_cast<char>(0x40U | (crc >> 12U)), static_cast<char>(0x40U | ((crc >> 6U) & 0x3FU)),
          static_cast<char>(0x40U | (crc & 0x3FU))};
}

WxtDecoded decode_wxt_line(std::string_view line, std::int64_t monotonic_ns,
                           const WxtParserOptions& options) {
  if (line.size() > options.max_line_bytes) {
    return reject(
        RejectReason::too_long, 0,
        std::to_string(line.size()) + " bytes, limit " + std::to_string(options.max_line_bytes));
  }
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n'))
    line.remove_suffix(1);
  // The 3-character CRC encodes 6 bits per character as 0x40 | bits, so its characters run
  // to 0x7F (DEL): allowed there, and only there.
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto byte = static_cast<unsigned char>(line[i]);
    const bool crc_position = i + 3 >= line.size();
    if (byte < 0x20 || byte > (crc_position ? 0x7F : 0x7E))
      return reject(RejectReason::bad_framing, 0, "non-printable byte");
  }
  if (line.size() < 2 || !is_address(line[0])) {
    return reject(RejectReason::bad_framing, 0, "expected a device address and a command");
  }
  if (options.address && line[0] != *options.address) {
    return reject(RejectReason::bad_framing, 0,
                  std::string("address '") + line[0] + "', expected '" + *options.address + "'");
  }
  const std::size_t comma = line.find(',');
  const std::string_view command =
      line.substr(1, comma == std::string_view::npos ? line.size() - 1 : comma - 1);
  const bool data = (command.size() >= 2 && (command[0] == 'R' || command[0] == 'r') &&
                     command[1] >= '0' && command[1] <= '5');
  if (!data) {
    for (const char c : command) {
      if (!(c >= 'A' && c <= 'Z') && !(c >= 'a' && c <= 'z')) {
        return reject(RejectReason::bad_framing, 0,
                      "'" + std::string(command) + "' is not a WXT command");
      }
    }
    if (command.empty() || command.size() > 3) {
      return reject(RejectReason::bad_framing, 0,
                    "'" + std::string(command) + "' is not a WXT command");
    }
    WxtDecoded ignored;
    ignored.ignored = true;
    return ignored;
  }

  std::string_view body = line;
  if (command[0] == 'r') {
    if (line.size() < 6)
      return reject(RejectReason::truncated, 0, "CRC message too short");
    const std::string_view crc_text = line.substr(line.size() - 3);
    body = line.substr(0, line.size() - 3);
    const std::string expected = wxt_crc_characters(wxt_crc16(body));
    if (crc_text != expected) {
      return reject(RejectReason::bad_checksum, 0,
                    "CRC: expected '" + expected + "', got '" + std::string(crc_text) + "'");
    }
  } else if (options.require_crc) {
    return reject(RejectReason::missing_checksum, 0, "message without CRC ('R', expected 'r')");
  }
  // The message id is the single digit after R; anything else before the comma is bad.
  const std::size_t body_comma = body.find(',');
  const std::string_view body_command =
      body.substr(1, body_comma == std::string_view::npos ? body.size() - 1 : body_comma - 1);
  if (body_command.size() != 2) {
    return reject(RejectReason::bad_framing, 0,
                  "'" + std::string(body_command) + "' is not aR0..aR5");
  }

  WxtDecoded decoded;
  decoded.message = body_command[1] - '0';
  MetSample sample;
  sample.monotonic_ns = monotonic_ns;
  sample.source = SensorSource::wxt;
  if (body_comma != std::string_view::npos) {
    std::string_view rest = body.substr(body_comma + 1);
    int field_number = 0;
    while (true) {
      const std::size_t next = rest.find(',');
      const std::string_view field = rest.substr(0, next);
      const bool last = next == std::string_view::npos;
      ++field_number;
      const RejectReason cut = last ? RejectReason::truncated : RejectReason::bad_field;
      if (field.empty()) {
        if (last)
          break;  // a trailing comma
        return reject(RejectReason::bad_field, field_number, "empty field");
      }
      const std::size_t equals = field.find('=');
      if (equals == std::string_view::npos) {
        return reject(cut, field_number,
                      "field '" + std::string(field) + "': expected Xx=<value><unit>");
      }
      if (equals != 2) {
        return reject(RejectReason::bad_field, field_number,
                      "field '" + std::string(field) + "': expected a two-letter parameter name");
      }
      const std::string_view key = field.substr(0, 2);
      const std::string_view text = field.substr(3);
      const Quantity quantity = quantity_of(key);
      if (key == "Id") {
        ++decoded.unused_parameters;  // the information field is text
      } else if (text.find('#') != std::string_view::npos) {
        ++decoded.decode.invalid_values;
      } else {
        std::size_t value_end = 0;
        while (value_end < text.size() &&
               ((text[value_end] >= '0' && text[value_end] <= '9') || text[value_end] == '.' ||
                text[value_end] == '-' || text[value_end] == '+')) {
          ++value_end;
        }
        std::optional<double> value;
        if (text.empty()) {
          return reject(cut, field_number, "field '" + std::string(field) + "': no value");
        }
        if (value_end == 0 || !parse_optional_number(text.substr(0, value_end), value) || !value) {
          return reject(RejectReason::bad_field, field_number,
                        "field '" + std::string(field) + "': expected a number");
        }
        if (text.size() == value_end) {
          return reject(cut, field_number, "field '" + std::string(field) + "': no unit letter");
        }
        if (text.size() != value_end + 1) {
          return reject(RejectReason::bad_field, field_number,
                        "field '" + std::string(field) + "': expected one unit letter");
        }
        const char unit = text[value_end];
        const std::optional<double> si = to_si(quantity, *value, unit);
        if (!si) {
          return reject(RejectReason::bad_field, field_number,
                        "field '" + std::string(field) + "': unit '" + std::string(1, unit) +
                            "' is not valid for " + std::string(key));
        }
        std::optional<double>* slot = slot_of(key, sample);
        if (quantity == Quantity::solar) {
          if (options.solar_radiation_scale_w_m2) {
            *slot = *si * *options.solar_radiation_scale_w_m2;
          } else {
            ++decoded.unused_parameters;
          }
        } else if (slot) {
          *slot = *si;
        } else {
          ++decoded.unused_parameters;
        }
      }
      if (last)
        break;
      rest = rest.substr(next + 1);
    }
  }
  if (sample.wind_direction_deg || sample.wind_direction_min_deg || sample.wind_direction_max_deg) {
    sample.wind_reference = WindReference::instrument_north_mark;
  }
  if (!sample.empty())
    decoded.sample = sample;
  return decoded;
}

LineOutcome WxtParser::feed_line(std::string_view line, std::int64_t monotonic_ns) {
  ++counters_.lines;
  if (line.size() <= options_.max_line_bytes && rv::trim(line).empty()) {
    ++counters_.blank_lines;
    return LineOutcome::blank;
  }
  WxtDecoded decoded = decode_wxt_line(line, monotonic_ns, options_);
  if (decoded.decode.rejection) {
    counters_.count_reject(decoded.decode.rejection->reason);
    last_rejection_ = std::move(decoded.decode.rejection);
    return LineOutcome::rejected;
  }
  if (decoded.ignored) {
    const std::size_t comma = line.find(',');
    counters_.count_ignored(line.substr(1, comma == std::string_view::npos ? 3 : comma - 1));
    return LineOutcome::ignored;
  }
  ++counters_.decoded;
  counters_.invalid_values += decoded.decode.invalid_values;
  unused_parameters_ += decoded.unused_parameters;
  if (decoded.sample && on_met_)
    on_met_(*decoded.sample);
  return LineOutcome::decoded;
}

}  // namespace rv::firmware::sensors
