// Replays of the real receiver logs in ../shared/data/gnss (from gpsd's regression suite;
// BSD-2-Clause, COPYING.gpsd in that folder) through the line splitter and the NMEA reader,
// as the serial transport delivers them. Expected values were read by hand from the logs and
// are stated next to each check; the per-type counts come from the logs' sentence lists.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "rv/firmware/sensors/nmea_reader.hpp"
#include "rv/firmware/sensors/unit_conversions.hpp"
#include "sensor_test_support.hpp"

using namespace rv::firmware::sensors;
using rv::firmware::sensors::test::line_interval_ns;
using rv::firmware::sensors::test::replay;

namespace {

struct Replayed {
  std::vector<GnssFix> fixes;
  std::vector<MetSample> met;
  NmeaReader reader{NmeaReaderSinks{.on_fix = [this](const GnssFix& f) { fixes.push_back(f); },
                                    .on_met = [this](const MetSample& m) { met.push_back(m); }}};
};

// Replays into `out` (the reader keeps pointers to its vectors, so it is not returned).
void replay_log(const std::string& log, Replayed& out) {
  replay(log, [&](std::string_view line, std::int64_t t) { out.reader.feed_line(line, t); });
  out.reader.flush();
  const ParseCounters& c = out.reader.counters();
  CHECK(c.lines == c.blank_lines + c.decoded + c.ignored + c.rejected_total());
}

double degrees(int whole, double minutes) {
  return whole + minutes / 60.0;
}

}  // namespace

TEST_CASE("bu353s4.log (GlobalSat BU-353-S4, SiRF IV): the first fix, by hand") {
  RV_REQUIRE_GNSS_LOG(log, "bu353s4.log");
  Replayed r;
  replay_log(*log, r);
  // 25 epochs of GGA + GSA + RMC, GSV every 5th: 90 sentences, all decoded.
  CHECK(r.reader.counters().decoded == 90);
  CHECK(r.reader.counters().rejected_total() == 0);
  CHECK(r.reader.counters().ignored == 0);
  REQUIRE(r.fixes.size() == 25);
  // $GPGGA,030719.000,3747.0873,S,17518.8938,E,1,08,1.1,59.9,M,23.7,M,,0000*7D
  // $GPGSA,A,3,17,28,06,01,30,20,26,13,,,,,1.8,1.1,1.5*33
  // $GPRMC,030719.000,A,3747.0873,S,17518.8938,E,0.69,181.39,311214,,,A*7D
  const GnssFix& f = r.fixes.front();
  CHECK(f.monotonic_ns == line_interval_ns);  // the GGA, first line of the log
  CHECK(f.talker == "GP");
  CHECK(*f.utc_unix_ms == 1'419'995'239'000);  // 2014-12-31T03:07:19.000Z
  CHECK(*f.latitude_deg == doctest::Approx(-37.784788333333).epsilon(1e-12));
  CHECK(*f.longitude_deg == doctest::Approx(175.314896666667).epsilon(1e-12));
  CHECK(*f.altitude_msl_m == doctest::Approx(59.9));
  CHECK(*f.geoid_separation_m == doctest::Approx(23.7));
  CHECK(*f.ellipsoidal_height_m == doctest::Approx(83.6));
  CHECK(f.quality == FixQuality::gps);
  CHECK(f.mode == FixMode::fix_3d);
  CHECK(*f.satellites_used == 8);
  CHECK_FALSE(f.satellites_in_view);  // the first GSV comes two epochs later
  CHECK(*f.hdop == doctest::Approx(1.1));
  CHECK(*f.pdop == doctest::Approx(1.8));
  CHECK(*f.vdop == doctest::Approx(1.5));
  CHECK(*f.speed_m_s == doctest::Approx(0.69 * 1852.0 / 3600.0));
  CHECK(*f.course_deg == doctest::Approx(181.39));
  // Third epoch (030721) carries GSV: 12 satellites in view.
  CHECK(*r.fixes[2].satellites_in_view == 12);
  CHECK(*r.fixes[2].utc_unix_ms == 1'419'995'241'000);
  // Epochs are one second apart throughout.
  for (std::size_t i = 1; i < r.fixes.size(); ++i) {
    CHECK(*r.fixes[i].utc_unix_ms - *r.fixes[i - 1].utc_unix_ms == 1000);
  }
}

