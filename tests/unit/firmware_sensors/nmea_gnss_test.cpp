// GNSS sentence decoders (table-driven) and the epoch-merging rule of NmeaGnssAccumulator.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "rv/firmware/sensors/nmea_gnss.hpp"
#include "rv/firmware/sensors/nmea_reader.hpp"
#include "rv/firmware/sensors/unit_conversions.hpp"

using namespace rv::firmware::sensors;

namespace {

std::string with_checksum(std::string_view body) {
  static constexpr char hex[] = "0123456789ABCDEF";
  const unsigned sum = nmea_checksum(body);
  return "$" + std::string(body) + "*" + hex[sum >> 4U] + hex[sum & 0xFU];
}

NmeaSentence frame(const std::string& line) {
  auto result = parse_nmea_sentence(line);
  REQUIRE(std::holds_alternative<NmeaSentence>(result));
  return std::get<NmeaSentence>(result);
}

struct Collector {
  std::vector<GnssFix> fixes;
  std::vector<MetSample> met;
  NmeaReader reader{NmeaReaderSinks{.on_fix = [this](const GnssFix& f) { fixes.push_back(f); },
                                    .on_met = [this](const MetSample& m) { met.push_back(m); }}};
  LineOutcome feed(std::string_view body, std::int64_t monotonic_ns) {
    return reader.feed_line(with_checksum(body), monotonic_ns);
  }
};

}  // namespace

TEST_CASE("GGA decoding: fields, quality meanings, bad fields") {
  // High-precision RTK GGA (nmea-fuzzy-cases.log): 8 decimals of minutes, quality 4.
  const std::string line =
      "$GNGGA,133900.00,4134.50180323,N,09345.03586581,W,4,19,0.7,280.827,M,-31.442,M,6.0,0002*61";
  const NmeaSentence sentence = frame(line);
  const auto decoded = decode_gga(sentence);
  REQUIRE(std::holds_alternative<GgaSentence>(decoded));
  const auto& gga = std::get<GgaSentence>(decoded);
  CHECK(*gga.time_of_day_ms == (13 * 3600 + 39 * 60) * 1000);
  CHECK(*gga.latitude_deg == doctest::Approx(41.0 + 34.50180323 / 60.0).epsilon(1e-13));
  CHECK(*gga.longitude_deg == doctest::Approx(-(93.0 + 45.03586581 / 60.0)).epsilon(1e-13));
  CHECK(gga.quality == FixQuality::rtk);
  CHECK(*gga.satellites_used == 19);
  CHECK(*gga.hdop == doctest::Approx(0.7));
  CHECK(*gga.altitude_msl_m == doctest::Approx(280.827));
  CHECK(*gga.geoid_separation_m == doctest::Approx(-31.442));
  CHECK(*gga.dgps_age_s == doctest::Approx(6.0));

  struct Case {
    const char* body;
    RejectReason reason;
    int field;
  };
  const std::vector<Case> bad = {
      {"GPGGA,030719.000,3747.0873,S,17518.8938,E,9,08,1.1,59.9,M,23.7,M,,",
       RejectReason::bad_field, 6},
      {"GPGGA,030719.000,3747.0873,X,17518.8938,E,1,08,1.1,59.9,M,23.7,M,,",
       RejectReason::bad_field, 2},
      {"GPGGA,030719.000,3747.0873,S,17518.8938,E,1,08,1.1,59.9,F,23.7,M,,",
       RejectReason::bad_field, 10},
      {"GPGGA,030779.000,3747.0873,S,17518.8938,E,1,08,1.1,59.9,M,23.7,M,,",
       RejectReason::bad_field, 1},
      {"GPGGA,030719.000,3747.0873,S,17518.8938,E,1,08,1.1,5x.9,M,23.7,M,,",
       RejectReason::bad_field, 9},
      {"GPGGA,030719.000,3747.0873,S,17518.8938,E,1,08", RejectReason::truncated, 7},
  };
  for (const Case& c : bad) {
    CAPTURE(std::string(c.body));
    const auto result = decode_gga(frame(with_checksum(c.body)));
    REQUIRE(std::holds_alternative<Rejection>(result));
    CHECK(std::get<Rejection>(result).reason == c.reason);
    CHECK(std::get<Rejection>(result).field == c.field);
  }
}

