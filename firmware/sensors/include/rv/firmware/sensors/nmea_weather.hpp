#pragma once
// NMEA 0183 weather sentences into MetSample, one sample per sentence with the fields that
// sentence carries (the history layer merges them by time):
//   MDA  meteorological composite: pressure (bar preferred, else inHg), air and water
//        temperature, relative humidity, dew point, wind direction (true, else magnetic) and
//        speed (m/s preferred, else knots);
//   MWV  wind angle relative to the instrument/vessel reference (R apparent, T true), speed
//        in K (km/h), M (m/s), N (knots) or S (mph), status A/V;
//   MWD  wind direction from true (else magnetic) north, speed (m/s, else knots);
//   MTW  water temperature (C);
//   XDR  transducer quadruples (type, value, unit, name): C/C air temperature, P/B|P|H
//        pressure, H/P humidity; other quadruples, and temperatures or pressures whose name
//        is not an air/baro name, are counted and ignored.
#include <cstdint>
#include <optional>
#include <string_view>

#include "rv/firmware/sensors/nmea_sentence.hpp"
#include "rv/firmware/sensors/parse_counters.hpp"
#include "rv/firmware/sensors/sensor_records.hpp"

namespace rv::firmware::sensors {

// MDA, MWV, MWD, MTW, XDR.
bool is_nmea_weather_type(std::string_view type) noexcept;

struct NmeaWeatherResult {
  DecodeResult decode{};
  std::optional<MetSample> sample{};      // absent when the sentence held no valid value
  std::uint32_t ignored_transducers = 0;  // XDR quadruples of types the rig does not use
};

NmeaWeatherResult decode_nmea_weather(const NmeaSentence& sentence, std::int64_t monotonic_ns);

}  // namespace rv::firmware::sensors
