// Vaisala WXT5x0 ASCII protocol, table-driven from the message examples of the WXT520 User's
// Guide (M210906EN-C, ch. 7) and the WXT530 series guide (M211840EN), with '#' invalid
// markers, partial messages, unit letters and the 3-character CRC.
#include <doctest/doctest.h>

#include <optional>
#include <string>
#include <vector>

#include "rv/firmware/sensors/unit_conversions.hpp"
#include "rv/firmware/sensors/wxt_parser.hpp"

using namespace rv::firmware::sensors;

namespace {

struct Expected {
  std::optional<double> MetSample::*field;
  double value;
};

struct Case {
  const char* name;
  const char* line;
  int message;
  std::vector<Expected> values;
  std::uint32_t invalid = 0;
  std::uint32_t unused = 0;
};

}  // namespace

TEST_CASE("WXT messages from the manual decode into SI values") {
  const std::vector<Case> cases = {
      {"wind, automatic mode",
       "0R1,Dm=027D,Sm=0.1M",
       1,
       {{&MetSample::wind_direction_deg, 27.0}, {&MetSample::wind_speed_m_s, 0.1}}},
      {"PTU in Fahrenheit",
       "0R2,Ta=74.6F,Ua=14.7P,Pa=1012.9H",
       2,
       {{&MetSample::air_temperature_c, (74.6 - 32.0) * 5.0 / 9.0},
        {&MetSample::relative_humidity_percent, 14.7},
        {&MetSample::pressure_pa, 101290.0}}},
      {"precipitation",
       "0R3,Rc=0.10M,Rd=2380s,Ri=0.0M,Hc=0.0M,Hd=0s,Hi=0.0M",
       3,
       {{&MetSample::rain_accumulation_mm, 0.10},
        {&MetSample::rain_duration_s, 2380.0},
        {&MetSample::rain_intensity_mm_h, 0.0}},
       0,
       3},
      {"supervisor with information field",
       "0R5,Th=76.1F,Vh=11.5N,Vs=11.5V,Vr=3.510V,Id=HEL___",
       5,
       {{&MetSample::heating_temperature_c, (76.1 - 32.0) * 5.0 / 9.0},
        {&MetSample::supply_voltage_v, 11.5}},
       0,
       3},
      {"automatic composite",
       "0R0,Dx=005D,Sx=2.8M,Ta=23.0C,Ua=30.0P,Pa=1028.2H,Hd=0.00M,Rd=10s,Th=23.6C",
       0,
       {{&MetSample::wind_direction_max_deg, 5.0},
        {&MetSample::wind_speed_max_m_s, 2.8},
        {&MetSample::air_temperature_c, 23.0},
        {&MetSample::relative_humidity_percent, 30.0},
        {&MetSample::pressure_pa, 102820.0},
        {&MetSample::rain_duration_s, 10.0},
        {&MetSample::heating_temperature_c, 23.6}},
       0,
       1},
      {"composite with rain in inches",
       "0R0,Dx=009D,Sx=0.2M,Ta=23.3C,Ua=37.5P,Pa=996.8H,Rc=0.010I,Vs=12.0V,Vh=0.0N",
       0,
       {{&MetSample::rain_accumulation_mm, 0.254}, {&MetSample::supply_voltage_v, 12.0}},
       0,
       1},
      {"composite on address P (NOAA WXT520 log)",
       "PR0,Dm=012D,Sn=12.3M,Sm=12.8M,Sx=13.2M,Ta=25.9C,Ua=76.2P,Pa=1010.7H,Rc=1.13M,Ri=0.0M",
       0,
       {{&MetSample::wind_direction_deg, 12.0},
        {&MetSample::wind_speed_min_m_s, 12.3},
        {&MetSample::wind_speed_m_s, 12.8},
        {&MetSample::wind_speed_max_m_s, 13.2},
        {&MetSample::rain_accumulation_mm, 1.13}}},
      {"wind with CRC",
       "0r1,Sn=0.1M,Sm=0.1M,Sx=0.1MGOG",
       1,
       {{&MetSample::wind_speed_min_m_s, 0.1}, {&MetSample::wind_speed_m_s, 0.1}}},
      {"PTU with CRC",
       "0r2,Ta=22.7C,Ua=55.5P,Pa=1004.7H@Fn",
       2,
       {{&MetSample::air_temperature_c, 22.7}, {&MetSample::pressure_pa, 100470.0}}},
      {"rain with CRC",
       "0r3,Rc=0.00M,Rd=0s,Ri=0.0MIlm",
       3,
       {{&MetSample::rain_accumulation_mm, 0.0}}},
      {"supervisor with CRC and an invalid heating voltage",
       "0r5,Th=25.0C,Vh=10.6#,Vs=10.8V,Vr=3.369VO]T",
       5,
       {{&MetSample::heating_temperature_c, 25.0}, {&MetSample::supply_voltage_v, 10.8}},
       1,
       1},
      {"full wind (WXT530 example, without its CRC)",
       "0R1,Dn=236D,Dm=283D,Dx=031D,Sn=0.0M,Sm=1.0M,Sx=2.2M",
       1,
       {{&MetSample::wind_direction_min_deg, 236.0},
        {&MetSample::wind_direction_deg, 283.0},
        {&MetSample::wind_direction_max_deg, 31.0},
        {&MetSample::wind_speed_max_m_s, 2.2}}},
      {"aux sensors (WXT536)", "0R4,Sr=0.5V,Ra=0.0M,Tr=13.2C,Sl=0.0V", 4, {}, 0, 4},
      {"invalid wind markers", "0R1,Dn=#D,Dm=#D,Dx=#D,Sn=#M,Sm=#M,Sx=#M", 1, {}, 6, 0},
      {"partial message: one field", "0R2,Pa=1013.2H", 2, {{&MetSample::pressure_pa, 101320.0}}},
      {"wind speed in km/h", "0R1,Sm=36.0K", 1, {{&MetSample::wind_speed_m_s, 10.0}}},
      {"wind speed in mph", "0R1,Sm=10.0S", 1, {{&MetSample::wind_speed_m_s, 4.4704}}},
      {"wind speed in knots",
       "0R1,Sm=10.0N",
       1,
       {{&MetSample::wind_speed_m_s, 10.0 * 1852.0 / 3600.0}}},
      {"pressure in Pa, bar, mmHg, inHg",
       "0R2,Pa=101325P",
       2,
       {{&MetSample::pressure_pa, 101325.0}}},
      {"pressure in bar", "0R2,Pa=1.01325B", 2, {{&MetSample::pressure_pa, 101325.0}}},
      {"pressure in mmHg", "0R2,Pa=760.0M", 2, {{&MetSample::pressure_pa, 760.0 * 133.322387415}}},
      {"pressure in inHg", "0R2,Pa=29.92I", 2, {{&MetSample::pressure_pa, 29.92 * 3386.388640341}}},
      {"negative temperature", "0R2,Ta=-12.5C", 2, {{&MetSample::air_temperature_c, -12.5}}},
      {"rain intensity in in/h", "0R3,Ri=0.5I", 3, {{&MetSample::rain_intensity_mm_h, 12.7}}},
  };
  for (const Case& c : cases) {
    CAPTURE(std::string(c.name));
    const WxtDecoded decoded = decode_wxt_line(c.line, 7);
    if (decoded.decode.rejection)
      MESSAGE(describe(*decoded.decode.rejection));
    REQUIRE_FALSE(decoded.decode.rejection);
    CHECK(decoded.message == c.message);
    CHECK(decoded.decode.invalid_values == c.invalid);
    CHECK(decoded.unused_parameters == c.unused);
    if (c.values.empty()) {
      CHECK_FALSE(decoded.sample);
      continue;
    }
    REQUIRE(decoded.sample);
    CHECK(decoded.sample->monotonic_ns == 7);
    CHECK(decoded.sample->source == SensorSource::wxt);
    for (const Expected& e : c.values) {
      REQUIRE((decoded.sample.value().*e.field).has_value());
      CHECK(*(decoded.sample.value().*e.field) == doctest::Approx(e.value));
    }
  }
}

