// gpsd JSON reports (examples shaped after gpsd_json(5)): TPV, SKY, GST, PPS, TOFF, ignored
// classes and malformed lines.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "rv/firmware/sensors/gpsd_json.hpp"

using namespace rv::firmware::sensors;

namespace {

struct Collector {
  std::vector<GnssFix> fixes;
  std::vector<PpsSample> pps;
  GpsdJsonParser parser{GpsdJsonSinks{.on_fix = [this](const GnssFix& f) { fixes.push_back(f); },
                                      .on_pps = [this](const PpsSample& p) { pps.push_back(p); }}};
};

}  // namespace

TEST_CASE("gpsd TPV with SKY and GST attached") {
  Collector c;
  CHECK(c.parser.feed_line(
            R"({"class":"VERSION","release":"3.22","rev":"3.22","proto_major":3,"proto_minor":14})",
            0) == LineOutcome::ignored);
  CHECK(
      c.parser.feed_line(
          R"({"class":"SKY","device":"/dev/ttyACM0","hdop":1.24,"pdop":1.99,"vdop":1.61,"satellites":[)"
          R"({"PRN":23,"el":6,"az":84,"ss":0,"used":false},{"PRN":8,"el":66,"az":189,"ss":44,"used":true},)"
          R"({"PRN":29,"el":13,"az":273,"ss":0,"used":true}]})",
          1000) == LineOutcome::decoded);
  CHECK(
      c.parser.feed_line(
          R"({"class":"GST","device":"/dev/ttyACM0","time":"2019-09-10T14:58:16.000Z","rms":2.1,"major":3.0,"minor":1.5,"orient":45.0,"lat":1.6,"lon":1.2,"alt":2.5})",
          1500) == LineOutcome::decoded);
  CHECK(
      c.parser.feed_line(
          R"({"class":"TPV","device":"/dev/ttyACM0","mode":3,"status":2,"time":"2019-09-10T14:58:16.000Z",)"
          R"("ept":0.005,"lat":46.498293369,"lon":7.567411672,"altHAE":1397.9,"altMSL":1343.127,"geoidSep":54.773,)"
          R"("eph":36.0,"epx":15.319,"epy":17.054,"epv":32.321,"track":10.3788,"speed":0.091,"climb":-0.085})",
          2000) == LineOutcome::decoded);
  REQUIRE(c.fixes.size() == 1);
  const GnssFix& f = c.fixes[0];
  CHECK(f.source == SensorSource::gpsd);
  CHECK(f.monotonic_ns == 2000);
  CHECK(*f.utc_unix_ms == 1'568'127'496'000);  // 2019-09-10T14:58:16Z
  CHECK(*f.utc_time_of_day_ms == (14 * 3600 + 58 * 60 + 16) * 1000);
  CHECK(f.mode == FixMode::fix_3d);
  CHECK(f.quality == FixQuality::dgps);
  CHECK(*f.latitude_deg == doctest::Approx(46.498293369));
  CHECK(*f.longitude_deg == doctest::Approx(7.567411672));
  CHECK(*f.ellipsoidal_height_m == doctest::Approx(1397.9));
  CHECK(*f.altitude_msl_m == doctest::Approx(1343.127));
  CHECK(*f.geoid_separation_m == doctest::Approx(54.773));
  CHECK(*f.gpsd_eph_m == doctest::Approx(36.0));
  CHECK(*f.gpsd_epx_m == doctest::Approx(15.319));
  CHECK(*f.gpsd_epv_m == doctest::Approx(32.321));
  CHECK(*f.speed_m_s == doctest::Approx(0.091));
  CHECK(*f.course_deg == doctest::Approx(10.3788));
  CHECK(*f.satellites_in_view == 3);
  CHECK(*f.satellites_used == 2);
  CHECK(*f.hdop == doctest::Approx(1.24));
  CHECK(*f.range_rms_m == doctest::Approx(2.1));
  CHECK(*f.altitude_sigma_m == doctest::Approx(2.5));
  CHECK(c.parser.counters().ignored_by_type.at("VERSION") == 1);
}

