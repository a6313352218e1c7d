// The export of a session's sensor history: one row model per table (named, typed cells, a
// cell absent when the value is), written as CSV and as JSON from the same rows so that the
// two never disagree. docs/formats/sensor-export.md is the format.
#include "rv/firmware/sensor_export.hpp"

#include "rv/firmware/geodesy/grid_reference.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <system_error>
#include <variant>

#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/session_schema.hpp"
#include "sensor_tables.hpp"
#include "sqlite_database.hpp"

namespace rv::firmware {
namespace {

constexpr int kExportFormatVersion = 1;
constexpr double kZeroCelsiusK = 273.15;

using Value = std::variant<std::int64_t, double, std::string>;
struct Cell {
  std::string name;
  std::optional<Value> value;
};
using Record = std::vector<Cell>;

struct Table {
  std::vector<std::string> header;  // the column names, also for an empty table
  std::vector<Record> rows;
};

void add(Record& r, std::string name, std::optional<Value> value) {
  r.push_back({std::move(name), std::move(value)});
}
std::optional<Value> opt(const std::optional<double>& v) {
  return v ? std::optional<Value>(*v) : std::nullopt;
}
std::optional<Value> opt(const std::optional<std::int64_t>& v) {
  return v ? std::optional<Value>(*v) : std::nullopt;
}
std::optional<Value> opt(const std::optional<int>& v) {
  return v ? std::optional<Value>(std::int64_t{*v}) : std::nullopt;
}
std::optional<Value> text(std::string_view v) {
  return v.empty() ? std::nullopt : std::optional<Value>(std::string(v));
}
template <typename Enum>
std::optional<Value> name_of(const std::optional<Enum>& v) {
  return v ? text(sensors::to_string(*v)) : std::nullopt;
}

// Milliseconds, rounded towards the past (also before 1970).
std::int64_t floor_ms(std::int64_t ns) noexcept {
  return ns >= 0 ? ns / 1'000'000 : -((-ns + 999'999) / 1'000'000);
}

// UTC for a monotonic time: the GNSS fixes' (monotonic, UTC) pairs, or failing those the
// events' stamps (the daemon's clock), the nearest in time.
struct Anchor {
  std::int64_t monotonic_ns;
  std::int64_t utc_ns;
  std::string source;
};

class ClockMap {
 public:
  ClockMap(detail::Database& db, const std::vector<detail::Row<sensors::GnssFix>>& gnss) {
    for (const auto& row : gnss) {
      if (row.record.utc_unix_ms) {
        anchors_.push_back({row.record.monotonic_ns, *row.record.utc_unix_ms * 1'000'000, "gnss"});
      }
    }
    if (anchors_.empty()) {
      auto statement =
          db.prepare("SELECT monotonic_ns, utc_ns, utc_source FROM events ORDER BY monotonic_ns");
      while (statement.step())
        anchors_.push_back({statement.integer(0), statement.integer(1), statement.text(2)});
    }
    std::stable_sort(anchors_.begin(), anchors_.end(), [](const Anchor& a, const Anchor& b) {
      return a.monotonic_ns < b.monotonic_ns;
    });
  }
  // Appends <prefix>utc_iso8601, <prefix>utc_unix_ms (and utc_source when asked).
  void add_utc(Record& r, const std::string& prefix, std::optional<std::int64_t> monotonic_ns,
               bool with_source) const {
    const Anchor* anchor = monotonic_ns ? nearest(*monotonic_ns) : nullptr;
    std::optional<std::int64_t> unix_ms;
    if (anchor != nullptr) {
      const std::int64_t utc_ns = anchor->utc_ns + (*monotonic_ns - anchor->monotonic_ns);
      unix_ms = floor_ms(utc_ns);
    }
    add(r, prefix + "utc_iso8601", unix_ms ? text(utc_iso8601_ms(*unix_ms)) : std::nullopt);
    add(r, prefix + "utc_unix_ms", opt(unix_ms));
    if (with_source)
      add(r, "utc_source", source(monotonic_ns));
  }
  // Where add_utc's UTC for `monotonic_ns` comes from ("gnss", or an event's utc_source).
  std::optional<Value> source(std::optional<std::int64_t> monotonic_ns) const {
    const Anchor* anchor = monotonic_ns ? nearest(*monotonic_ns) : nullptr;
    return anchor != nullptr ? text(anchor->source) : std::nullopt;
  }

 private:
  const Anchor* nearest(std::int64_t t) const {
    if (anchors_.empty())
      return nullptr;
    auto it = std::lower_bound(anchors_.begin(), anchors_.end(), t,
                               [](const Anchor& a, std::int64_t v) { return a.monotonic_ns < v; });
    if (it == anchors_.end())
      return &anchors_.back();
    if (it == anchors_.begin())
      return &*it;
    const auto before = std::prev(it);
    return t - before->monotonic_ns <= it->monotonic_ns - t ? &*before : &*it;
  }
  std::vector<Anchor> anchors_;
};

Record gnss_record(const detail::Row<sensors::GnssFix>& row) {
  const auto& fix = row.record;
  Record r;
  add(r, "sample_id", row.id);
  add(r, "monotonic_ns", fix.monotonic_ns);
  add(r, "utc_iso8601", fix.utc_unix_ms ? text(utc_iso8601_ms(*fix.utc_unix_ms)) : std::nullopt);
  add(r, "utc_unix_ms", opt(fix.utc_unix_ms));
  add(r, "utc_time_of_day_ms",
      fix.utc_time_of_day_ms ? opt(std::optional<int>(*fix.utc_time_of_day_ms)) : std::nullopt);
  add(r, "source", text(sensors::to_string(fix.source)));
  add(r, "talker", text(fix.talker));
  add(r, "quality", name_of(fix.quality));
  add(r, "mode", name_of(fix.mode));
  add(r, "satellites_used", opt(fix.satellites_used));
  add(r, "satellites_in_view", opt(fix.satellites_in_view));
  for (const auto& field : detail::kGnssRealFields)
    add(r, field.column, opt(fix.*field.member));
  // The grid references of the fix (GeographicLib UTMUPS and MGRS), for maps and range cards.
  std::optional<geodesy::UtmPosition> utm;
  std::optional<std::string> mgrs;
  if (fix.has_position()) {
    utm = geodesy::utm_of(*fix.latitude_deg, *fix.longitude_deg);
    mgrs = geodesy::mgrs_of(*fix.latitude_deg, *fix.longitude_deg);
  }
  add(r, "utm_zone", utm ? text(utm->designator) : std::nullopt);
  add(r, "utm_easting_m", utm ? opt(std::optional<double>(utm->easting_m)) : std::nullopt);
  add(r, "utm_northing_m", utm ? opt(std::optional<double>(utm->northing_m)) : std::nullopt);
  add(r, "mgrs", mgrs ? text(*mgrs) : std::nullopt);
  return r;
}

// The met fields in CSV order: each _c temperature followed by its _k, wind_reference after
// the wind directions.
void add_met_values(Record& r, const sensors::MetSample& sample) {
  for (const auto& field : detail::kMetFields) {
    const auto& value = sample.*field.member;
    add(r, field.column, opt(value));
    if (field.kind == detail::MetKind::temperature_c) {
      std::string kelvin(field.column);
      kelvin.replace(kelvin.size() - 2, 2, "_k");
      // Rounded to the millikelvin: the sum in binary floating point would print
      // 293.04999999999995 for 19.9 °C (issue 22); the sensors resolve 0.1 K at best.
      add(r, kelvin,
          value ? std::optional<Value>(std::round((*value + kZeroCelsiusK) * 1000.0) / 1000.0)
                : std::nullopt);
    }
    if (field.member == &sensors::MetSample::wind_direction_max_deg)
      add(r, "wind_reference", name_of(sample.wind_reference));
  }
}

Record met_record(const detail::Row<sensors::MetSample>& row, const ClockMap& clock) {
  Record r;
  add(r, "sample_id", row.id);
  add(r, "monotonic_ns", row.record.monotonic_ns);
  clock.add_utc(r, "", row.record.monotonic_ns, true);
  add(r, "source", text(sensors::to_string(row.record.source)));
  add_met_values(r, row.record);
  return r;
}

Record gap_record(const SensorGap& gap, const ClockMap& clock) {
  Record r;
  add(r, "sensor", text(to_string(gap.sensor)));
  add(r, "start_monotonic_ns", gap.start_monotonic_ns);
  add(r, "end_monotonic_ns", opt(gap.end_monotonic_ns));
  add(r, "duration_s",
      gap.end_monotonic_ns
          ? std::optional<Value>(
                static_cast<double>(*gap.end_monotonic_ns - gap.start_monotonic_ns) / 1e9)
          : std::nullopt);
  clock.add_utc(r, "start_", gap.start_monotonic_ns, false);
  clock.add_utc(r, "end_", gap.end_monotonic_ns, false);
  add(r, "utc_source", clock.source(gap.start_monotonic_ns));
  add(r, "reason", text(gap.reason));
  return r;
}

Table make_table(Record empty_shape, std::vector<Record> rows) {
  Table table;
  for (const auto& cell : empty_shape)
    table.header.push_back(cell.name);
  table.rows = std::move(rows);
  return table;
}

std::string format_double(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

std::string csv_escape(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos)
    return s;
  std::string out = "\"";
  for (const char c : s)
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv(const Table& table) {
  std::string out;
  for (std::size_t i = 0; i < table.header.size(); ++i)
    out += (i ? "," : "") + table.header[i];
  out += "\n";
  for (const auto& row : table.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i)
        out += ',';
      if (!row[i].value)
        continue;
      out += std::visit(
          [](const auto& v) -> std::string {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, std::string>)
              return csv_escape(v);
            else if constexpr (std::is_same_v<T, double>)
              return format_double(v);
            else
              return std::to_string(v);
          },
          *row[i].value);
    }
    out += "\n";
  }
  return out;
}

nlohmann::ordered_json json_object(const Record& record) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& cell : record) {
    if (cell.value)
      std::visit([&](const auto& v) { out[cell.name] = v; }, *cell.value);
  }
  return out;
}