TEST_CASE("WXT wind directions are relative to the station's north mark") {
  const WxtDecoded decoded = decode_wxt_line("0R1,Dm=027D,Sm=0.1M", 0);
  CHECK(decoded.sample->wind_reference == WindReference::instrument_north_mark);
}

TEST_CASE("WXT CRC: the manual's examples verify and a changed byte fails") {
  CHECK(wxt_crc_characters(wxt_crc16("0r1,Sn=0.1M,Sm=0.1M,Sx=0.1M")) == "GOG");
  CHECK(wxt_crc_characters(wxt_crc16("0r2,Ta=22.7C,Ua=55.5P,Pa=1004.7H")) == "@Fn");
  // Query commands: "0r0Kld" is the composite query with its CRC.
  CHECK(wxt_crc_characters(wxt_crc16("0r0")) == "Kld");
  // The WXT530 guide's full-wind example "0r1,Dn=236D,...,Sx=2.2MLFj" does not verify with the
  // algorithm that verifies every other example (its CRC would be J\Y): an example edited
  // after it was captured, so it is rejected like any corrupted line.
  CHECK(wxt_crc_characters(wxt_crc16("0r1,Dn=236D,Dm=283D,Dx=031D,Sn=0.0M,Sm=1.0M,Sx=2.2M")) ==
        "J\\Y");
  const WxtDecoded corrupted = decode_wxt_line("0r2,Ta=22.8C,Ua=55.5P,Pa=1004.7H@Fn", 0);
  REQUIRE(corrupted.decode.rejection);
  CHECK(corrupted.decode.rejection->reason == RejectReason::bad_checksum);
}

