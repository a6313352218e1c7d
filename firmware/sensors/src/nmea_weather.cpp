#include "rv/firmware/sensors/nmea_weather.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include "rv/firmware/sensors/nmea_fields.hpp"
#include "rv/firmware/sensors/unit_conversions.hpp"

namespace rv::firmware::sensors {
namespace {

struct Decoder {
  const NmeaSentence& s;
  NmeaWeatherResult& result;

  bool fail(RejectReason reason, std::size_t field, const std::string& detail) {
    result.decode.rejection = Rejection{.reason = reason,
                                        .field = static_cast<int>(field),
                                        .detail = std::string(s.type) + " " + detail};
    return false;
  }
  bool need(std::size_t count) {
    if (s.field_count() >= count)
      return true;
    return fail(RejectReason::truncated, s.field_count(),
                "has " + std::to_string(s.field_count()) + " fields, expected at least " +
                    std::to_string(count));
  }
  // Reads a number field; an empty one counts as an invalid value.
  bool number(std::size_t field, std::optional<double>& out) {
    if (!parse_optional_number(s.field(field), out)) {
      return fail(RejectReason::bad_field, field,
                  "field " + std::to_string(field) + ": expected a number, got '" +
                      std::string(s.field(field)) + "'");
    }
    if (!out)
      ++result.decode.invalid_values;
    return true;
  }
  bool unit(std::size_t field, std::string_view allowed) {
    const std::string_view text = s.field(field);
    if (text.empty() || (text.size() == 1 && allowed.find(text[0]) != std::string_view::npos)) {
      return true;
    }
    return fail(RejectReason::bad_field, field,
                "field " + std::to_string(field) + ": expected a unit of '" + std::string(allowed) +
                    "', got '" + std::string(text) + "'");
  }
};

std::optional<double> speed_to_m_s(std::optional<double> value, std::string_view unit) {
  if (!value)
    return std::nullopt;
  if (unit == "M")
    return *value;
  if (unit == "N")
    return *value * units::knot_m_s;
  if (unit == "K")
    return *value * units::km_h_m_s;
  if (unit == "S")
    return *value * units::mph_m_s;
  return std::nullopt;
}

std::string upper(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](char c) {
    return static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  });
  return out;
}

// XDR names that mean outside air: "" and "0" (Vaisala WXT transducer id 0), anything with
// AIR (B&G "AIRTEMP", Airmar "TempAir", NMEA 4 "ENV_OUTAIR_T") or, for pressure, BARO/PRESS.
bool is_air_name(std::string_view name, bool pressure) {
  const std::string text = upper(name);
  if (text.empty() || text == "0")
    return true;
  if (text.find("AIR") != std::string::npos)
    return true;
  return pressure &&
         (text.find("BARO") != std::string::npos || text.find("PRESS") != std::string::npos);
}

void decode_mwv(Decoder& d, MetSample& m) {
  if (!d.need(5))
    return;
  std::optional<double> angle;
  std::optional<double> speed;
  if (!d.number(1, angle) || !d.number(3, speed) || !d.unit(4, "KMNS"))
    return;
  const std::string_view reference = d.s.field(2);
  if (reference != "R" && reference != "T") {
    d.fail(RejectReason::bad_field, 2, "field 2: expected R or T");
    return;
  }
  const std::string_view status = d.s.field(5);
  if (status != "A" && status != "V") {
    d.fail(RejectReason::bad_field, 5, "field 5: expected status A or V");
    return;
  }
  if (status == "V") {
    d.result.decode.invalid_values += (angle ? 1U : 0U) + (speed ? 1U : 0U);
    return;
  }
  m.wind_direction_deg = angle;
  m.wind_speed_m_s = speed_to_m_s(speed, d.s.field(4));
  if (angle)
    m.wind_reference =
        reference == "R" ? WindReference::relative_apparent : WindReference::relative_true;
}

void decode_mwd(Decoder& d, MetSample& m) {
  if (!d.need(8))
    return;
  std::optional<double> true_deg;
  std::optional<double> magnetic_deg;
  std::optional<double> knots;
  std::optional<double> m_s;
  if (!d.number(1, true_deg) || !d.unit(2, "T") || !d.number(3, magnetic_deg) || !d.unit(4, "M") ||
      !d.number(5, knots) || !d.unit(6, "N") || !d.number(7, m_s) || !d.unit(8, "M")) {
    return;
  }
  if (true_deg) {
    m.wind_direction_deg = true_deg;
    m.wind_reference = WindReference::true_north;
  } else if (magnetic_deg) {
    m.wind_direction_deg = magnetic_deg;
    m.wind_reference = WindReference::magnetic_north;
  }
  m.wind_speed_m_s = m_s ? m_s : speed_to_m_s(knots, "N");
}

