// The simulated receiver's epochs, parsed by the rig's own NMEA reader (rv_sensors): a fix
// within 5 m of the configured position, at the right UTC second, with quality, satellites,
// DOPs and GST statistics; every sentence decoded (checksums right); the formatting helpers.
#include <doctest/doctest.h>

#include <set>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/firmware/sensor_sim/nmea_format.hpp"
#include "rv/firmware/sensor_sim/nmea_receiver_sim.hpp"
#include "rv/firmware/sensor_sim/utc_clock.hpp"
#include "rv/firmware/sensors/nmea_reader.hpp"
#include "sim_test_support.hpp"

namespace sim = rv::firmware::sensor_sim;
namespace sensors = rv::firmware::sensors;

namespace {

const rv::firmware::SimulatedPosition kWarren{
    .latitude_deg = 42.5128, .longitude_deg = -83.0353, .height_m = 155.0};
const std::int64_t kT0 = sim::unix_ms_of_date(2024, 6, 21) + (14 * 3600 + 23 * 60 + 45) * 1000LL;

struct Parsed {
  std::vector<sensors::GnssFix> fixes;
  sensors::ParseCounters counters;
};

Parsed parse(const std::vector<std::vector<std::string>>& epochs) {
  Parsed parsed;
  sensors::NmeaReader reader(
      {.on_fix = [&parsed](const sensors::GnssFix& fix) { parsed.fixes.push_back(fix); }});
  std::int64_t t_ns = 0;
  for (const auto& epoch : epochs)
    for (const std::string& line : epoch)
      reader.feed_line(line, t_ns += 1000);
  reader.flush();
  parsed.counters = reader.counters();
  return parsed;
}

}  // namespace

TEST_CASE("an epoch parses into a fix within 5 m of the position, at its UTC second") {
  sim::NmeaReceiverSim receiver(kWarren);
  const std::vector<std::string> lines = receiver.epoch(kT0);
  // GGA, GSA, 3 x GSV, RMC, ZDA, GST.
  REQUIRE(lines.size() == 8);
  CHECK(lines[0].rfind("$GNGGA,142345.00,", 0) == 0);
  CHECK(lines[2].rfind("$GPGSV,3,1,12,", 0) == 0);
  CHECK(lines[4].rfind("$GPGSV,3,3,12,", 0) == 0);
  CHECK(lines[5].find(",210624,") != std::string::npos);  // RMC date ddmmyy
  CHECK(lines[6].rfind("$GNZDA,142345.00,21,06,2024,00,00*", 0) == 0);

  const Parsed parsed = parse({lines});
  const auto& fixes = parsed.fixes;
  REQUIRE(fixes.size() == 1);
  CHECK(parsed.counters.decoded == lines.size());
  CHECK(parsed.counters.rejected_total() == 0);
  const sensors::GnssFix& fix = fixes[0];
  CHECK(fix.talker == "GN");
  REQUIRE(fix.utc_unix_ms);
  CHECK(*fix.utc_unix_ms == kT0);
  REQUIRE(fix.has_position());
  CHECK(rv::test::distance_m(kWarren.latitude_deg, kWarren.longitude_deg, *fix.latitude_deg,
                             *fix.longitude_deg) < 5.0);
  REQUIRE(fix.ellipsoidal_height_m);
  CHECK(std::fabs(*fix.ellipsoidal_height_m - kWarren.height_m) < 5.0);
  CHECK(fix.geoid_separation_m == doctest::Approx(-34.0));
  CHECK(*fix.altitude_msl_m == doctest::Approx(*fix.ellipsoidal_height_m + 34.0).epsilon(1e-6));
  CHECK(fix.quality == sensors::FixQuality::gps);
  CHECK(fix.mode == sensors::FixMode::fix_3d);
  REQUIRE(fix.satellites_used);
  CHECK(*fix.satellites_used >= 8);
  CHECK(*fix.satellites_used <= 12);
  CHECK(*fix.satellites_used == receiver.last_epoch().satellites_used);
  CHECK(fix.satellites_in_view == 12);
  REQUIRE(fix.hdop);
  CHECK(*fix.hdop >= 0.7);
  CHECK(*fix.hdop <= 1.1);
  REQUIRE(fix.latitude_sigma_m);
  for (const auto& sigma : {fix.latitude_sigma_m, fix.longitude_sigma_m, fix.altitude_sigma_m}) {
    REQUIRE(sigma);
    CHECK(*sigma >= 0.8);
    CHECK(*sigma <= 3.0);
  }
  // The reported truth (with its jitter) is what was sent, to the format's resolution.
  CHECK(rv::test::distance_m(receiver.last_epoch().latitude_deg,
                             receiver.last_epoch().longitude_deg, *fix.latitude_deg,
                             *fix.longitude_deg) < 0.05);
}