nlohmann::ordered_json json_rows(const Table& table) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& row : table.rows)
    rows.push_back(json_object(row));
  return rows;
}

nlohmann::ordered_json capture_json(const CaptureSensorsRecord& c) {
  Record r;
  add(r, "capture_id", c.capture_id);
  add(r, "monotonic_ns", c.time.monotonic_ns);
  add(r, "utc_ns", c.time.utc_ns);
  add(r, "utc_iso8601", text(utc_iso8601_ms(floor_ms(c.time.utc_ns))));
  add(r, "utc_source", text(to_string(c.time.utc_source)));
  add(r, "utc_uncertainty_ns", opt(c.time.utc_uncertainty_ns));
  add(r, "gnss_sample_id", opt(c.gnss_sample_id));
  add(r, "gnss_age_ns", opt(c.gnss_age_ns));
  add(r, "met_sample_id", opt(c.met_sample_id));
  add(r, "met_age_ns", opt(c.met_age_ns));
  nlohmann::ordered_json out = json_object(r);
  if (c.gnss_sample_id)
    out["gnss_stale"] = c.gnss_stale;
  if (c.met_values) {
    out["met_interpolated"] = c.met_interpolated;
    out["met_stale"] = c.met_stale;
    Record values;
    add(values, "source", text(sensors::to_string(c.met_values->source)));
    add_met_values(values, *c.met_values);
    out["met"] = json_object(values);
  }
  return out;
}

}  // namespace

