// NMEA framing, checksums, field decoders, UTC conversions and the line splitter.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "rv/firmware/sensors/nmea_fields.hpp"
#include "rv/firmware/sensors/nmea_sentence.hpp"
#include "rv/firmware/sensors/utc_time.hpp"

using namespace rv::firmware::sensors;

namespace {

std::optional<RejectReason> reason_of(std::string_view line, NmeaFramingOptions options = {}) {
  const NmeaFramingResult result = parse_nmea_sentence(line, options);
  if (const auto* rejection = std::get_if<Rejection>(&result))
    return rejection->reason;
  return std::nullopt;
}

// "$BODY*hh" with the right checksum, so that only the framing is wrong.
std::string framed(std::string_view body) {
  static constexpr char hex[] = "0123456789ABCDEF";
  const unsigned sum = nmea_checksum(body);
  return "$" + std::string(body) + "*" + hex[sum >> 4U] + hex[sum & 0xFU];
}

}  // namespace

TEST_CASE("NMEA framing splits talker, type and fields of a real GGA") {
  const auto result = parse_nmea_sentence(
      "$GPGGA,030719.000,3747.0873,S,17518.8938,E,1,08,1.1,59.9,M,23.7,M,,0000*7D\r\n");
  REQUIRE(std::holds_alternative<NmeaSentence>(result));
  const auto& s = std::get<NmeaSentence>(result);
  CHECK(s.talker == "GP");
  CHECK(s.type == "GGA");
  CHECK_FALSE(s.proprietary);
  CHECK(s.had_checksum);
  CHECK(s.field_count() == 14);
  CHECK(s.field(1) == "030719.000");
  CHECK(s.field(13).empty());
  CHECK(s.field(14) == "0000");
  CHECK(s.field(15).empty());  // past the end reads as empty
  CHECK(s.field(0).empty());
}

TEST_CASE("NMEA framing recognises proprietary sentences") {
  const auto result = parse_nmea_sentence("$PGRME,1.7,M,2.4,M,3.0,M*2D");
  REQUIRE(std::holds_alternative<NmeaSentence>(result));
  const auto& s = std::get<NmeaSentence>(result);
  CHECK(s.proprietary);
  CHECK(s.type == "PGRME");
  CHECK(s.talker.empty());
}

TEST_CASE("NMEA framing rejects each kind of bad line with its reason") {
  struct Case {
    const char* name;
    std::string line;
    std::optional<RejectReason> reason;
  };
  const std::vector<Case> cases = {
      {"valid", "$GPGSA,A,3,17,28,06,01,30,20,26,13,,,,,1.8,1.1,1.5*33", std::nullopt},
      {"lower-case hex checksum", "$PGRME,1.7,M,2.4,M,3.0,M*2d", std::nullopt},
      {"wrong checksum", "$GPGSA,A,3,17,28,06,01,30,20,26,13,,,,,1.8,1.1,1.5*34",
       RejectReason::bad_checksum},
      {"non-hex checksum", "$GPGSA,A,3,17,28,06,01,30,20,26,13,,,,,1.8,1.1,1.5*G3",
       RejectReason::bad_checksum},
      {"checksum with 3 digits", "$GPGSA,A,3,17,28,06,01,30,20,26,13,,,,,1.8,1.1,1.5*333",
       RejectReason::bad_checksum},
      {"checksum cut off", "$GPGSA,A,3,17,28,06,01,30,20,26,13,,,,,1.8,1.1,1.5*3",
       RejectReason::truncated},
      {"no checksum", "$GPGGA,012530.562,4131.7353,N,09336.8150,W,0,00,50.",
       RejectReason::missing_checksum},
      {"no dollar", "GPGSA,A,3*33", RejectReason::bad_framing},
      {"empty address", framed(",A"), RejectReason::bad_framing},
      {"short address", framed("GPGS,A"), RejectReason::bad_framing},
      {"long address", framed("GPGSAX,A"), RejectReason::bad_framing},
      {"lower-case address", framed("gpgga,1"), RejectReason::bad_framing},
      {"two sentences run together", framed("GPGSA,A,3$GPGGA,1"), RejectReason::bad_framing},
      {"star inside", framed("GPGSA,A*3,1"), RejectReason::bad_framing},
      {"no fields", framed("GPGSA"), std::nullopt},
      {"control byte", std::string("$GPGSA,A,\x01,3*33"), RejectReason::bad_framing},
      {"high byte", std::string("$GPGSA,A,\xff,3*33"), RejectReason::bad_framing},
      {"only a dollar", "$", RejectReason::missing_checksum},
      {"only a dollar and a checksum", "$*00", RejectReason::bad_framing},
  };
  for (const Case& c : cases) {
    CAPTURE(std::string(c.name));
    CHECK(reason_of(c.line) == c.reason);
  }
}

TEST_CASE("a line without checksum is accepted only when the rig allows it") {
  const std::string line = "$GPGSA,A,3,17,28,06,01,30,20,26,13,,,,,1.8,1.1,1.5";
  CHECK(reason_of(line) == RejectReason::missing_checksum);
  const auto result = parse_nmea_sentence(line, NmeaFramingOptions{.require_checksum = false});
  REQUIRE(std::holds_alternative<NmeaSentence>(result));
  CHECK_FALSE(std::get<NmeaSentence>(result).had_checksum);
}

