// The sensor history export: gnss.csv, met.csv, gaps.csv and sensors.json parsed back, every
// documented column and value, empty cells (and missing JSON keys) for absent values, UTC of
// met rows from the GNSS fixes, and that the export neither writes to the session nor needs
// it closed.
#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "db_check.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/geodesy/grid_reference.hpp"
#include "rv/firmware/sensor_export.hpp"
#include "rv/firmware/session.hpp"
#include "scratch_dir.hpp"
#include "sensor_test_support.hpp"
#include "store_test_support.hpp"

namespace fw = rv::firmware;
namespace st = rv::test::store;
namespace sensors = rv::firmware::sensors;

namespace {

constexpr std::int64_t kS = 1'000'000'000;

using Csv = std::vector<std::vector<std::string>>;

// RFC 4180: fields separated by commas, quoted fields with "" for a quote.
Csv read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  REQUIRE(in);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  Csv rows(1);
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().push_back(field);
      field.clear();
    } else if (c == '\n') {
      rows.back().push_back(field);
      field.clear();
      rows.emplace_back();
    } else {
      field += c;
    }
  }
  REQUIRE(rows.back().empty());  // the file ends with a newline
  rows.pop_back();
  return rows;
}

// The cell of `column` in data row `row` (0 = first after the header).
std::string cell(const Csv& csv, std::size_t row, const std::string& column) {
  const auto& header = csv.front();
  const auto it = std::find(header.begin(), header.end(), column);
  REQUIRE_MESSAGE(it != header.end(), "no column " << column);
  REQUIRE(row + 1 < csv.size());
  REQUIRE(csv[row + 1].size() == header.size());
  return csv[row + 1][static_cast<std::size_t>(it - header.begin())];
}

double number(const Csv& csv, std::size_t row, const std::string& column) {
  return std::stod(cell(csv, row, column));
}

struct Fixture {
  rv::test::TempDir dir{"store-sensor-export"};
  fw::Session session = make();
  sensors::GnssFix sparse{};
  sensors::MetSample wind_only{};

  fw::Session make() {
    std::ofstream(dir / "rig.toml") << "id = \"t\"\n";
    return fw::Session::create(dir, dir / "rig.toml", "field-1");
  }
  Fixture() {
    sparse.monotonic_ns = 12 * kS;
    sparse.source = sensors::SensorSource::nmea;
    session.record_gnss({st::full_fix(10 * kS, 1), st::full_fix(11 * kS, 2), sparse});
    wind_only.monotonic_ns = 11 * kS + 500'000'000;
    wind_only.source = sensors::SensorSource::nmea;
    wind_only.wind_speed_m_s = 2.5;
    session.record_met({st::full_met(10 * kS + 250'000'000, 0), wind_only});
    session.record_time_offsets({{.monotonic_ns = 10 * kS,
                                  .kind = sensors::TimeOffsetKind::pps,
                                  .real_unix_ns = 5,
                                  .clock_unix_ns = 3,
                                  .offset_ns = 2,
                                  .precision_log2_s = -18}});
    session.open_gap(fw::HistorySensor::met, 20 * kS, "station silent, \"no reply\"");
    session.close_gap(fw::HistorySensor::met, 25 * kS);
    session.open_gap(fw::HistorySensor::gnss, 30 * kS, "no fix");
    const auto id = session.begin_capture(st::request_at(10 * kS + 500'000'000));
    session.record_capture_sensors(id, session.sensors_at(10 * kS + 500'000'000),
                                   st::request_at(10 * kS + 500'000'000).requested);
  }
};

}  // namespace