TEST_CASE("WXT rejections and ignored lines") {
  struct Reject {
    const char* line;
    RejectReason reason;
    int field;
  };
  const std::vector<Reject> rejects = {
      {"0R2,Ta=23.0K", RejectReason::bad_field, 1},  // no such temperature unit
      {"0R1,Sm=1.2M,Dm=027X", RejectReason::bad_field, 2},
      {"0R2,Ta=23.0C,Ua=30.0P,Pa=10", RejectReason::truncated, 3},  // cut-off last field
      {"0R0,Dx=005D,Sx=2.", RejectReason::truncated, 2},
      {"0R2,Ta=23.0,Ua=30.0P", RejectReason::bad_field, 1},  // unit missing mid-message
      {"0R2,Ta=abcC", RejectReason::bad_field, 1},
      {"0R2,,Ta=23.0C", RejectReason::bad_field, 1},
      {"0R2,Temp=23.0C", RejectReason::bad_field, 1},
      {"0R7,Ta=23.0C", RejectReason::bad_framing, 0},
      {"0R12,Ta=23.0C", RejectReason::bad_framing, 0},
      {"$WIXDR,C,23.3,C,0*50", RejectReason::bad_framing, 0},  // NMEA on the ASCII port
      {"0r2,Ta=22.7C", RejectReason::bad_checksum, 0},         // 'r' promises a CRC
      {"0", RejectReason::bad_framing, 0},
      {"0R2,Ta=23.0CC", RejectReason::bad_field, 1},
      {"0R2,Ta=", RejectReason::truncated, 1},
      {"0R2,Ta=23.0C,T", RejectReason::truncated, 2},
  };
  for (const Reject& r : rejects) {
    CAPTURE(std::string(r.line));
    const WxtDecoded decoded = decode_wxt_line(r.line, 0);
    REQUIRE(decoded.decode.rejection);
    CHECK(decoded.decode.rejection->reason == r.reason);
    CHECK(decoded.decode.rejection->field == r.field);
  }
  CHECK(decode_wxt_line("0TX,Start-up", 0).ignored);
  CHECK(decode_wxt_line("0XU,A=0,M=A,T=0,C=2,I=0,B=19200,D=8,P=N,S=1,L=25,N=WXT520,V=1.00", 0)
            .ignored);
  CHECK(decode_wxt_line("0R0", 0).message == 0);  // composite with every parameter deselected

  const WxtParserOptions strict{.max_line_bytes = 512,
                                .address = '1',
                                .require_crc = true,
                                .solar_radiation_scale_w_m2 = std::nullopt};
  CHECK(decode_wxt_line("0r1,Sn=0.1M,Sm=0.1M,Sx=0.1MGOG", 0, strict).decode.rejection->reason ==
        RejectReason::bad_framing);  // other address
  CHECK(decode_wxt_line("1R1,Sm=0.1M", 0, strict).decode.rejection->reason ==
        RejectReason::missing_checksum);
}

