// NMEA weather sentences (MDA, MWV, MWD, MTW, XDR) into MetSample, table-driven.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "rv/firmware/sensors/nmea_weather.hpp"
#include "rv/firmware/sensors/unit_conversions.hpp"

using namespace rv::firmware::sensors;

namespace {

NmeaWeatherResult decode(std::string_view body) {
  static constexpr char hex[] = "0123456789ABCDEF";
  const unsigned sum = nmea_checksum(body);
  const std::string line = "$" + std::string(body) + "*" + hex[sum >> 4U] + hex[sum & 0xFU];
  const auto framed = parse_nmea_sentence(line);
  REQUIRE(std::holds_alternative<NmeaSentence>(framed));
  return decode_nmea_weather(std::get<NmeaSentence>(framed), 42);
}

}  // namespace

TEST_CASE("MWV: relative and true wind, speed units, status") {
  // From bundg_zeus_9.log.
  auto r = decode("WIMWV,57.5,R,13.0,N,A");
  REQUIRE(r.sample);
  CHECK(r.sample->monotonic_ns == 42);
  CHECK(r.sample->source == SensorSource::nmea);
  CHECK(*r.sample->wind_direction_deg == doctest::Approx(57.5));
  CHECK(r.sample->wind_reference == WindReference::relative_apparent);
  CHECK(*r.sample->wind_speed_m_s == doctest::Approx(13.0 * 1852.0 / 3600.0));
  r = decode("WIMWV,96.6,T,11.2,N,A");
  CHECK(r.sample->wind_reference == WindReference::relative_true);

  struct Case {
    const char* unit;
    double m_s;
  };
  for (const Case& c : {Case{"M", 10.0}, Case{"K", 10.0 / 3.6}, Case{"N", 10.0 * 1852.0 / 3600.0},
                        Case{"S", 10.0 * 0.44704}}) {
    CAPTURE(std::string(c.unit));
    r = decode(std::string("WIMWV,10,R,10.0,") + c.unit + ",A");
    REQUIRE(r.sample);
    CHECK(*r.sample->wind_speed_m_s == doctest::Approx(c.m_s));
  }
  r = decode("WIMWV,57.5,R,13.0,N,V");  // invalid data: no sample, values counted
  CHECK_FALSE(r.decode.rejection);
  CHECK_FALSE(r.sample);
  CHECK(r.decode.invalid_values == 2);
  CHECK(decode("WIMWV,57.5,X,13.0,N,A").decode.rejection->reason == RejectReason::bad_field);
  CHECK(decode("WIMWV,57.5,R,13.0,Q,A").decode.rejection->field == 4);
  CHECK(decode("WIMWV,57.5,R,13.0").decode.rejection->reason == RejectReason::truncated);
}

TEST_CASE("MWD: true direction preferred, m/s speed preferred") {
  auto r = decode("WIMWD,328.2,T,326.8,M,11.2,N,5.8,M");  // bundg_zeus_9.log
  REQUIRE(r.sample);
  CHECK(*r.sample->wind_direction_deg == doctest::Approx(328.2));
  CHECK(r.sample->wind_reference == WindReference::true_north);
  CHECK(*r.sample->wind_speed_m_s == doctest::Approx(5.8));
  r = decode("WIMWD,,T,326.8,M,11.2,N,,M");
  CHECK(*r.sample->wind_direction_deg == doctest::Approx(326.8));
  CHECK(r.sample->wind_reference == WindReference::magnetic_north);
  CHECK(*r.sample->wind_speed_m_s == doctest::Approx(11.2 * units::knot_m_s));
  CHECK(r.decode.invalid_values == 2);
}

TEST_CASE("MTW: water temperature, empty value counted") {
  auto r = decode("INMTW,17.9,C");  // humminbird-M37.log
  REQUIRE(r.sample);
  CHECK(*r.sample->water_temperature_c == doctest::Approx(17.9));
  r = decode("SDMTW,,C");  // bundg_zeus_9.log: the plotter sends it empty
  CHECK_FALSE(r.sample);
  CHECK_FALSE(r.decode.rejection);
  CHECK(r.decode.invalid_values == 1);
  CHECK(decode("INMTW,17.9,F").decode.rejection->reason == RejectReason::bad_field);
}

TEST_CASE("MDA: composite meteorological sentence") {
  auto r =
      decode("WIMDA,29.9125,I,1.0130,B,21.5,C,15.2,C,55.0,,12.1,C,180.0,T,178.5,M,5.0,N,2.6,M");
  REQUIRE(r.sample);
  const MetSample& m = *r.sample;
  CHECK(*m.pressure_pa == doctest::Approx(101300.0));  // bar preferred over inHg
  CHECK(*m.air_temperature_c == doctest::Approx(21.5));
  CHECK(*m.water_temperature_c == doctest::Approx(15.2));
  CHECK(*m.relative_humidity_percent == doctest::Approx(55.0));
  CHECK(*m.dew_point_c == doctest::Approx(12.1));
  CHECK(*m.wind_direction_deg == doctest::Approx(180.0));
  CHECK(m.wind_reference == WindReference::true_north);
  CHECK(*m.wind_speed_m_s == doctest::Approx(2.6));
  CHECK(r.decode.invalid_values == 1);  // absolute humidity empty
  r = decode("WIMDA,29.9125,I,,B,,C,,C,,,,C,,T,,M,,N,,M");
  CHECK(*r.sample->pressure_pa == doctest::Approx(29.9125 * 3386.388640341));
  CHECK(decode("WIMDA,29.9125,I,1.0130,B").decode.rejection->reason == RejectReason::truncated);
}

TEST_CASE("XDR: air temperature, pressure, humidity, other transducers ignored") {
  // Vaisala WXT NMEA PTU message (transducer ids 0 = air, 1 = internal).
  auto r = decode("WIXDR,C,23.3,C,0,C,24.0,C,1,H,50.1,P,0,P,1009.5,H,0");
  REQUIRE(r.sample);
  CHECK(*r.sample->air_temperature_c == doctest::Approx(23.3));
  CHECK(*r.sample->relative_humidity_percent == doctest::Approx(50.1));
  CHECK(*r.sample->pressure_pa == doctest::Approx(100950.0));
  CHECK(r.ignored_transducers == 1);  // internal temperature
  r = decode("IIXDR,P,1.0132,B,Barometer,C,68.0,F,TempAir");
  CHECK(*r.sample->pressure_pa == doctest::Approx(101320.0));
  CHECK(*r.sample->air_temperature_c == doctest::Approx(20.0));
  r = decode("IIXDR,P,101320,P,BARO");
  CHECK(*r.sample->pressure_pa == doctest::Approx(101320.0));
  // bundg_zeus_9.log: air temperature and barometer present but empty, heel/trim/rudder.
  r = decode("IIXDR,C,,C,AIRTEMP,A,-1.0,D,HEEL,A,2.9,D,TRIM,P,,B,BARO,A,-3.9,D,RUDDER");
  CHECK_FALSE(r.decode.rejection);
  CHECK_FALSE(r.sample);
  CHECK(r.decode.invalid_values == 2);
  CHECK(r.ignored_transducers == 3);
  CHECK(decode("IIXDR,C,21.0,C").decode.rejection->reason == RejectReason::truncated);
  CHECK(decode("IIXDR,C,21.0,K,AIR").decode.rejection->reason == RejectReason::bad_field);
  CHECK(decode("IIXDR,C,warm,C,AIR").decode.rejection->field == 2);
}