TEST_CASE("nmea-fuzzy-cases.log (Trimble RTK): every sentence parsed, times exact to the ms") {
  RV_REQUIRE_GNSS_LOG(log, "nmea-fuzzy-cases.log");
  Replayed r;
  replay_log(*log, r);
  const ParseCounters& c = r.reader.counters();
  CHECK(c.lines == 28);
  CHECK(c.decoded == 28);  // 14 GGA + 14 RMC
  for (std::size_t reason = 0; reason < reject_reason_count; ++reason) {
    CAPTURE(to_string(static_cast<RejectReason>(reason)));
    CHECK(c.rejected[reason] == 0);
  }
  CHECK(c.ignored == 0);
  REQUIRE(r.fixes.size() == 14);
  // The "fuzzy arithmetic" cases: centisecond times that binary floating point rounds wrongly.
  const int centiseconds[] = {13282060, 13282070, 13282150, 13282210, 13282330, 13282620, 13282720,
                              13282760, 13282780, 13282990, 13390000, 13390010, 13390070, 13390090};
  for (std::size_t i = 0; i < 14; ++i) {
    const int hhmmss = centiseconds[i] / 100;
    const int expected_ms =
        ((hhmmss / 10000) * 3600 + (hhmmss / 100 % 100) * 60 + hhmmss % 100) * 1000 +
        (centiseconds[i] % 100) * 10;
    CAPTURE(i);
    CHECK(*r.fixes[i].utc_time_of_day_ms == expected_ms);
    CHECK(*r.fixes[i].utc_unix_ms == 1'584'489'600'000 + expected_ms);  // 2020-03-18
  }
  // $GPGGA,132820.60,4134.49821229,N,09345.03351845,W,2,09,1.0,278.020,M,-31.442,M,7.6,0133*7E
  // $GPRMC,132820.60,A,4134.49821229,N,09345.03351845,W,3.252,92.308,180320,11.5985,E,D*1A
  const GnssFix& first = r.fixes.front();
  CHECK(*first.utc_unix_ms == 1'584'538'100'600);  // 2020-03-18T13:28:20.600Z
  CHECK(*first.latitude_deg == doctest::Approx(degrees(41, 34.49821229)).epsilon(1e-14));
  CHECK(*first.longitude_deg == doctest::Approx(-degrees(93, 45.03351845)).epsilon(1e-14));
  CHECK(first.quality == FixQuality::dgps);
  CHECK(*first.satellites_used == 9);
  CHECK(*first.ellipsoidal_height_m == doctest::Approx(278.020 - 31.442));
  CHECK(*first.dgps_age_s == doctest::Approx(7.6));
  CHECK(*first.speed_m_s == doctest::Approx(3.252 * units::knot_m_s));
  CHECK(first.talker == "GP");
  // $GNGGA,133900.00,4134.50180323,N,09345.03586581,W,4,19,0.7,280.827,M,-31.442,M,6.0,0002*61
  const GnssFix& rtk = r.fixes[10];
  CHECK(rtk.talker == "GN");
  CHECK(rtk.quality == FixQuality::rtk);
  CHECK(*rtk.satellites_used == 19);
  CHECK(*rtk.latitude_deg == doctest::Approx(degrees(41, 34.50180323)).epsilon(1e-14));
  CHECK(*rtk.altitude_msl_m == doctest::Approx(280.827));
}