TEST_CASE("export: gnss.csv has every documented column and the stored values") {
  Fixture f;
  const auto summary = fw::export_sensor_history(f.dir / "field-1", f.dir / "out");
  CHECK(summary.session == "field-1");
  CHECK(summary.gnss_rows == 3);
  CHECK(summary.met_rows == 2);
  CHECK(summary.gap_rows == 2);
  CHECK(summary.time_offset_rows == 1);
  CHECK(summary.capture_rows == 1);
  CHECK(summary.files.size() == 4);
  CHECK(rv::test::entries(f.dir / "out") ==
        std::vector<std::string>{"gaps.csv", "gnss.csv", "met.csv", "sensors.json"});

  const Csv gnss = read_csv(f.dir / "out" / "gnss.csv");
  CHECK(gnss.front() == std::vector<std::string>{"sample_id",
                                                 "monotonic_ns",
                                                 "utc_iso8601",
                                                 "utc_unix_ms",
                                                 "utc_time_of_day_ms",
                                                 "source",
                                                 "talker",
                                                 "quality",
                                                 "mode",
                                                 "satellites_used",
                                                 "satellites_in_view",
                                                 "latitude_deg",
                                                 "longitude_deg",
                                                 "altitude_msl_m",
                                                 "geoid_separation_m",
                                                 "ellipsoidal_height_m",
                                                 "hdop",
                                                 "vdop",
                                                 "pdop",
                                                 "dgps_age_s",
                                                 "range_rms_m",
                                                 "error_ellipse_major_m",
                                                 "error_ellipse_minor_m",
                                                 "error_ellipse_orientation_deg",
                                                 "latitude_sigma_m",
                                                 "longitude_sigma_m",
                                                 "altitude_sigma_m",
                                                 "gpsd_eph_m",
                                                 "gpsd_epx_m",
                                                 "gpsd_epy_m",
                                                 "gpsd_epv_m",
                                                 "speed_m_s",
                                                 "course_deg",
                                                 "utm_zone",
                                                 "utm_easting_m",
                                                 "utm_northing_m",
                                                 "mgrs"});
  REQUIRE(gnss.size() == 4);
  const auto fix = st::full_fix(10 * kS, 1);
  CHECK(cell(gnss, 0, "sample_id") == "1");
  CHECK(cell(gnss, 0, "monotonic_ns") == "10000000000");
  CHECK(cell(gnss, 0, "utc_iso8601") == "2024-05-01T10:40:00.124Z");
  CHECK(cell(gnss, 0, "utc_unix_ms") == "1714560000124");
  CHECK(cell(gnss, 0, "source") == "gpsd");
  CHECK(cell(gnss, 0, "talker") == "GN");
  CHECK(cell(gnss, 0, "quality") == "float-rtk");
  CHECK(cell(gnss, 0, "mode") == "3d");
  CHECK(cell(gnss, 0, "satellites_used") == "13");
  // Doubles are written in their shortest exact form: they parse back to the same value.
  CHECK(number(gnss, 0, "latitude_deg") == *fix.latitude_deg);
  CHECK(number(gnss, 0, "longitude_deg") == *fix.longitude_deg);
  CHECK(number(gnss, 0, "ellipsoidal_height_m") == *fix.ellipsoidal_height_m);
  CHECK(number(gnss, 0, "error_ellipse_orientation_deg") == 33.5);
  CHECK(number(gnss, 0, "course_deg") == 271.25);
  // The grid reference of the fix, as GeographicLib's UTMUPS and MGRS give it.
  const auto utm = rv::firmware::geodesy::utm_of(*fix.latitude_deg, *fix.longitude_deg);
  CHECK(cell(gnss, 0, "utm_zone") == utm.designator);
  CHECK(number(gnss, 0, "utm_easting_m") == utm.easting_m);
  CHECK(cell(gnss, 0, "mgrs") ==
        rv::firmware::geodesy::mgrs_of(*fix.latitude_deg, *fix.longitude_deg));
  // The fix without a position: empty cells, never 0 or NaN.
  CHECK(cell(gnss, 2, "source") == "nmea");
  for (const char* column :
       {"utc_iso8601", "utc_unix_ms", "talker", "quality", "mode", "satellites_used",
        "latitude_deg", "longitude_deg", "hdop", "speed_m_s", "course_deg", "utm_zone", "mgrs"}) {
    CAPTURE(column);
    CHECK(cell(gnss, 2, column).empty());
  }
}