TEST_CASE("WXT pyranometer channel: Sr becomes irradiance only when scaled") {
  WxtParserOptions options;
  options.solar_radiation_scale_w_m2 = 1.0;
  const WxtDecoded scaled = decode_wxt_line("0R4,Sr=512.250000V", 0, options);
  REQUIRE(scaled.sample);
  CHECK(*scaled.sample->global_horizontal_irradiance_w_m2 == doctest::Approx(512.25));
  const WxtDecoded unscaled = decode_wxt_line("0R4,Sr=512.250000V", 0);
  CHECK_FALSE(unscaled.sample);
  CHECK(unscaled.unused_parameters == 1);
}

TEST_CASE("WXT parser counts a stream line by line") {
  std::vector<MetSample> samples;
  WxtParser parser([&](const MetSample& m) { samples.push_back(m); });
  const std::vector<std::string> stream = {"0R1,Dm=027D,Sm=0.1M",
                                           "0R2,Ta=74.6F,Ua=14.7P,Pa=1012.9H",
                                           "",
                                           "0TX,Start-up",
                                           "0R2,Ta=23.0C,Ua=30.",
                                           "0r2,Ta=22.7C,Ua=55.5P,Pa=1004.7H@Fx",
                                           "0R1,Dm=#D,Sm=#M",
                                           std::string(600, 'x')};
  std::int64_t t = 0;
  for (const std::string& line : stream)
    parser.feed_line(line, t += 1'000'000'000);
  const ParseCounters& c = parser.counters();
  CHECK(c.lines == 8);
  CHECK(c.blank_lines == 1);
  CHECK(c.decoded == 3);
  CHECK(c.ignored == 1);
  CHECK(c.ignored_by_type.at("TX") == 1);
  CHECK(c.rejected_for(RejectReason::truncated) == 1);
  CHECK(c.rejected_for(RejectReason::bad_checksum) == 1);
  CHECK(c.rejected_for(RejectReason::too_long) == 1);
  CHECK(c.invalid_values == 2);
  CHECK(samples.size() == 2);  // the all-invalid wind message holds no value
}

TEST_CASE("WXT CRC characters may be DEL (0x7F), DEL elsewhere is rejected") {
  using namespace rv::firmware::sensors;
  // Search a message body whose CRC encodes with a DEL, as about 1 in 22 do.
  std::string body;
  std::string crc;
  for (int tenths = 0; tenths < 2000 && crc.find('\x7f') == std::string::npos; ++tenths) {
    body = "0r2,Ta=" + std::to_string(tenths / 10) + "." + std::to_string(tenths % 10) + "C";
    crc = wxt_crc_characters(wxt_crc16(body));
  }
  REQUIRE(crc.find('\x7f') != std::string::npos);
  const WxtDecoded ok = decode_wxt_line(body + crc + "\r\n", 0, WxtParserOptions{});
  CHECK_FALSE(ok.decode.rejection.has_value());
  CHECK(ok.sample.has_value());
  std::string bad = body + crc;
  bad[3] = '\x7f';
  CHECK(decode_wxt_line(bad, 0, WxtParserOptions{}).decode.rejection.has_value());
}