void decode_mtw(Decoder& d, MetSample& m) {
  if (!d.need(2) || !d.unit(2, "C"))
    return;
  d.number(1, m.water_temperature_c);
}

void decode_mda(Decoder& d, MetSample& m) {
  if (!d.need(20))
    return;
  std::optional<double> inhg, bar, air, water, rh, absolute, dew, dir_true, dir_mag, knots, m_s;
  if (!d.number(1, inhg) || !d.unit(2, "I") || !d.number(3, bar) || !d.unit(4, "B") ||
      !d.number(5, air) || !d.unit(6, "C") || !d.number(7, water) || !d.unit(8, "C") ||
      !d.number(9, rh) || !d.number(10, absolute) || !d.number(11, dew) || !d.unit(12, "C") ||
      !d.number(13, dir_true) || !d.unit(14, "T") || !d.number(15, dir_mag) || !d.unit(16, "M") ||
      !d.number(17, knots) || !d.unit(18, "N") || !d.number(19, m_s) || !d.unit(20, "M")) {
    return;
  }
  if (bar) {
    m.pressure_pa = *bar * units::bar_pa;
  } else if (inhg) {
    m.pressure_pa = *inhg * units::inhg_pa;
  }
  m.air_temperature_c = air;
  m.water_temperature_c = water;
  m.relative_humidity_percent = rh;
  m.dew_point_c = dew;
  if (dir_true) {
    m.wind_direction_deg = dir_true;
    m.wind_reference = WindReference::true_north;
  } else if (dir_mag) {
    m.wind_direction_deg = dir_mag;
    m.wind_reference = WindReference::magnetic_north;
  }
  m.wind_speed_m_s = m_s ? m_s : speed_to_m_s(knots, "N");
}

void decode_xdr(Decoder& d, MetSample& m) {
  const std::size_t count = d.s.field_count();
  if (count < 4 || count % 4 != 0) {
    d.fail(
        RejectReason::truncated, count,
        "has " + std::to_string(count) + " fields, expected quadruples (type, value, unit, name)");
    return;
  }
  for (std::size_t first = 1; first + 3 <= count; first += 4) {
    const std::string_view type = d.s.field(first);
    const std::string_view unit = d.s.field(first + 2);
    const std::string_view name = d.s.field(first + 3);
    const bool temperature = type == "C" && is_air_name(name, false);
    const bool pressure = type == "P" && is_air_name(name, true);
    const bool humidity = type == "H";
    if (!temperature && !pressure && !humidity) {
      ++d.result.ignored_transducers;
      continue;
    }
    std::optional<double> value;
    if (!d.number(first + 1, value))
      return;
    if (temperature) {
      if (!d.unit(first + 2, "CF"))
        return;
      if (value)
        m.air_temperature_c = unit == "F" ? units::fahrenheit_to_celsius(*value) : *value;
    } else if (pressure) {
      // B bar, P pascal (NMEA); H hPa (Vaisala WXT).
      if (!d.unit(first + 2, "BPH"))
        return;
      if (value) {
        m.pressure_pa = *value * (unit == "B" ? units::bar_pa : unit == "H" ? units::hpa_pa : 1.0);
      }
    } else {
      if (!d.unit(first + 2, "P"))
        return;  // percent relative humidity
      if (value)
        m.relative_humidity_percent = value;
    }
  }
}

}  // namespace

bool is_nmea_weather_type(std::string_view type) noexcept {
  return type == "MDA" || type == "MWV" || type == "MWD" || type == "MTW" || type == "XDR";
}

NmeaWeatherResult decode_nmea_weather(const NmeaSentence& sentence, std::int64_t monotonic_ns) {
  NmeaWeatherResult result;
  Decoder decoder{sentence, result};
  MetSample sample;
  sample.monotonic_ns = monotonic_ns;
  sample.source = SensorSource::nmea;
  const std::string_view type = sentence.type;
  if (type == "MWV") {
    decode_mwv(decoder, sample);
  } else if (type == "MWD") {
    decode_mwd(decoder, sample);
  } else if (type == "MTW") {
    decode_mtw(decoder, sample);
  } else if (type == "MDA") {
    decode_mda(decoder, sample);
  } else if (type == "XDR") {
    decode_xdr(decoder, sample);
  } else {
    decoder.fail(RejectReason::bad_framing, 0, "is not a weather sentence");
  }
  if (!result.decode.rejection && !sample.empty())
    result.sample = sample;
  return result;
}

}  // namespace rv::firmware::sensors