TEST_CASE("RMC decoding: status, mode indicator, knots to m/s, date") {
  const auto rmc = std::get<RmcSentence>(
      decode_rmc(frame("$GPRMC,030719.000,A,3747.0873,S,17518.8938,E,0.69,181.39,311214,,,A*7D")));
  CHECK(rmc.valid);
  CHECK(rmc.quality == FixQuality::gps);
  CHECK(*rmc.speed_m_s == doctest::Approx(0.69 * 1852.0 / 3600.0));
  CHECK(*rmc.course_deg == doctest::Approx(181.39));
  CHECK((rmc.date->year == 2014 && rmc.date->month == 12 && rmc.date->day == 31));

  const auto differential = std::get<RmcSentence>(decode_rmc(frame(
      "$GPRMC,132820.60,A,4134.49821229,N,09345.03351845,W,3.252,92.308,180320,11.5985,E,D*1A")));
  CHECK(differential.quality == FixQuality::dgps);

  const auto invalid = std::get<RmcSentence>(
      decode_rmc(frame("$GPRMC,012519.563,V,4131.7353,N,09336.8150,W,0.00,,050405,,*14")));
  CHECK_FALSE(invalid.valid);
  CHECK(invalid.quality == FixQuality::none);

  const auto not_valid_mode = std::get<RmcSentence>(decode_rmc(
      frame(with_checksum("GPRMC,030719.000,A,3747.0873,S,17518.8938,E,0.69,181.39,311214,,,N"))));
  CHECK_FALSE(not_valid_mode.valid);

  CHECK(std::holds_alternative<Rejection>(decode_rmc(
      frame(with_checksum("GPRMC,030719.000,X,3747.0873,S,17518.8938,E,0.69,181.39,311214")))));
  CHECK(std::holds_alternative<Rejection>(decode_rmc(
      frame(with_checksum("GPRMC,030719.000,A,3747.0873,S,17518.8938,E,0.69,181.39,311214,,,Q")))));
}

TEST_CASE("GSA, GSV, ZDA and GST decoding") {
  const auto gsa = std::get<GsaSentence>(
      decode_gsa(frame("$GPGSA,A,3,17,28,06,01,30,20,26,13,,,,,1.8,1.1,1.5*33")));
  CHECK(gsa.mode == FixMode::fix_3d);
  CHECK(gsa.satellites_used == 8);
  CHECK(*gsa.pdop == doctest::Approx(1.8));
  CHECK(*gsa.hdop == doctest::Approx(1.1));
  CHECK(*gsa.vdop == doctest::Approx(1.5));
  const auto no_fix =
      std::get<GsaSentence>(decode_gsa(frame("$GPGSA,A,1,,,,,,,,,,,,,50.0,50.0,50.0*05")));
  CHECK(no_fix.mode == FixMode::no_fix);
  CHECK(no_fix.satellites_used == 0);

  const auto gsv = std::get<GsvSentence>(
      decode_gsv(frame("$GPGSV,3,3,12,11,12,132,04,08,38,008,,02,35,348,,03,14,091,*73")));
  CHECK(gsv.message_count == 3);
  CHECK(gsv.message_number == 3);
  CHECK(gsv.satellites_in_view == 12);
  CHECK(std::holds_alternative<Rejection>(decode_gsv(frame(with_checksum("GPGSV,3,4,12")))));

  const auto zda = std::get<ZdaSentence>(decode_zda(frame("$INZDA,194104,16,09,2006,-05,00*73")));
  CHECK(*zda.time_of_day_ms == (19 * 3600 + 41 * 60 + 4) * 1000);
  CHECK((zda.date->year == 2006 && zda.date->month == 9 && zda.date->day == 16));
  CHECK(std::holds_alternative<Rejection>(
      decode_zda(frame(with_checksum("GPZDA,194104,31,09,2006,00,00")))));

  // GST as documented in NMEA 0183 v4.11 (values of a u-blox receiver).
  const auto gst =
      std::get<GstSentence>(decode_gst(frame(with_checksum("GPGST,082356.00,1.8,,,,1.7,1.3,2.2"))));
  CHECK(*gst.range_rms_m == doctest::Approx(1.8));
  CHECK_FALSE(gst.major_m);
  CHECK(*gst.latitude_sigma_m == doctest::Approx(1.7));
  CHECK(*gst.longitude_sigma_m == doctest::Approx(1.3));
  CHECK(*gst.altitude_sigma_m == doctest::Approx(2.2));
}