TEST_CASE("bundg_zeus_9.log (B&G Zeus2 9 plotter): wind, air temperature, pressure, water") {
  RV_REQUIRE_GNSS_LOG(log, "bundg_zeus_9.log");
  Replayed r;
  replay_log(*log, r);
  const ParseCounters& c = r.reader.counters();
  CHECK(c.lines == 4999);
  CHECK(c.rejected_total() == 0);
  // GGA 138, GSA 144, GSV 436, RMC 146, ZDA 154 + XDR 148, MTW 149, MWD 150, MWV 300.
  CHECK(c.decoded == 1765);
  CHECK(c.ignored == 4999 - 1765);
  CHECK(c.ignored_by_type.at("HDG") == 1457);
  CHECK(c.ignored_by_type.at("GLC") == 146);
  // The plotter sends the air temperature ("C,,C,AIRTEMP"), barometer ("P,,B,BARO") and water
  // temperature ("$SDMTW,,C") fields in every XDR and MTW, but always empty: they are
  // extracted as absent and counted as invalid values (2 per XDR, 1 per MTW), never invented.
  CHECK(c.invalid_values == 148 * 2 + 149);
  CHECK(r.reader.ignored_transducers() == 148 * 3);  // HEEL, TRIM, RUDDER
  for (const MetSample& m : r.met) {
    CHECK_FALSE(m.air_temperature_c);
    CHECK_FALSE(m.pressure_pa);
    CHECK_FALSE(m.water_temperature_c);
  }
  // Wind: 150 MWD + 300 MWV (apparent and true).
  REQUIRE(r.met.size() == 450);
  // $WIMWD,328.2,T,326.8,M,11.2,N,5.8,M*61
  CHECK(*r.met[0].wind_direction_deg == doctest::Approx(328.2));
  CHECK(r.met[0].wind_reference == WindReference::true_north);
  CHECK(*r.met[0].wind_speed_m_s == doctest::Approx(5.8));
  // $WIMWV,57.5,R,13.0,N,A*26
  CHECK(*r.met[1].wind_direction_deg == doctest::Approx(57.5));
  CHECK(r.met[1].wind_reference == WindReference::relative_apparent);
  CHECK(*r.met[1].wind_speed_m_s == doctest::Approx(13.0 * units::knot_m_s));
  // $WIMWV,96.6,T,11.2,N,A*2E
  CHECK(*r.met[2].wind_direction_deg == doctest::Approx(96.6));
  CHECK(r.met[2].wind_reference == WindReference::relative_true);
  // GNSS: the first GGA ($GPGGA,094736,5251.0094,N,00518.8172,E,1,12,0.60,-4,M,46.8,M,,*4B)
  // has no date; the RMC/ZDA of 094737 give 2018-08-20.
  REQUIRE(r.fixes.size() >= 100);
  CHECK(*r.fixes[0].latitude_deg == doctest::Approx(degrees(52, 51.0094)));
  CHECK(*r.fixes[0].altitude_msl_m == doctest::Approx(-4.0));
  CHECK(*r.fixes[0].ellipsoidal_height_m == doctest::Approx(42.8));
  CHECK_FALSE(r.fixes[0].utc_unix_ms);
  CHECK(*r.fixes[1].utc_unix_ms == 1'534'758'457'000);  // 2018-08-20T09:47:37Z
  CHECK(*r.fixes[1].satellites_used == 12);
}

TEST_CASE("humminbird-M37.log: water temperature, IN talker, time going backwards") {
  RV_REQUIRE_GNSS_LOG(log, "humminbird-M37.log");
  Replayed r;
  replay_log(*log, r);
  const ParseCounters& c = r.reader.counters();
  CHECK(c.lines == 98);
  CHECK(c.decoded == 17 + 8 + 8 + 16);  // RMC, GGA, ZDA, MTW
  CHECK(c.ignored == 33 + 8 + 8);       // DPT, GLL, VTG
  CHECK(c.rejected_total() == 0);
  REQUIRE(r.met.size() == 16);
  CHECK(*r.met[0].water_temperature_c == doctest::Approx(17.9));  // $INMTW,17.9,C*1B
  for (const MetSample& m : r.met) {
    CHECK(*m.water_temperature_c >= 17.9);
    CHECK(*m.water_temperature_c <= 18.1);
  }
  // RMC (odd seconds) and GGA+ZDA (even seconds) epochs alternate: 17 + 8.
  REQUIRE(r.fixes.size() == 25);
  // $INRMC,194101,A,4426.1130,N,07140.5596,W,5.2,77.3,160906,15.8,W*60
  CHECK(r.fixes[0].talker == "IN");
  CHECK(*r.fixes[0].utc_unix_ms == 1'158'435'661'000);  // 2006-09-16T19:41:01Z
  CHECK(*r.fixes[0].latitude_deg == doctest::Approx(degrees(44, 26.1130)));
  CHECK(*r.fixes[0].longitude_deg == doctest::Approx(-degrees(71, 40.5596)));
  CHECK(*r.fixes[0].speed_m_s == doctest::Approx(5.2 * units::knot_m_s));
  CHECK(r.fixes[0].quality == FixQuality::gps);
  // The log notes "Time goes backward 194124 to 194111": both epochs are still emitted.
  int backwards = 0;
  for (std::size_t i = 1; i < r.fixes.size(); ++i) {
    if (*r.fixes[i].utc_unix_ms < *r.fixes[i - 1].utc_unix_ms)
      ++backwards;
  }
  CHECK(backwards == 1);
}