TEST_CASE("export: met.csv gives °C and K, SI units, and UTC from the GNSS fixes") {
  Fixture f;
  fw::export_sensor_history(f.dir / "field-1", f.dir / "out");
  const Csv met = read_csv(f.dir / "out" / "met.csv");
  CHECK(met.front() == std::vector<std::string>{"sample_id",
                                                "monotonic_ns",
                                                "utc_iso8601",
                                                "utc_unix_ms",
                                                "utc_source",
                                                "source",
                                                "air_temperature_c",
                                                "air_temperature_k",
                                                "relative_humidity_percent",
                                                "pressure_pa",
                                                "dew_point_c",
                                                "dew_point_k",
                                                "wind_direction_deg",
                                                "wind_direction_min_deg",
                                                "wind_direction_max_deg",
                                                "wind_reference",
                                                "wind_speed_m_s",
                                                "wind_speed_min_m_s",
                                                "wind_speed_max_m_s",
                                                "rain_accumulation_mm",
                                                "rain_duration_s",
                                                "rain_intensity_mm_h",
                                                "water_temperature_c",
                                                "water_temperature_k",
                                                "global_horizontal_irradiance_w_m2",
                                                "heating_temperature_c",
                                                "heating_temperature_k",
                                                "supply_voltage_v"});
  REQUIRE(met.size() == 3);
  const auto sample = st::full_met(0, 0);
  // 250 ms after the fix at 10 s, whose UTC is ...124 ms.
  CHECK(cell(met, 0, "utc_unix_ms") == "1714560000374");
  CHECK(cell(met, 0, "utc_iso8601") == "2024-05-01T10:40:00.374Z");
  CHECK(cell(met, 0, "utc_source") == "gnss");
  CHECK(cell(met, 0, "source") == "wxt");
  CHECK(number(met, 0, "air_temperature_c") == *sample.air_temperature_c);
  CHECK(number(met, 0, "air_temperature_k") == *sample.air_temperature_c + 273.15);
  CHECK(number(met, 0, "water_temperature_k") == *sample.water_temperature_c + 273.15);
  // Kelvin to the millikelvin, not the binary sum's 293.04999999999995 (issue 22).
  CHECK(cell(met, 0, "air_temperature_k").size() <= std::string("296.750").size());
  CHECK(number(met, 0, "pressure_pa") == *sample.pressure_pa);
  CHECK(number(met, 0, "wind_speed_max_m_s") == *sample.wind_speed_max_m_s);
  CHECK(cell(met, 0, "wind_reference") == "instrument-north-mark");
  CHECK(number(met, 0, "global_horizontal_irradiance_w_m2") == 812.5);
  // The wind-only sample: every other quantity empty.
  CHECK(cell(met, 1, "wind_speed_m_s") == "2.5");
  for (const char* column : {"air_temperature_c", "air_temperature_k", "pressure_pa",
                             "wind_direction_deg", "wind_reference", "supply_voltage_v"}) {
    CAPTURE(column);
    CHECK(cell(met, 1, column).empty());
  }
}

TEST_CASE("export: gaps.csv, open gaps empty-ended, reasons quoted") {
  Fixture f;
  fw::export_sensor_history(f.dir / "field-1", f.dir / "out");
  const Csv gaps = read_csv(f.dir / "out" / "gaps.csv");
  CHECK(gaps.front() == std::vector<std::string>{"sensor", "start_monotonic_ns", "end_monotonic_ns",
                                                 "duration_s", "start_utc_iso8601",
                                                 "start_utc_unix_ms", "end_utc_iso8601",
                                                 "end_utc_unix_ms", "utc_source", "reason"});
  REQUIRE(gaps.size() == 3);
  CHECK(cell(gaps, 0, "sensor") == "met");
  CHECK(cell(gaps, 0, "duration_s") == "5");
  CHECK(cell(gaps, 0, "reason") == "station silent, \"no reply\"");
  CHECK(cell(gaps, 0, "start_utc_unix_ms") == "1714560009125");  // 9 s after the fix at 11 s
  CHECK(cell(gaps, 1, "sensor") == "gnss");
  CHECK(cell(gaps, 1, "end_monotonic_ns").empty());
  CHECK(cell(gaps, 1, "end_utc_iso8601").empty());
  CHECK(cell(gaps, 1, "duration_s").empty());
}