TEST_CASE("epoch rule: sentences of one time merge, a new time emits the previous epoch") {
  Collector c;
  c.feed("GPGGA,120000.00,5129.0623,N,00632.2911,E,1,07,1.2,29.7,M,47.4,M,,", 1000);
  c.feed("GPGSA,A,3,20,17,23,14,01,02,03,,,,,,1.62,1.31,0.95", 1100);
  c.feed("GPGSV,2,1,08,32,86,204,,24,84,113,,11,73,162,,20,54,245,16", 1200);
  c.feed("GPGSV,2,2,08,17,32,308,33,14,27,045,31,19,15,167,,23,14,188,25", 1300);
  c.feed("GLGSV,1,1,03,65,10,100,30,66,20,200,31,67,30,300,32", 1350);
  c.feed("GPGST,120000.00,2.1,3.0,1.5,45.0,1.6,1.2,2.5", 1400);
  c.feed("GPRMC,120000.00,A,5129.0623,N,00632.2911,E,10.0,30.68,010125,,,A", 1500);
  CHECK(c.fixes.empty());  // nothing learned yet: wait for the time to change
  c.feed("GPGGA,120001.00,5129.0624,N,00632.2912,E,1,07,1.2,29.8,M,47.4,M,,", 2000);
  REQUIRE(c.fixes.size() == 1);
  const GnssFix& fix = c.fixes[0];
  CHECK(fix.monotonic_ns == 1000);
  CHECK(fix.talker == "GP");
  CHECK(*fix.utc_unix_ms == 1'735'732'800'000);  // 2025-01-01T12:00:00Z
  CHECK(*fix.utc_time_of_day_ms == 12 * 3'600'000);
  CHECK(*fix.latitude_deg == doctest::Approx(51.0 + 29.0623 / 60.0));
  CHECK(*fix.ellipsoidal_height_m == doctest::Approx(29.7 + 47.4));
  CHECK(fix.quality == FixQuality::gps);
  CHECK(fix.mode == FixMode::fix_3d);
  CHECK(*fix.satellites_used == 7);
  CHECK(*fix.satellites_in_view == 8 + 3);   // GP + GL
  CHECK(*fix.hdop == doctest::Approx(1.2));  // GGA's HDOP
  CHECK(*fix.pdop == doctest::Approx(1.62));
  CHECK(*fix.vdop == doctest::Approx(0.95));
  CHECK(*fix.speed_m_s == doctest::Approx(10.0 * units::knot_m_s));
  CHECK(*fix.range_rms_m == doctest::Approx(2.1));
  CHECK(*fix.error_ellipse_major_m == doctest::Approx(3.0));
  CHECK(*fix.error_ellipse_orientation_deg == doctest::Approx(45.0));
  CHECK(*fix.altitude_sigma_m == doctest::Approx(2.5));

  // The cycle {GGA, GST, RMC} was learned: the next epoch is emitted as soon as it is complete.
  c.feed("GPGST,120001.00,2.1,3.0,1.5,45.0,1.6,1.2,2.5", 2400);
  CHECK(c.fixes.size() == 1);
  c.feed("GPRMC,120001.00,A,5129.0624,N,00632.2912,E,10.0,30.68,010125,,,A", 2500);
  REQUIRE(c.fixes.size() == 2);
  CHECK(*c.fixes[1].utc_unix_ms == 1'735'732'801'000);
  // A sentence for the epoch already emitted is late: counted, not a new fix.
  c.feed("GPZDA,120001.00,01,01,2025,00,00", 2600);
  CHECK(c.reader.gnss().late_sentences() == 1);
  CHECK(c.fixes.size() == 2);
  c.reader.flush();
  CHECK(c.fixes.size() == 2);  // nothing open
  CHECK(c.reader.counters().decoded == 11);
}

TEST_CASE("epoch rule: GGA-only epochs get the date remembered from RMC, across midnight") {
  Collector c;
  c.feed("GPRMC,235959.00,A,5129.0623,N,00632.2911,E,0.0,0.0,311224,,,A", 0);
  c.feed("GPGGA,000000.00,5129.0623,N,00632.2911,E,1,07,1.2,29.7,M,47.4,M,,", 1'000'000'000);
  c.feed("GPGGA,000001.00,5129.0623,N,00632.2911,E,1,07,1.2,29.7,M,47.4,M,,", 2'000'000'000);
  c.reader.flush();
  REQUIRE(c.fixes.size() == 3);
  CHECK(*c.fixes[0].utc_unix_ms == 1'735'689'599'000);  // 2024-12-31T23:59:59Z
  CHECK(*c.fixes[1].utc_unix_ms == 1'735'689'600'000);  // 2025-01-01T00:00:00Z
  CHECK(*c.fixes[2].utc_unix_ms == 1'735'689'601'000);
}

TEST_CASE("no-fix epochs keep the time but drop stale positions") {
  Collector c;
  c.feed("GPGGA,012519.563,4131.7353,N,09336.8150,W,0,00,50.0,280.2,M,-31.6,M,0.0,0000", 0);
  c.feed("GPRMC,012519.563,V,4131.7353,N,09336.8150,W,0.00,,050405,,", 1);
  c.reader.flush();
  REQUIRE(c.fixes.size() == 1);
  CHECK_FALSE(c.fixes[0].has_position());
  CHECK_FALSE(c.fixes[0].altitude_msl_m);
  CHECK(c.fixes[0].quality == FixQuality::none);
  CHECK(c.fixes[0].utc_unix_ms.has_value());
  CHECK(c.reader.counters().invalid_values == 2);
}

TEST_CASE("a rejected sentence leaves the epoch untouched and is counted") {
  Collector c;
  c.feed("GPGGA,120000.00,5129.0623,N,00632.2911,E,1,07,1.2,29.7,M,47.4,M,,", 0);
  CHECK(c.feed("GPGGA,120001.00,5129.0623,Q,00632.2911,E,1,07,1.2,29.7,M,47.4,M,,", 1) ==
        LineOutcome::rejected);
  CHECK(c.fixes.empty());
  CHECK(c.reader.counters().rejected_for(RejectReason::bad_field) == 1);
  REQUIRE(c.reader.last_rejection());
  CHECK(describe(*c.reader.last_rejection()) ==
        "bad field (field 2): GGA field 2: expected ddmm.mmmm and N/S, got '5129.0623'");
}