TEST_CASE("garmin17n.log, holux-gm-210.log, mtk-3329.log parse without unexpected rejects") {
  {
    RV_REQUIRE_GNSS_LOG(log, "garmin17n.log");
    Replayed r;
    replay_log(*log, r);
    CHECK(r.reader.counters().decoded == 8);   // RMC, GGA, GSA, GSV x 2
    CHECK(r.reader.counters().ignored == 14);  // GLL, VTG, PGRME, PGRMV, PGRMF, PGRMB, PGRMM x 2
    CHECK(r.reader.counters().ignored_by_type.at("PGRME") == 2);
    CHECK(r.reader.counters().rejected_total() == 0);
    REQUIRE(r.fixes.size() == 2);
    // $GPRMC,093802,A,5213.1439,N,02100.6511,E,000.0,226.0,160305,004.2,E,D*15
    // $GPGGA,093802,5213.1439,N,02100.6511,E,2,10,0.9,137.2,M,36.2,M,,*43
    CHECK(*r.fixes[0].utc_unix_ms == 1'110'965'882'000);  // 2005-03-16T09:38:02Z
    CHECK(r.fixes[0].quality == FixQuality::dgps);
    CHECK(*r.fixes[0].latitude_deg == doctest::Approx(degrees(52, 13.1439)));
    CHECK(*r.fixes[0].satellites_used == 10);
    CHECK(*r.fixes[0].ellipsoidal_height_m == doctest::Approx(137.2 + 36.2));
  }
  {
    RV_REQUIRE_GNSS_LOG(log, "holux-gm-210.log");
    Replayed r;
    replay_log(*log, r);
    const ParseCounters& c = r.reader.counters();
    CHECK(c.decoded == 11 + 11 + 6 + 11);  // GGA, GSA, GSV, RMC
    // "Note: partial last sentence": $GPGGA,012530.562,...,0,00,50. has lost its checksum.
    CHECK(c.rejected_for(RejectReason::missing_checksum) == 1);
    CHECK(c.rejected_total() == 1);
    REQUIRE(r.fixes.size() == 11);
    for (const GnssFix& f : r.fixes) {  // no fix yet: quality 0, RMC status V
      CHECK_FALSE(f.has_position());
      CHECK(f.quality == FixQuality::none);
      CHECK(f.mode == FixMode::no_fix);
      CHECK(*f.satellites_used == 0);
    }
    CHECK(*r.fixes[0].utc_unix_ms == 1'112'664'319'563);  // 2005-04-05T01:25:19.563Z
    CHECK(*r.fixes[1].satellites_in_view == 9);
  }
  {
    RV_REQUIRE_GNSS_LOG(log, "mtk-3329.log");
    Replayed r;
    replay_log(*log, r);
    CHECK(r.reader.counters().decoded == 4 + 4 + 13 + 5);  // GGA, GSA, GSV, RMC (CR LF lines)
    CHECK(r.reader.counters().ignored_by_type.at("PMTK001") == 1);
    CHECK(r.reader.counters().ignored_by_type.at("PMTK705") == 1);
    CHECK(r.reader.counters().rejected_total() == 0);
    REQUIRE(r.fixes.size() == 5);
    // $GPGGA,102128.000,5129.0623,N,00632.2910,E,1,4,1.31,29.7,M,47.4,M,,*6D + GSA mode 2.
    const GnssFix& f = r.fixes[1];
    CHECK(*f.utc_unix_ms == 1'298'283'688'000);  // 2011-02-21T10:21:28Z
    CHECK(f.mode == FixMode::fix_2d);
    CHECK(*f.satellites_used == 4);
    CHECK(*f.satellites_in_view == 10);
    CHECK(*f.pdop == doctest::Approx(1.62));
  }
}
