// The simulated WXT: its composite messages parsed by the rig's own WxtParser (rv_sensors)
// with every field present and within the model's ranges, the optional CRC form, and the
// weather model's diurnal cycle (minimum near sunrise, maximum mid-afternoon).
#include <doctest/doctest.h>

#include <algorithm>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/firmware/sensor_sim/utc_clock.hpp"
#include "rv/firmware/sensor_sim/weather_model.hpp"
#include "rv/firmware/sensor_sim/wxt_station_sim.hpp"
#include "rv/firmware/sensors/wxt_parser.hpp"

namespace sim = rv::firmware::sensor_sim;
namespace sensors = rv::firmware::sensors;

namespace {

const std::int64_t kMidsummer = sim::unix_ms_of_date(2024, 6, 21);
const std::int64_t kMidwinter = sim::unix_ms_of_date(2024, 12, 21);

sim::WxtStationSimOptions warren(bool with_crc = false) {
  sim::WxtStationSimOptions options;
  options.with_crc = with_crc;
  options.weather.latitude_deg = 42.5128;
  options.weather.longitude_deg = -83.0353;
  return options;
}

}  // namespace

TEST_CASE("a day of composite messages parses with every field present and in range") {
  sim::WxtStationSim station(warren());
  std::vector<sensors::MetSample> samples;
  sensors::WxtParser parser([&](const sensors::MetSample& s) { samples.push_back(s); });
  std::string first;
  for (int i = 0; i < 24 * 12; ++i) {  // every 5 minutes for a day
    const std::string line = station.composite_message(kMidsummer + i * 300'000LL);
    if (first.empty())
      first = line;
    parser.feed_line(line, i);
  }
  MESSAGE("first message: " << first);
  CHECK(first.rfind("0R0,Dn=", 0) == 0);
  CHECK(first.find(",Rc=0.00M,Rd=0s,Ri=0.0M,Hc=0.0M,Hd=0s,Hi=0.0M,") != std::string::npos);
  CHECK(first.find(",Vh=0.0N,") != std::string::npos);
  REQUIRE(samples.size() == 24 * 12);
  CHECK(parser.counters().rejected_total() == 0);
  CHECK(parser.counters().invalid_values == 0);
  CHECK(parser.unused_parameters() == 5 * samples.size());  // Hc Hd Hi Vh Vr
  for (const sensors::MetSample& s : samples) {
    REQUIRE(s.air_temperature_c);
    REQUIRE(s.relative_humidity_percent);
    REQUIRE(s.pressure_pa);
    REQUIRE(s.wind_direction_deg);
    REQUIRE(s.wind_direction_min_deg);
    REQUIRE(s.wind_direction_max_deg);
    REQUIRE(s.wind_speed_m_s);
    REQUIRE(s.wind_speed_min_m_s);
    REQUIRE(s.wind_speed_max_m_s);
    REQUIRE(s.rain_accumulation_mm);
    REQUIRE(s.rain_duration_s);
    REQUIRE(s.rain_intensity_mm_h);
    REQUIRE(s.heating_temperature_c);
    REQUIRE(s.supply_voltage_v);
    CHECK(s.wind_reference == sensors::WindReference::instrument_north_mark);
    CHECK(*s.air_temperature_c >= 20.0 - 6.0 - 1.0);
    CHECK(*s.air_temperature_c <= 20.0 + 6.0 + 1.0);
    CHECK(*s.relative_humidity_percent >= 30.0);
    CHECK(*s.relative_humidity_percent <= 100.0);
    CHECK(*s.pressure_pa >= 100'800.0);
    CHECK(*s.pressure_pa <= 101'800.0);
    for (const auto& d :
         {s.wind_direction_deg, s.wind_direction_min_deg, s.wind_direction_max_deg}) {
      CHECK(*d >= 0.0);
      CHECK(*d < 360.0);
    }
    CHECK(*s.wind_speed_min_m_s <= *s.wind_speed_m_s);
    CHECK(*s.wind_speed_m_s <= *s.wind_speed_max_m_s);
    CHECK(*s.wind_speed_max_m_s < 15.0);
    CHECK(*s.rain_accumulation_mm == 0.0);
    CHECK(*s.rain_intensity_mm_h == 0.0);
    CHECK(*s.supply_voltage_v == doctest::Approx(12.0).epsilon(0.02));
  }
}

TEST_CASE("the CRC form 0r0...XYZ verifies with the parser's CRC and require_crc") {
  // The guide's polled query "0r0Kld" carries the CRC of "0r0".
  CHECK(sim::wxt_crc_text(sim::wxt_crc("0r0")) == "Kld");
  CHECK(sim::wxt_crc("0R0,Ta=20.1C") == sensors::wxt_crc16("0R0,Ta=20.1C"));
  sim::WxtStationSim station(warren(true));
  std::vector<sensors::MetSample> samples;
  sensors::WxtParser parser([&](const sensors::MetSample& s) { samples.push_back(s); },
                            {.require_crc = true});
  // The encoding spans 0x40..0x7F, so about 1 CRC in 22 holds a DEL (0x7F): the parser
  // must accept it there. Over 200 messages some CRCs hold one (the test says how many).
  std::size_t with_del = 0;
  for (int i = 0; i < 200; ++i) {
    const std::string line = station.composite_message(kMidsummer + i * 5000LL);
    CHECK(line.rfind("0r0,", 0) == 0);
    const std::string crc = line.substr(line.size() - 3);
    CHECK(crc == sensors::wxt_crc_characters(sensors::wxt_crc16(line.substr(0, line.size() - 3))));
    if (crc.find('\x7f') != std::string::npos)
      ++with_del;
    parser.feed_line(line, i);
  }
  MESSAGE(with_del << " of 200 CRCs contain DEL (0x7F)");
  CHECK(samples.size() == 200);
  CHECK(parser.counters().rejected_total() == 0);
}

TEST_CASE("over a day the temperature is lowest near sunrise and highest mid-afternoon") {
  for (const std::int64_t day : {kMidsummer, kMidwinter}) {
    sim::WxtStationSim station(warren());
    const sim::WeatherModel& model = station.model();
    std::int64_t coldest_ms = 0;
    std::int64_t warmest_ms = 0;
    double coldest = 1e9;
    double warmest = -1e9;
    // A solar day, starting at local solar midnight, sampled every 5 minutes.
    const std::int64_t start = day + static_cast<std::int64_t>(83.0353 / 15.0 * 3'600'000.0);
    for (std::int64_t t = start; t < start + 86'400'000; t += 300'000) {
      station.composite_message(t);
      const double ta = station.last_state().air_temperature_c;
      if (ta < coldest)
        coldest = ta, coldest_ms = t;
      if (ta > warmest)
        warmest = ta, warmest_ms = t;
    }
    const double sunrise_h = model.sunrise_solar_hour(start);
    const double coldest_h = model.solar_hour(coldest_ms);
    const double warmest_h = model.solar_hour(warmest_ms);
    MESSAGE("sunrise " << sunrise_h << " h, coldest " << coldest << " C at " << coldest_h
                       << " h, warmest " << warmest << " C at " << warmest_h << " h (solar)");
    CHECK(std::fabs(coldest_h - sunrise_h) < 1.0);
    CHECK(warmest_h > 13.5);
    CHECK(warmest_h < 16.5);
    CHECK(warmest - coldest > 10.0);  // the +-6 C cycle
    CHECK(warmest - coldest < 14.0);
    // The noise-free shape has its extremes exactly there.
    const auto at_hour = [&](double h) {
      return start + static_cast<std::int64_t>(h * 3'600'000.0);
    };
    CHECK(model.diurnal_shape(at_hour(sunrise_h)) == doctest::Approx(-1.0));
    CHECK(model.diurnal_shape(at_hour(15.0)) == doctest::Approx(1.0));
  }
  // Sunrise at 42.5 N: about 4.4 h solar time at midsummer, 7.5 h at midwinter.
  sim::WeatherModel model(warren().weather);
  CHECK(model.sunrise_solar_hour(kMidsummer) == doctest::Approx(4.4).epsilon(0.03));
  CHECK(model.sunrise_solar_hour(kMidwinter) == doctest::Approx(7.5).epsilon(0.03));
}

TEST_CASE("humidity falls as the air warms (constant dew point)") {
  sim::WeatherModel model(warren().weather);
  const auto dawn = model.sample(kMidsummer + 10 * 3'600'000LL);       // ~04:30 solar
  const auto afternoon = model.sample(kMidsummer + 20 * 3'600'000LL);  // ~14:30 solar
  CHECK(afternoon.air_temperature_c > dawn.air_temperature_c + 8.0);
  CHECK(afternoon.relative_humidity_percent < dawn.relative_humidity_percent - 20.0);
}

TEST_CASE("invalid station options are one clear error") {
  sim::WxtStationSimOptions options;
  options.weather.temperature_amplitude_c = -1.0;
  CHECK_THROWS_WITH_AS(sim::WxtStationSim{options}, doctest::Contains("temperature_amplitude_c"),
                       rv::Error);
}