TEST_CASE("a minute of epochs gives 60 fixes one second apart, jittering by about a metre") {
  sim::NmeaReceiverSim receiver(kWarren, {.talker = "GP"});
  std::vector<std::vector<std::string>> epochs;
  for (int s = 0; s < 60; ++s)
    epochs.push_back(receiver.epoch(kT0 + s * 1000LL));
  const Parsed parsed = parse(epochs);
  const auto& fixes = parsed.fixes;
  REQUIRE(fixes.size() == 60);
  CHECK(parsed.counters.rejected_total() == 0);
  std::set<double> latitudes;
  double largest_m = 0.0;
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    CHECK(fixes[i].talker == "GP");
    REQUIRE(fixes[i].utc_unix_ms);
    CHECK(*fixes[i].utc_unix_ms == kT0 + static_cast<std::int64_t>(i) * 1000);
    latitudes.insert(*fixes[i].latitude_deg);
    largest_m =
        std::max(largest_m, rv::test::distance_m(kWarren.latitude_deg, kWarren.longitude_deg,
                                                 *fixes[i].latitude_deg, *fixes[i].longitude_deg));
  }
  CHECK(latitudes.size() > 10);  // not a constant stream
  CHECK(largest_m < 5.0);
  CHECK(largest_m > 0.05);
}

TEST_CASE("the same seed gives the same stream, another seed another") {
  sim::NmeaReceiverSim a(kWarren);
  sim::NmeaReceiverSim b(kWarren);
  sim::NmeaReceiverSim c(kWarren, {.seed = 7});
  CHECK(a.epoch(kT0) == b.epoch(kT0));
  CHECK(a.epoch(kT0 + 1000) != c.epoch(kT0 + 1000));
}

TEST_CASE("NMEA formatting: checksum, coordinates, time and date") {
  // The first GGA of bu353s4.log, rebuilt field by field.
  CHECK(sim::nmea_sentence("GP", "GGA",
                           {"030719.000", "3747.0873", "S", "17518.8938", "E", "1", "08", "1.1",
                            "59.9", "M", "23.7", "M", "", "0000"}) ==
        "$GPGGA,030719.000,3747.0873,S,17518.8938,E,1,08,1.1,59.9,M,23.7,M,,0000*7D");
  CHECK(sim::nmea_latitude(-37.784788333).value == "3747.08730");
  CHECK(sim::nmea_latitude(-37.784788333).hemisphere == "S");
  CHECK(sim::nmea_longitude(-83.0353).value == "08302.11800");
  CHECK(sim::nmea_longitude(-83.0353).hemisphere == "W");
  CHECK(sim::nmea_latitude(42.9999999999).value == "4300.00000");  // no 60' minutes
  CHECK(sim::nmea_longitude(7.5, 4).value == "00730.0000");
  CHECK(sim::fixed(-0.001, 1) == "0.0");
  CHECK(sim::nmea_time(kT0 + 990) == "142345.99");
  CHECK(sim::nmea_date(sim::unix_ms_of_date(1999, 12, 31)) == "311299");
  const sim::UtcBreakdown t = sim::utc_breakdown(sim::unix_ms_of_date(2024, 12, 31) + 1);
  CHECK(t.day_of_year == 366);
  CHECK(t.millisecond == 1);
}

TEST_CASE("invalid receiver options and positions are one clear error") {
  CHECK_THROWS_WITH_AS(sim::NmeaReceiverSim(kWarren, {.talker = "XX"}),
                       doctest::Contains("talker must be GN or GP"), rv::Error);
  CHECK_THROWS_WITH_AS(sim::NmeaReceiverSim({.latitude_deg = 95.0}), doctest::Contains("latitude"),
                       rv::Error);
}