TEST_CASE("lines over 82 characters are accepted, over the hard limit rejected") {
  // 97 characters: a Trimble high-precision GGA from nmea-fuzzy-cases.log.
  const std::string long_gga =
      "$GNGGA,133900.00,4134.50180323,N,09345.03586581,W,4,19,0.7,280.827,M,-31.442,M,6.0,0002*61";
  CHECK(long_gga.size() > 82);
  CHECK(reason_of(long_gga) == std::nullopt);
  CHECK(reason_of(std::string(1025, 'A')) == RejectReason::too_long);
  CHECK(reason_of(long_gga, NmeaFramingOptions{.require_checksum = true, .max_line_bytes = 50}) ==
        RejectReason::too_long);
}

TEST_CASE("nmea_checksum is the XOR of the bytes between $ and *") {
  CHECK(nmea_checksum("GPGSA,A,3,17,28,06,01,30,20,26,13,,,,,1.8,1.1,1.5") == 0x33);
  CHECK(nmea_checksum("") == 0);
}

TEST_CASE("NMEA field decoders") {
  std::optional<double> number;
  CHECK(parse_optional_number("-31.442", number));
  CHECK(*number == doctest::Approx(-31.442));
  CHECK(parse_optional_number("", number));
  CHECK_FALSE(number);
  CHECK(parse_optional_number(".5", number));
  CHECK(*number == 0.5);
  for (const char* bad : {"1e5", "inf", "nan", "1,2", " 1", "-", ".", "1-2", "0x10"}) {
    CAPTURE(std::string(bad));
    CHECK_FALSE(parse_optional_number(bad, number));
  }

  std::optional<std::int32_t> time_ms;
  CHECK(parse_time_of_day_ms("030719.000", time_ms));
  CHECK(*time_ms == (3 * 3600 + 7 * 60 + 19) * 1000);
  CHECK(parse_time_of_day_ms("132820.60", time_ms));  // centiseconds, no float rounding
  CHECK(*time_ms == (13 * 3600 + 28 * 60 + 20) * 1000 + 600);
  CHECK(parse_time_of_day_ms("093802", time_ms));
  CHECK(*time_ms == (9 * 3600 + 38 * 60 + 2) * 1000);
  CHECK(parse_time_of_day_ms("235960.5", time_ms));  // leap second
  for (const char* bad : {"246000", "126000", "12000", "120000x", "12:00:00", "120000.a"}) {
    CAPTURE(std::string(bad));
    CHECK_FALSE(parse_time_of_day_ms(bad, time_ms));
  }

  std::optional<double> degrees;
  CHECK(parse_coordinate("3747.0873", "S", true, degrees));
  CHECK(*degrees == doctest::Approx(-(37.0 + 47.0873 / 60.0)).epsilon(1e-12));
  CHECK(parse_coordinate("17518.8938", "E", false, degrees));
  CHECK(*degrees == doctest::Approx(175.0 + 18.8938 / 60.0).epsilon(1e-12));
  CHECK(parse_coordinate("00632.2911", "E", false, degrees));
  CHECK(*degrees == doctest::Approx(6.0 + 32.2911 / 60.0).epsilon(1e-12));
  CHECK(parse_coordinate("", "", true, degrees));
  CHECK_FALSE(degrees);
  CHECK_FALSE(parse_coordinate("3747.0873", "", true, degrees));
  CHECK_FALSE(parse_coordinate("3747.0873", "E", true, degrees));  // wrong hemisphere letter
  CHECK_FALSE(parse_coordinate("3767.0", "N", true, degrees));     // 67 minutes
  CHECK_FALSE(parse_coordinate("9100.0", "N", true, degrees));     // 91 degrees
  CHECK_FALSE(parse_coordinate("18100.0", "W", false, degrees));
  CHECK_FALSE(parse_coordinate("47.0", "N", true, degrees));  // no degree digits

  std::optional<CivilDate> date;
  CHECK(parse_ddmmyy("311214", date));
  CHECK((date->year == 2014 && date->month == 12 && date->day == 31));
  CHECK(parse_ddmmyy("160399", date));
  CHECK(date->year == 1999);
  CHECK_FALSE(parse_ddmmyy("310215", date));  // 31 February
  CHECK_FALSE(parse_ddmmyy("29021", date));
}

TEST_CASE("UTC conversions agree with known epochs") {
  CHECK(days_from_civil(CivilDate{.year = 1970, .month = 1, .day = 1}) == 0);
  CHECK(days_from_civil(CivilDate{.year = 2000, .month = 3, .day = 1}) == 11017);
  // 2014-12-31T03:07:19Z = 1419995239 s (date -u -d @1419995239).
  CHECK(unix_ms_from_utc(CivilDate{.year = 2014, .month = 12, .day = 31},
                         (3 * 3600 + 7 * 60 + 19) * 1000) == 1'419'995'239'000);
  const CivilDate back =
      civil_from_days(days_from_civil(CivilDate{.year = 2024, .month = 2, .day = 29}));
  CHECK((back.year == 2024 && back.month == 2 && back.day == 29));
  CHECK(parse_iso8601_utc_ms("2014-12-31T03:07:19.250Z") == 1'419'995'239'250);
  CHECK(parse_iso8601_utc_ms("2014-12-31T03:07:19Z") == 1'419'995'239'000);
  CHECK_FALSE(parse_iso8601_utc_ms("2014-12-31 03:07:19Z"));
  CHECK_FALSE(parse_iso8601_utc_ms("2014-02-30T03:07:19Z"));
  CHECK_FALSE(parse_iso8601_utc_ms("2014-12-31T03:07:19.2x5Z"));
  CHECK(format_iso8601_utc_ms(1'419'995'239'250) == "2014-12-31T03:07:19.250Z");
}