std::string utc_iso8601_ms(std::int64_t unix_ms) {
  const std::int64_t seconds = unix_ms >= 0 ? unix_ms / 1000 : -((-unix_ms + 999) / 1000);
  const auto ms = static_cast<int>(unix_ms - seconds * 1000);
  const auto t = static_cast<std::time_t>(seconds);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
  return buffer;
}

SensorExportSummary export_sensor_history(const std::filesystem::path& session_dir,
                                          const std::filesystem::path& out_dir) {
  const auto db_path = session_dir / "session.sqlite";
  if (!std::filesystem::is_regular_file(db_path)) {
    throw Error({.file = session_dir.string()},
                "not a session directory (no session.sqlite in it)");
  }
  detail::Database db(db_path, /*create=*/false, /*read_only=*/true);
  SensorExportSummary summary;
  if (const auto id = db.pragma_integer("application_id"); id != kSessionApplicationId) {
    throw Error({.file = db_path.string(),
                 .field = "PRAGMA application_id",
                 .expected = std::to_string(kSessionApplicationId),
                 .got = std::to_string(id)},
                "not a RenderView session database");
  }
  db.exec("BEGIN");  // one snapshot for every table, even while rigd writes
  summary.schema_version = db.pragma_integer("user_version");
  if (summary.schema_version > kSessionSchemaVersion) {
    throw Error({.file = db_path.string(),
                 .field = "PRAGMA user_version",
                 .expected = "1 to " + std::to_string(kSessionSchemaVersion),
                 .got = std::to_string(summary.schema_version)},
                "session database schema version is not supported by this rigctl");
  }
  summary.session = session_dir.filename().string();
  if (auto name = db.prepare("SELECT value FROM session_info WHERE key = 'name'"); name.step())
    summary.session = name.text(0);

  const bool has_history = summary.schema_version >= 2;
  const auto gnss =
      has_history ? detail::read_gnss(db) : std::vector<detail::Row<sensors::GnssFix>>{};
  const auto met =
      has_history ? detail::read_met(db) : std::vector<detail::Row<sensors::MetSample>>{};
  const auto gaps = has_history ? detail::read_gaps(db) : std::vector<SensorGap>{};
  const auto offsets =
      has_history ? detail::read_time_offsets(db) : std::vector<sensors::PpsSample>{};
  const auto captures =
      has_history ? detail::read_capture_sensors(db) : std::vector<CaptureSensorsRecord>{};
  const ClockMap clock(db, gnss);
  db.exec("COMMIT");

  std::vector<Record> rows;
  for (const auto& row : gnss)
    rows.push_back(gnss_record(row));
  const Table gnss_table = make_table(gnss_record({}), std::move(rows));
  rows.clear();
  for (const auto& row : met)
    rows.push_back(met_record(row, clock));
  const Table met_table = make_table(met_record({}, clock), std::move(rows));
  rows.clear();
  for (const auto& gap : gaps)
    rows.push_back(gap_record(gap, clock));
  const Table gap_table = make_table(gap_record({}, clock), std::move(rows));

  nlohmann::ordered_json offsets_json = nlohmann::ordered_json::array();
  for (const auto& o : offsets) {
    nlohmann::ordered_json entry = {
        {"monotonic_ns", o.monotonic_ns},
        {"kind", o.kind == sensors::TimeOffsetKind::pps ? "pps" : "toff"},
        {"real_unix_ns", o.real_unix_ns},
        {"clock_unix_ns", o.clock_unix_ns},
        {"offset_ns", o.offset_ns}};
    if (o.precision_log2_s)
      entry["precision_log2_s"] = *o.precision_log2_s;
    offsets_json.push_back(std::move(entry));
  }
  nlohmann::ordered_json captures_json = nlohmann::ordered_json::array();
  for (const auto& c : captures)
    captures_json.push_back(capture_json(c));
  const nlohmann::ordered_json document = {
      {"format", "rv-sensor-export"},  {"format_version", kExportFormatVersion},
      {"session", summary.session},    {"schema_version", summary.schema_version},
      {"gnss", json_rows(gnss_table)}, {"met", json_rows(met_table)},
      {"gaps", json_rows(gap_table)},  {"time_offsets", offsets_json},
      {"captures", captures_json}};

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    throw Error({.file = out_dir.string()}, "cannot create the export directory: " + ec.message());
  }
  const std::pair<const char*, std::string> files[] = {
      {"gnss.csv", csv(gnss_table)},
      {"met.csv", csv(met_table)},
      {"gaps.csv", csv(gap_table)},
      {"sensors.json", document.dump(1) + "\n"},
  };
  for (const auto& [name, bytes] : files) {
    write_file_atomically(out_dir / name, bytes);
    summary.files.push_back(out_dir / name);
  }
  summary.gnss_rows = gnss.size();
  summary.met_rows = met.size();
  summary.gap_rows = gaps.size();
  summary.time_offset_rows = offsets.size();
  summary.capture_rows = captures.size();
  return summary;
}

}  // namespace rv::firmware