TEST_CASE("export: sensors.json holds the same rows, time offsets and the captures") {
  Fixture f;
  fw::export_sensor_history(f.dir / "field-1", f.dir / "out");
  std::ifstream in(f.dir / "out" / "sensors.json");
  const auto json = nlohmann::json::parse(in);
  CHECK(json["format"] == "rv-sensor-export");
  CHECK(json["format_version"] == 1);
  CHECK(json["session"] == "field-1");
  CHECK(json["schema_version"] == 2);
  REQUIRE(json["gnss"].size() == 3);
  CHECK(json["gnss"][0]["latitude_deg"].get<double>() == *st::full_fix(0, 1).latitude_deg);
  CHECK(json["gnss"][0]["utc_iso8601"] == "2024-05-01T10:40:00.124Z");
  CHECK_FALSE(json["gnss"][2].contains("latitude_deg"));  // absent: no key
  CHECK(json["met"][0]["air_temperature_k"].get<double>() ==
        *st::full_met(0, 0).air_temperature_c + 273.15);
  CHECK_FALSE(json["met"][1].contains("pressure_pa"));
  CHECK(json["gaps"].size() == 2);
  CHECK(json["time_offsets"][0]["offset_ns"] == 2);
  CHECK(json["time_offsets"][0]["precision_log2_s"] == -18);
  REQUIRE(json["captures"].size() == 1);
  const auto& capture = json["captures"][0];
  CHECK(capture["capture_id"] == 1);
  CHECK(capture["utc_source"] == "gnss_pps");
  CHECK(capture["gnss_sample_id"] == 1);
  CHECK(capture["gnss_age_ns"] == 500'000'000);
  CHECK(capture["gnss_stale"] == false);
  CHECK(capture["met_interpolated"] == true);  // between 10.25 s and 11.5 s (wind)
  CHECK(capture["met"]["air_temperature_c"].get<double>() == *st::full_met(0, 0).air_temperature_c);
  CHECK(capture["met"].contains("air_temperature_k"));
}

TEST_CASE("export: reads without writing, beside an open session, and says what is wrong") {
  Fixture f;
  const auto pending = f.session.begin_capture(st::request_at(40 * kS));
  fw::export_sensor_history(f.dir / "field-1", f.dir / "out");  // no recovery ran
  CHECK(f.session.capture(pending).state == fw::CaptureState::pending);
  f.session.record_gnss({st::full_fix(50 * kS, 5)});  // the writer is not disturbed
  CHECK(fw::export_sensor_history(f.dir / "field-1", f.dir / "out").gnss_rows == 4);
  CHECK_THROWS_WITH_AS(fw::export_sensor_history(f.dir / "nowhere", f.dir / "out"),
                       doctest::Contains("not a session directory"), rv::Error);
  CHECK(fw::utc_iso8601_ms(-1) == "1969-12-31T23:59:59.999Z");
}

TEST_CASE("export: a version-1 session exports empty tables with their headers") {
  rv::test::TempDir dir("store-sensor-export-v1");
  std::ofstream(dir / "rig.toml") << "id = \"t\"\n";
  { fw::Session::create(dir, dir / "rig.toml", "old"); }
  {
    st::RawDatabase db(dir / "old" / "session.sqlite");
    db.exec(
        "DROP TABLE capture_sensors; DROP TABLE sensor_gaps; DROP TABLE time_offsets; "
        "DROP TABLE met_samples; DROP TABLE gnss_samples; PRAGMA user_version = 1");
  }
  const auto summary = fw::export_sensor_history(dir / "old", dir / "out");
  CHECK(summary.schema_version == 1);
  CHECK(read_csv(dir / "out" / "met.csv").size() == 1);
  CHECK(read_csv(dir / "out" / "gnss.csv").front().at(1) == "monotonic_ns");
  st::RawDatabase db(dir / "old" / "session.sqlite");
  CHECK(db.value("PRAGMA user_version") == "1");  // untouched: no upgrade by a reader
}