TEST_CASE("gpsd TPV: older alt member, 2D fix, no fix, stale SKY") {
  Collector c;
  c.parser.feed_line(R"({"class":"SKY","nSat":12,"uSat":7,"hdop":0.9})", 0);
  c.parser.feed_line(R"({"class":"TPV","mode":3,"lat":1.0,"lon":2.0,"alt":100.0})", 1'000'000'000);
  c.parser.feed_line(R"({"class":"TPV","mode":2,"lat":1.0,"lon":2.0,"alt":100.0})", 2'000'000'000);
  c.parser.feed_line(
      R"({"class":"TPV","mode":1,"lat":1.0,"lon":2.0,"time":"2019-09-10T14:58:16.5Z"})",
      9'000'000'000);
  REQUIRE(c.fixes.size() == 3);
  CHECK(*c.fixes[0].altitude_msl_m == doctest::Approx(100.0));
  CHECK(*c.fixes[0].satellites_in_view == 12);
  CHECK(*c.fixes[0].satellites_used == 7);
  CHECK(c.fixes[1].has_position());
  CHECK_FALSE(c.fixes[1].altitude_msl_m);  // 2D: no altitude
  CHECK_FALSE(c.fixes[2].has_position());
  CHECK(c.fixes[2].quality == FixQuality::none);
  CHECK(*c.fixes[2].utc_unix_ms == 1'568'127'496'500);
  CHECK_FALSE(c.fixes[2].satellites_in_view);  // SKY older than 5 s
}

TEST_CASE(
    "gpsd: a TPV with a mode and neither time nor position makes no fix (no empty first row)") {
  Collector c;
  c.parser.feed_line(R"({"class":"TPV","device":"/dev/ttyUSB0","mode":3})", 1'000'000'000);
  CHECK(c.fixes.empty());
  CHECK(c.parser.counters().decoded == 1);
  CHECK(c.parser.counters().invalid_values == 1);
  c.parser.feed_line(
      R"({"class":"TPV","mode":3,"lat":1.0,"lon":2.0,"time":"2019-09-10T14:58:16.5Z"})",
      2'000'000'000);
  CHECK(c.fixes.size() == 1);
}

TEST_CASE("gpsd PPS and TOFF give the offset of the system clock") {
  Collector c;
  CHECK(
      c.parser.feed_line(
          R"({"class":"PPS","device":"/dev/pps0","real_sec":1568127496,"real_nsec":0,"clock_sec":1568127496,"clock_nsec":1250,"precision":-20,"shm":"NTP2"})",
          5) == LineOutcome::decoded);
  CHECK(
      c.parser.feed_line(
          R"({"class":"TOFF","device":"/dev/ttyACM0","real_sec":1568127497,"real_nsec":0,"clock_sec":1568127496,"clock_nsec":999000000})",
          6) == LineOutcome::decoded);
  REQUIRE(c.pps.size() == 2);
  CHECK(c.pps[0].kind == TimeOffsetKind::pps);
  CHECK(c.pps[0].offset_ns == -1250);
  CHECK(c.pps[0].precision_log2_s == -20);
  CHECK(c.pps[1].kind == TimeOffsetKind::toff);
  CHECK(c.pps[1].offset_ns == 1'000'000);
  CHECK(c.pps[1].real_unix_ns == 1'568'127'497'000'000'000);
}

TEST_CASE("gpsd malformed lines are rejected and counted, never thrown") {
  Collector c;
  const std::vector<std::pair<std::string, RejectReason>> bad = {
      {R"({"class":"TPV","mode":3,"lat":)", RejectReason::malformed_json},
      {"not json at all", RejectReason::malformed_json},
      {"[1,2,3]", RejectReason::malformed_json},
      {R"({"mode":3})", RejectReason::malformed_json},
      {R"({"class":3})", RejectReason::malformed_json},
      {R"({"class":"TPV","mode":"3"})", RejectReason::malformed_json},
      {R"({"class":"TPV","lat":"north"})", RejectReason::malformed_json},
      {R"({"class":"TPV","mode":3,"time":"yesterday"})", RejectReason::bad_field},
      {R"({"class":"PPS","real_sec":1.5,"real_nsec":0,"clock_sec":1,"clock_nsec":0})",
       RejectReason::bad_field},
      {R"({"class":"PPS","real_sec":1})", RejectReason::bad_field},
      {R"({"class":"SKY","hdop":[1]})", RejectReason::malformed_json},
      {std::string(20000, '{'), RejectReason::too_long},
      {std::string(10000, '['), RejectReason::malformed_json},
      {std::string("{\"class\":\"TPV\"\xff}"), RejectReason::malformed_json},
  };
  for (const auto& [line, reason] : bad) {
    CAPTURE(line.substr(0, 60));
    CHECK(c.parser.feed_line(line, 0) == LineOutcome::rejected);
    CHECK(c.parser.last_rejection()->reason == reason);
  }
  CHECK(c.parser.counters().rejected_total() == bad.size());
  CHECK(c.fixes.empty());
  CHECK(c.pps.empty());
}
