#include "rv/firmware/sensors/gpsd_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "rv/core/parse.hpp"
#include "rv/firmware/sensors/utc_time.hpp"

namespace rv::firmware::sensors {
namespace {

using nlohmann::json;

// A member that, when present, must have the right type; `bad` names the first that did not.
struct Members {
  const json& object;
  std::string bad{};

  std::optional<double> number(const char* key) {
    const auto found = object.find(key);
    if (found == object.end() || found->is_null())
      return std::nullopt;
    if (!found->is_number()) {
      if (bad.empty())
        bad = key;
      return std::nullopt;
    }
    const double value = found->get<double>();
    if (!std::isfinite(value))
      return std::nullopt;
    return value;
  }
  std::optional<std::int64_t> integer(const char* key) {
    const auto found = object.find(key);
    if (found == object.end() || found->is_null())
      return std::nullopt;
    if (!found->is_number_integer()) {
      if (bad.empty())
        bad = key;
      return std::nullopt;
    }
    return found->get<std::int64_t>();
  }
  std::optional<int> small_integer(const char* key) {
    const auto value = integer(key);
    if (!value)
      return std::nullopt;
    if (*value < -1'000'000 || *value > 1'000'000) {
      if (bad.empty())
        bad = key;
      return std::nullopt;
    }
    return static_cast<int>(*value);
  }
  std::optional<std::string_view> text(const char* key) {
    const auto found = object.find(key);
    if (found == object.end() || found->is_null())
      return std::nullopt;
    if (!found->is_string()) {
      if (bad.empty())
        bad = key;
      return std::nullopt;
    }
    return std::string_view(found->get_ref<const std::string&>());
  }
};

FixQuality quality_from(int mode, std::optional<int> status) {
  if (mode < 2)
    return FixQuality::none;
  switch (status.value_or(1)) {
    case 2:
      return FixQuality::dgps;
    case 3:
      return FixQuality::rtk;
    case 4:
      return FixQuality::float_rtk;
    case 5:
    case 6:
      return FixQuality::estimated;
    case 7:
      return FixQuality::manual;
    case 8:
      return FixQuality::simulation;
    case 9:
      return FixQuality::pps;
    default:
      return FixQuality::gps;
  }
}

// sec * 1e9 + nsec without overflow for any plausible time (|sec| < 9.2e9).
std::optional<std::int64_t> to_ns(std::optional<std::int64_t> sec,
                                  std::optional<std::int64_t> nsec) {
  if (!sec || !nsec || *sec < 0 || *sec > 9'000'000'000LL || *nsec < 0 ||
      *nsec >= 1'000'000'000LL) {
    return std::nullopt;
  }
  return *sec * 1'000'000'000LL + *nsec;
}

}  // namespace

LineOutcome GpsdJsonParser::reject(RejectReason reason, std::string detail) {
  counters_.count_reject(reason);
  last_rejection_ = Rejection{.reason = reason, .field = 0, .detail = "gpsd " + std::move(detail)};
  return LineOutcome::rejected;
}

LineOutcome GpsdJsonParser::feed_line(std::string_view line, std::int64_t monotonic_ns) noexcept {
  try {
    return parse(line, monotonic_ns);
  } catch (const std::exception& error) {  // bad_alloc, or a json type error missed above
    return reject(RejectReason::malformed_json, error.what());
  }
}

LineOutcome GpsdJsonParser::parse(std::string_view line, std::int64_t monotonic_ns) {
  ++counters_.lines;
  if (line.size() > max_line_bytes_) {
    return reject(RejectReason::too_long, std::to_string(line.size()) + " bytes");
  }
  if (rv::trim(line).empty()) {
    ++counters_.blank_lines;
    return LineOutcome::blank;
  }
  const json object = json::parse(line.begin(), line.end(), nullptr, false);
  if (object.is_discarded() || !object.is_object()) {
    return reject(RejectReason::malformed_json, "line is not a JSON object");
  }
  Members members{object};
  const auto class_name = members.text("class");
  if (!class_name)
    return reject(RejectReason::malformed_json, "object without a string \"class\"");

  if (*class_name == "TPV") {
    const auto mode = members.small_integer("mode");
    GnssFix fix;
    fix.monotonic_ns = monotonic_ns;
    fix.source = SensorSource::gpsd;
    const auto time = members.text("time");
    const auto lat = members.number("lat");
    const auto lon = members.number("lon");
    const auto alt_hae = members.number("altHAE");
    const auto alt_msl = members.number("altMSL");
    const auto alt = members.number("alt");  // before gpsd 3.20: MSL
    const auto geoid = members.number("geoidSep");
    const auto status = members.small_integer("status");
    fix.gpsd_eph_m = members.number("eph");
    fix.gpsd_epx_m = members.number("epx");
    fix.gpsd_epy_m = members.number("epy");
    fix.gpsd_epv_m = members.number("epv");
    fix.speed_m_s = members.number("speed");
    fix.course_deg = members.number("track");
    if (!members.bad.empty())
      return reject(RejectReason::malformed_json,
                    "TPV member \"" + members.bad + "\" has the wrong type");
    if (time) {
      fix.utc_unix_ms = parse_iso8601_utc_ms(*time);
      if (!fix.utc_unix_ms)
        return reject(RejectReason::bad_field,
                      "TPV time '" + std::string(*time) + "' is not ISO 8601 UTC");
      std::int64_t of_day = *fix.utc_unix_ms % ms_per_day;
      if (of_day < 0)
        of_day += ms_per_day;
      fix.utc_time_of_day_ms = static_cast<std::int32_t>(of_day);
    }
    const int fix_mode = mode.value_or(0);
    if (fix_mode >= 1 && fix_mode <= 3)
      fix.mode = static_cast<FixMode>(fix_mode);
    fix.quality = quality_from(fix_mode, status);
    if (fix_mode >= 2 && lat && lon && std::abs(*lat) <= 90.0 && std::abs(*lon) <= 180.0) {
      fix.latitude_deg = lat;
      fix.longitude_deg = lon;
    }
    if (fix_mode >= 3) {
      fix.altitude_msl_m = alt_msl ? alt_msl : alt;
      fix.geoid_separation_m = geoid;
      fix.ellipsoidal_height_m = alt_hae;
      if (!fix.ellipsoidal_height_m && fix.altitude_msl_m && geoid) {
        fix.ellipsoidal_height_m = *fix.altitude_msl_m + *geoid;
      }
      if (!fix.altitude_msl_m && alt_hae && geoid)
        fix.altitude_msl_m = *alt_hae - *geoid;
    }
    if (sky_ && monotonic_ns - sky_->monotonic_ns <= sky_max_age_ns) {
      fix.satellites_in_view = sky_->satellites_in_view;
      fix.satellites_used = sky_->satellites_used;
      fix.hdop = sky_->hdop;
      fix.vdop = sky_->vdop;
      fix.pdop = sky_->pdop;
    }
    if (gst_ && monotonic_ns - gst_->monotonic_ns <= sky_max_age_ns) {
      fix.range_rms_m = gst_->rms;
      fix.error_ellipse_major_m = gst_->major;
      fix.error_ellipse_minor_m = gst_->minor;
      fix.error_ellipse_orientation_deg = gst_->orient;
      fix.latitude_sigma_m = gst_->lat;
      fix.longitude_sigma_m = gst_->lon;
      fix.altitude_sigma_m = gst_->alt;
    }
    ++counters_.decoded;
    // A TPV with neither a time nor a position (gpsd's first report, a mode and nothing else)
    // says nothing the history can keep: no row for it (issue 22: an empty "3d" row led the
    // export). It is counted as decoded with its values invalid.
    if (!fix.utc_unix_ms && !fix.has_position()) {
      ++counters_.invalid_values;
      return LineOutcome::decoded;
    }
    if (sinks_.on_fix)
      sinks_.on_fix(fix);
    return LineOutcome::decoded;
  }
  if (*class_name == "SKY") {
    SkyState sky;
    sky.monotonic_ns = monotonic_ns;
    sky.satellites_in_view = members.small_integer("nSat");
    sky.satellites_used = members.small_integer("uSat");
    sky.hdop = members.number("hdop");
    sky.vdop = members.number("vdop");
    sky.pdop = members.number("pdop");
    if (!members.bad.empty())
      return reject(RejectReason::malformed_json,
                    "SKY member \"" + members.bad + "\" has the wrong type");
    const auto satellites = object.find("satellites");
    if (satellites != object.end() && satellites->is_array()) {
      int in_view = 0;
      int used = 0;
      for (const json& satellite : *satellites) {
        if (!satellite.is_object())
          continue;
        ++in_view;
        const auto flag = satellite.find("used");
        if (flag != satellite.end() && flag->is_boolean() && flag->get<bool>())
          ++used;
      }
      if (!sky.satellites_in_view)
        sky.satellites_in_view = in_view;
      if (!sky.satellites_used)
        sky.satellites_used = used;
    }
    sky_ = sky;
    ++counters_.decoded;
    return LineOutcome::decoded;
  }
  if (*class_name == "GST") {
    GstState gst;
    gst.monotonic_ns = monotonic_ns;
    gst.rms = members.number("rms");
    gst.major = members.number("major");
    gst.minor = members.number("minor");
    gst.orient = members.number("orient");
    gst.lat = members.number("lat");
    gst.lon = members.number("lon");
    gst.alt = members.number("alt");
    if (!members.bad.empty())
      return reject(RejectReason::malformed_json,
                    "GST member \"" + members.bad + "\" has the wrong type");
    gst_ = gst;
    ++counters_.decoded;
    return LineOutcome::decoded;
  }
  if (*class_name == "PPS" || *class_name == "TOFF") {
    const auto real_ns = to_ns(members.integer("real_sec"), members.integer("real_nsec"));
    const auto clock_ns = to_ns(members.integer("clock_sec"), members.integer("clock_nsec"));
    const auto precision = members.small_integer("precision");
    if (!members.bad.empty() || !real_ns || !clock_ns) {
      return reject(
          RejectReason::bad_field,
          std::string(*class_name) + " needs integer real_sec, real_nsec, clock_sec, clock_nsec");
    }
    PpsSample sample;
    sample.monotonic_ns = monotonic_ns;
    sample.kind = *class_name == "PPS" ? TimeOffsetKind::pps : TimeOffsetKind::toff;
    sample.real_unix_ns = *real_ns;
    sample.clock_unix_ns = *clock_ns;
    sample.offset_ns = *real_ns - *clock_ns;
    sample.precision_log2_s = precision;
    ++counters_.decoded;
    if (sinks_.on_pps)
      sinks_.on_pps(sample);
    return LineOutcome::decoded;
  }
  counters_.count_ignored(*class_name);
  return LineOutcome::ignored;
}

}  // namespace rv::firmware::sensors
