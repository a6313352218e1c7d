#include "rv/firmware/sensor_sim/wxt_station_sim.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "rv/core/error.hpp"
#include "rv/firmware/sensor_sim/nmea_format.hpp"

namespace rv::firmware::sensor_sim {

namespace {

std::string direction_text(double degrees) {
  long whole = std::lround(degrees) % 360;
  if (whole < 0)
    whole += 360;
  char text[8];
  std::snprintf(text, sizeof text, "%03ld", whole);
  return text;
}

}  // namespace

std::string WxtStationSimOptions::validate() const {
  if (!std::isalnum(static_cast<unsigned char>(address)))
    return std::string("address must be a letter or digit, got '") + address + "'";
  if (!(supply_voltage_v > 0.0 && supply_voltage_v < 40.0))
    return "supply_voltage_v must be within 0..40";
  return weather.validate();
}

std::uint16_t wxt_crc(std::string_view text) noexcept {
  std::uint16_t crc = 0;
  for (const char c : text) {
    crc = static_cast<std::uint16_t>(crc ^ static_cast<std::uint8_t>(c));
    for (int bit = 0; bit < 8; ++bit)
      crc = (crc & 1U) != 0 ? static_cast<std::uint16_t>((crc >> 1) ^ 0xA001U)
                            : static_cast<std::uint16_t>(crc >> 1);
  }
  return crc;
}

std::string wxt_crc_text(std::uint16_t crc) {
  return {static_cast<char>(0x40 | (crc >> 12)), static_cast<char>(0x40 | ((crc >> 6) & 0x3F)),
          static_cast<char>(0x40 | (crc & 0x3F))};
}

WxtStationSim::WxtStationSim(WxtStationSimOptions options)
    : options_(options), model_(options.weather), random_(options.weather.seed ^ 0x5754ULL) {
  if (const std::string problem = options_.validate(); !problem.empty())
    throw rv::Error("simulated WXT station: " + problem);
}

std::string WxtStationSim::composite_message(std::int64_t utc_unix_ms) {
  last_ = model_.sample(utc_unix_ms);
  const WeatherState& w = last_;
  const double heating_c = w.air_temperature_c + 0.4 + random_.gaussian(0.1);
  const double supply_v = options_.supply_voltage_v + random_.gaussian(0.03);
  std::string m;
  m += options_.address;
  m += options_.with_crc ? "r0" : "R0";
  m += ",Dn=" + direction_text(w.wind_direction_min_deg) + "D";
  m += ",Dm=" + direction_text(w.wind_direction_deg) + "D";
  m += ",Dx=" + direction_text(w.wind_direction_max_deg) + "D";
  m += ",Sn=" + fixed(w.wind_speed_min_m_s, 1) + "M";
  m += ",Sm=" + fixed(w.wind_speed_m_s, 1) + "M";
  m += ",Sx=" + fixed(w.wind_speed_max_m_s, 1) + "M";
  m += ",Ta=" + fixed(w.air_temperature_c, 1) + "C";
  m += ",Ua=" + fixed(w.relative_humidity_percent, 1) + "P";
  m += ",Pa=" + fixed(w.pressure_hpa, 1) + "H";
  m += ",Rc=0.00M,Rd=0s,Ri=0.0M,Hc=0.0M,Hd=0s,Hi=0.0M";
  m += ",Th=" + fixed(heating_c, 1) + "C";
  m += ",Vh=0.0N";
  m += ",Vs=" + fixed(supply_v, 1) + "V";
  m += ",Vr=3.520V";
  if (options_.with_crc)
    m += wxt_crc_text(wxt_crc(m));
  return m;
}

}  // namespace rv::firmware::sensor_sim
