// Session: the continuous sensor history (GNSS fixes, met samples, time offsets, gaps) and
// the choice of samples for a capture. docs/formats/session-store.md, "Sensor history".
#include <cmath>
#include <cstdlib>
#include <string>

#include "rv/core/error.hpp"
#include "rv/firmware/session.hpp"
#include "sensor_tables.hpp"
#include "sqlite_database.hpp"

namespace rv::firmware {
namespace {

using detail::Row;
using sensors::GnssFix;
using sensors::MetSample;

std::int64_t magnitude(std::int64_t v) noexcept {
  return v < 0 ? -v : v;
}

// True if a gap of `sensor` overlaps the open interval (a, b), or contains the instant a
// when a == b: the sensor was silent somewhere between the sample and the capture.
bool gap_between(detail::Database& db, HistorySensor sensor, std::int64_t t1, std::int64_t t2) {
  const std::int64_t a = std::min(t1, t2);
  const std::int64_t b = std::max(t1, t2);
  auto statement = db.prepare(
      "SELECT 1 FROM sensor_gaps WHERE sensor = ?1 AND start_monotonic_ns < ?3 AND "
      "(end_monotonic_ns IS NULL OR end_monotonic_ns > ?2) LIMIT 1");
  statement.bind(1, to_string(sensor)).bind(2, a).bind(3, a == b ? b + 1 : b);
  return statement.step();
}

// The nearest row at or before `t` (before) and after it (after) matching `condition`.
template <typename Record>
struct Bracket {
  std::optional<Row<Record>> before{};
  std::optional<Row<Record>> after{};
};

template <typename Record, typename ReadRow>
Bracket<Record> bracket(detail::Database& db, const std::string& select,
                        const std::string& condition, std::int64_t t, ReadRow read_row) {
  Bracket<Record> out;
  auto before = db.prepare(select + "WHERE monotonic_ns <= ?1 AND " + condition +
                           " ORDER BY monotonic_ns DESC, id DESC LIMIT 1");
  before.bind(1, t);
  if (before.step())
    out.before = read_row(before);
  auto after = db.prepare(select + "WHERE monotonic_ns > ?1 AND " + condition +
                          " ORDER BY monotonic_ns, id LIMIT 1");
  after.bind(1, t);
  if (after.step())
    out.after = read_row(after);
  return out;
}

// The nearer of the two (the earlier on a tie); null when both are absent.
template <typename Record>
const Row<Record>* nearest(const Bracket<Record>& b, std::int64_t t) {
  if (!b.before)
    return b.after ? &*b.after : nullptr;
  if (!b.after)
    return &*b.before;
  return t - b.before->record.monotonic_ns <= b.after->record.monotonic_ns - t ? &*b.before
                                                                               : &*b.after;
}

double interpolate_angle_deg(double from, double to, double weight) {
  const double difference = std::fmod(to - from + 540.0, 360.0) - 180.0;  // shorter arc
  double value = std::fmod(from + weight * difference, 360.0);
  if (value < 0)
    value += 360.0;
  return value;
}

std::optional<GnssAtCapture> gnss_at(detail::Database& db, std::int64_t t,
                                     const SensorLimits& limits) {
  const auto found =
      bracket<GnssFix>(db, detail::gnss_select(), "latitude_deg IS NOT NULL", t, detail::gnss_row);
  const auto* row = nearest(found, t);
  if (row == nullptr)
    return std::nullopt;
  GnssAtCapture at{.sample_id = row->id,
                   .fix = row->record,
                   .age_ns = t - row->record.monotonic_ns,
                   .stale = false};
  at.stale = magnitude(at.age_ns) > limits.gnss_stale_after_ns ||
             gap_between(db, HistorySensor::gnss, row->record.monotonic_ns, t);
  return at;
}

std::optional<MetAtCapture> met_at(detail::Database& db, std::int64_t t,
                                   const SensorLimits& limits) {
  MetAtCapture at;
  at.values.monotonic_ns = t;
  bool any = false;
  std::int64_t nearest_age = 0;
  for (const auto& field : detail::kMetFields) {
    const std::string condition = std::string(field.column) + " IS NOT NULL";
    const auto found = bracket<MetSample>(db, detail::met_select(), condition, t, detail::met_row);
    const auto* source = nearest(found, t);
    if (source == nullptr)
      continue;
    std::optional<double> value = source->record.*field.member;
    bool interpolated = false;
    bool stale = false;
    const std::int64_t age = t - source->record.monotonic_ns;
    if (age != 0 && found.before && found.after) {
      const auto& b = found.before->record;
      const auto& a = found.after->record;
      const bool same_reference =
          field.kind != detail::MetKind::angle || b.wind_reference == a.wind_reference;
      if (a.monotonic_ns - b.monotonic_ns <= limits.met_max_interpolation_span_ns &&
          same_reference && !gap_between(db, HistorySensor::met, b.monotonic_ns, a.monotonic_ns)) {
        const double weight = static_cast<double>(t - b.monotonic_ns) /
                              static_cast<double>(a.monotonic_ns - b.monotonic_ns);
        const double from = *(b.*field.member);
        const double to = *(a.*field.member);
        value = field.kind == detail::MetKind::angle ? interpolate_angle_deg(from, to, weight)
                                                     : from + weight * (to - from);
        interpolated = true;
      }
    }
    if (!interpolated)
      stale = gap_between(db, HistorySensor::met, source->record.monotonic_ns, t);
    stale = stale || magnitude(age) > limits.met_stale_after_ns;

    at.values.*field.member = value;
    if (field.member == &MetSample::wind_direction_deg)
      at.values.wind_reference = source->record.wind_reference;
    at.interpolated = at.interpolated || interpolated;
    at.stale = at.stale || stale;
    if (!any || magnitude(age) > magnitude(at.age_ns))
      at.age_ns = age;
    if (!any || magnitude(age) < magnitude(nearest_age)) {
      nearest_age = age;
      at.sample_id = source->id;
      at.values.source = source->record.source;
    }
    any = true;
  }
  if (!any)
    return std::nullopt;
  return at;
}

std::optional<std::int64_t> flag(const std::optional<bool>& value) {
  if (!value)
    return std::nullopt;
  return *value ? 1 : 0;
}

}  // namespace

void Session::record_gnss(const std::vector<sensors::GnssFix>& fixes) {
  if (fixes.empty())
    return;
  detail::Transaction transaction(*db_);
  detail::insert_gnss(*db_, fixes);
  transaction.commit();
}

void Session::record_met(const std::vector<sensors::MetSample>& samples) {
  if (samples.empty())
    return;
  detail::Transaction transaction(*db_);
  detail::insert_met(*db_, samples);
  transaction.commit();
}

void Session::record_time_offsets(const std::vector<sensors::PpsSample>& samples) {
  if (samples.empty())
    return;
  detail::Transaction transaction(*db_);
  detail::insert_time_offsets(*db_, samples);
  transaction.commit();
}

std::int64_t Session::open_gap(HistorySensor sensor, std::int64_t start_ns,
                               std::string_view reason) {
  if (reason.empty()) {
    throw Error({.file = database_path().string(), .field = "reason", .expected = "a reason"},
                "a " + std::string(to_string(sensor)) + " gap needs a reason");
  }
  detail::Transaction transaction(*db_);
  auto open =
      db_->prepare("SELECT id FROM sensor_gaps WHERE sensor = ?1 AND end_monotonic_ns IS NULL");
  open.bind(1, to_string(sensor));
  if (open.step())
    return open.integer(0);  // the transaction rolls back: nothing was written
  db_->prepare("INSERT INTO sensor_gaps (sensor, start_monotonic_ns, reason) VALUES (?1, ?2, ?3)")
      .bind(1, to_string(sensor))
      .bind(2, start_ns)
      .bind(3, reason)
      .run();
  const std::int64_t id = db_->last_insert_rowid();
  transaction.commit();
  return id;
}

std::int64_t Session::record_gap(HistorySensor sensor, std::int64_t start_ns, std::int64_t end_ns,
                                 std::string_view reason) {
  if (reason.empty() || end_ns < start_ns)
    throw Error(
        {.file = database_path().string(), .field = "gap", .expected = "a reason and start <= end"},
        "a bad " + std::string(to_string(sensor)) + " gap");
  detail::Transaction transaction(*db_);
  db_->prepare(
         "INSERT INTO sensor_gaps (sensor, start_monotonic_ns, end_monotonic_ns, reason) VALUES "
         "(?1, ?2, ?3, ?4)")
      .bind(1, to_string(sensor))
      .bind(2, start_ns)
      .bind(3, end_ns)
      .bind(4, reason)
      .run();
  const std::int64_t id = db_->last_insert_rowid();
  transaction.commit();
  return id;
}

bool Session::close_gap(HistorySensor sensor, std::int64_t end_ns) {
  detail::Transaction transaction(*db_);
  db_->prepare(
         "UPDATE sensor_gaps SET end_monotonic_ns = ?2 "
         "WHERE sensor = ?1 AND end_monotonic_ns IS NULL")
      .bind(1, to_string(sensor))
      .bind(2, end_ns)
      .run();
  const bool closed = db_->changes() > 0;
  transaction.commit();
  return closed;
}

SensorAtCapture Session::sensors_at(std::int64_t capture_monotonic_ns,
                                    const SensorLimits& limits) const {
  return {.capture_monotonic_ns = capture_monotonic_ns,
          .gnss = gnss_at(*db_, capture_monotonic_ns, limits),
          .met = met_at(*db_, capture_monotonic_ns, limits)};
}

void Session::record_capture_sensors(CaptureId id, const SensorAtCapture& at,
                                     const CaptureTime& time) {
  if (time.monotonic_ns != at.capture_monotonic_ns) {
    throw Error({.file = database_path().string(),
                 .field = "monotonic_ns",
                 .expected = std::to_string(at.capture_monotonic_ns),
                 .got = std::to_string(time.monotonic_ns)},
                "capture " + std::to_string(id) +
                    ": its time stamp is not the time its sensors were chosen for");
  }
  std::optional<std::int64_t> gnss_id, gnss_age, met_id, met_age;
  std::optional<bool> gnss_stale, met_interpolated, met_stale;
  std::optional<std::string> met_values;
  if (at.gnss) {
    gnss_id = at.gnss->sample_id;
    gnss_age = at.gnss->age_ns;
    gnss_stale = at.gnss->stale;
  }
  if (at.met) {
    met_id = at.met->sample_id;
    met_age = at.met->age_ns;
    met_interpolated = at.met->interpolated;
    met_stale = at.met->stale;
    met_values = detail::met_values_json(at.met->values);
  }
  detail::Transaction transaction(*db_);
  db_->prepare(
         "INSERT OR REPLACE INTO capture_sensors (capture_id, capture_monotonic_ns, "
         "capture_utc_ns, utc_source, utc_uncertainty_ns, gnss_sample_id, gnss_age_ns, "
         "gnss_stale, met_sample_id, met_age_ns, met_interpolated, met_stale, met_values) "
         "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13)")
      .bind(1, id)
      .bind(2, time.monotonic_ns)
      .bind(3, time.utc_ns)
      .bind(4, to_string(time.utc_source))
      .bind(5, time.utc_uncertainty_ns)
      .bind(6, gnss_id)
      .bind(7, gnss_age)
      .bind(8, flag(gnss_stale))
      .bind(9, met_id)
      .bind(10, met_age)
      .bind(11, flag(met_interpolated))
      .bind(12, flag(met_stale))
      .bind(13, met_values)
      .run();
  transaction.commit();
}

std::optional<CaptureSensorsRecord> Session::capture_sensors(CaptureId id) const {
  auto records = detail::read_capture_sensors(*db_, id);
  if (records.empty())
    return std::nullopt;
  return std::move(records.front());
}

std::vector<sensors::GnssFix> Session::gnss_history() const {
  std::vector<sensors::GnssFix> fixes;
  for (auto& row : detail::read_gnss(*db_))
    fixes.push_back(std::move(row.record));
  return fixes;
}

std::vector<sensors::MetSample> Session::met_history() const {
  std::vector<sensors::MetSample> samples;
  for (auto& row : detail::read_met(*db_))
    samples.push_back(std::move(row.record));
  return samples;
}

std::vector<sensors::PpsSample> Session::time_offset_history() const {
  return detail::read_time_offsets(*db_);
}

std::vector<SensorGap> Session::gaps() const {
  return detail::read_gaps(*db_);
}

}  // namespace rv::firmware
