#include "rv/firmware/sensors/nmea_gnss_sentences.hpp"

#include <string>

#include "rv/firmware/sensors/unit_conversions.hpp"

namespace rv::firmware::sensors {
namespace {

Rejection bad_field(const NmeaSentence& sentence, std::size_t number, const char* expected) {
  return Rejection{.reason = RejectReason::bad_field,
                   .field = static_cast<int>(number),
                   .detail = std::string(sentence.type) + " field " + std::to_string(number) +
                             ": expected " + expected + ", got '" +
                             std::string(sentence.field(number)) + "'"};
}

std::optional<Rejection> need_fields(const NmeaSentence& sentence, std::size_t count) {
  if (sentence.field_count() >= count)
    return std::nullopt;
  return Rejection{.reason = RejectReason::truncated,
                   .field = static_cast<int>(sentence.field_count()),
                   .detail = std::string(sentence.type) + " has " +
                             std::to_string(sentence.field_count()) +
                             " fields, expected at least " + std::to_string(count)};
}

// A unit field that must be empty or the given letter ("M" after GGA altitudes).
bool unit_is(std::string_view text, char unit) {
  return text.empty() || (text.size() == 1 && text[0] == unit);
}

}  // namespace

Decoded<GgaSentence> decode_gga(const NmeaSentence& s) {
  if (auto short_by = need_fields(s, 12))
    return *short_by;
  GgaSentence gga;
  if (!parse_time_of_day_ms(s.field(1), gga.time_of_day_ms))
    return bad_field(s, 1, "hhmmss.ss");
  if (!parse_coordinate(s.field(2), s.field(3), true, gga.latitude_deg)) {
    return bad_field(s, 2, "ddmm.mmmm and N/S");
  }
  if (!parse_coordinate(s.field(4), s.field(5), false, gga.longitude_deg)) {
    return bad_field(s, 4, "dddmm.mmmm and E/W");
  }
  std::optional<int> quality;
  if (!parse_optional_int(s.field(6), quality) || (quality && *quality > 8)) {
    return bad_field(s, 6, "a quality indicator 0-8");
  }
  gga.quality = static_cast<FixQuality>(quality.value_or(0));
  if (!parse_optional_int(s.field(7), gga.satellites_used))
    return bad_field(s, 7, "a satellite count");
  if (!parse_optional_number(s.field(8), gga.hdop))
    return bad_field(s, 8, "an HDOP");
  if (!parse_optional_number(s.field(9), gga.altitude_msl_m))
    return bad_field(s, 9, "an altitude");
  if (!unit_is(s.field(10), 'M'))
    return bad_field(s, 10, "'M'");
  if (!parse_optional_number(s.field(11), gga.geoid_separation_m)) {
    return bad_field(s, 11, "a geoid separation");
  }
  if (!unit_is(s.field(12), 'M'))
    return bad_field(s, 12, "'M'");
  if (!parse_optional_number(s.field(13), gga.dgps_age_s))
    return bad_field(s, 13, "a DGPS age");
  return gga;
}

Decoded<RmcSentence> decode_rmc(const NmeaSentence& s) {
  if (auto short_by = need_fields(s, 9))
    return *short_by;
  RmcSentence rmc;
  if (!parse_time_of_day_ms(s.field(1), rmc.time_of_day_ms))
    return bad_field(s, 1, "hhmmss.ss");
  const std::string_view status = s.field(2);
  if (status != "A" && status != "V")
    return bad_field(s, 2, "status A or V");
  rmc.valid = status == "A";
  if (!parse_coordinate(s.field(3), s.field(4), true, rmc.latitude_deg)) {
    return bad_field(s, 3, "ddmm.mmmm and N/S");
  }
  if (!parse_coordinate(s.field(5), s.field(6), false, rmc.longitude_deg)) {
    return bad_field(s, 5, "dddmm.mmmm and E/W");
  }
  std::optional<double> speed_knots;
  if (!parse_optional_number(s.field(7), speed_knots))
    return bad_field(s, 7, "a speed in knots");
  if (speed_knots)
    rmc.speed_m_s = *speed_knots * units::knot_m_s;
  if (!parse_optional_number(s.field(8), rmc.course_deg))
    return bad_field(s, 8, "a course");
  if (!parse_ddmmyy(s.field(9), rmc.date))
    return bad_field(s, 9, "a date ddmmyy");
  // Mode indicator (NMEA 2.3+), field 12.
  const std::string_view mode = s.field(12);
  if (mode.size() > 1)
    return bad_field(s, 12, "a mode indicator letter");
  if (mode.empty()) {
    rmc.quality = rmc.valid ? FixQuality::gps : FixQuality::none;
  } else {
    switch (mode[0]) {
      case 'A':
        rmc.quality = FixQuality::gps;
        break;
      case 'D':
        rmc.quality = FixQuality::dgps;
        break;
      case 'P':
        rmc.quality = FixQuality::pps;
        break;
      case 'R':
        rmc.quality = FixQuality::rtk;
        break;
      case 'F':
        rmc.quality = FixQuality::float_rtk;
        break;
      case 'E':
        rmc.quality = FixQuality::estimated;
        break;
      case 'M':
        rmc.quality = FixQuality::manual;
        break;
      case 'S':
        rmc.quality = FixQuality::simulation;
        break;
      case 'N':
        rmc.quality = FixQuality::none;
        break;
      default:
        return bad_field(s, 12, "a mode indicator A, D, P, R, F, E, M, S or N");
    }
    if (mode[0] == 'N')
      rmc.valid = false;
  }
  if (!rmc.valid)
    rmc.quality = FixQuality::none;
  return rmc;
}

Decoded<GsaSentence> decode_gsa(const NmeaSentence& s) {
  if (auto short_by = need_fields(s, 17))
    return *short_by;
  GsaSentence gsa;
  const std::string_view selection = s.field(1);
  if (!(selection.empty() || selection == "A" || selection == "M"))
    return bad_field(s, 1, "A or M");
  std::optional<int> mode;
  if (!parse_optional_int(s.field(2), mode) || (mode && (*mode < 1 || *mode > 3))) {
    return bad_field(s, 2, "a fix mode 1-3");
  }
  if (mode)
    gsa.mode = static_cast<FixMode>(*mode);
  for (std::size_t number = 3; number <= 14; ++number) {
    std::optional<int> id;
    if (!parse_optional_int(s.field(number), id))
      return bad_field(s, number, "a satellite id");
    if (id)
      ++gsa.satellites_used;
  }
  if (!parse_optional_number(s.field(15), gsa.pdop))
    return bad_field(s, 15, "a PDOP");
  if (!parse_optional_number(s.field(16), gsa.hdop))
    return bad_field(s, 16, "an HDOP");
  if (!parse_optional_number(s.field(17), gsa.vdop))
    return bad_field(s, 17, "a VDOP");
  return gsa;
}

Decoded<GsvSentence> decode_gsv(const NmeaSentence& s) {
  if (auto short_by = need_fields(s, 3))
    return *short_by;
  GsvSentence gsv;
  std::optional<int> count;
  std::optional<int> number;
  std::optional<int> in_view;
  if (!parse_optional_int(s.field(1), count) || !count || *count < 1) {
    return bad_field(s, 1, "a message count");
  }
  if (!parse_optional_int(s.field(2), number) || !number || *number < 1 || *number > *count) {
    return bad_field(s, 2, "a message number within the count");
  }
  if (!parse_optional_int(s.field(3), in_view) || !in_view) {
    return bad_field(s, 3, "a satellites-in-view count");
  }
  // Satellite blocks of 4 fields (id, elevation, azimuth, SNR); v4.10 adds a signal id.
  for (std::size_t field = 4; field + 3 <= s.field_count(); ++field) {
    std::optional<int> value;
    if (!parse_optional_int(s.field(field), value))
      return bad_field(s, field, "a satellite value");
  }
  gsv.message_count = *count;
  gsv.message_number = *number;
  gsv.satellites_in_view = *in_view;
  return gsv;
}

Decoded<ZdaSentence> decode_zda(const NmeaSentence& s) {
  if (auto short_by = need_fields(s, 4))
    return *short_by;
  ZdaSentence zda;
  if (!parse_time_of_day_ms(s.field(1), zda.time_of_day_ms))
    return bad_field(s, 1, "hhmmss.ss");
  std::optional<int> day;
  std::optional<int> month;
  std::optional<int> year;
  if (!parse_optional_int(s.field(2), day))
    return bad_field(s, 2, "a day");
  if (!parse_optional_int(s.field(3), month))
    return bad_field(s, 3, "a month");
  if (!parse_optional_int(s.field(4), year))
    return bad_field(s, 4, "a four-digit year");
  if (day && month && year) {
    const CivilDate date{.year = *year, .month = *month, .day = *day};
    if (!valid_civil_date(date))
      return bad_field(s, 2, "a valid day, month and year");
    zda.date = date;
  }
  return zda;
}

Decoded<GstSentence> decode_gst(const NmeaSentence& s) {
  if (auto short_by = need_fields(s, 8))
    return *short_by;
  GstSentence gst;
  if (!parse_time_of_day_ms(s.field(1), gst.time_of_day_ms))
    return bad_field(s, 1, "hhmmss.ss");
  std::optional<double>* outputs[] = {
      &gst.range_rms_m,      &gst.major_m,           &gst.minor_m,         &gst.orientation_deg,
      &gst.latitude_sigma_m, &gst.longitude_sigma_m, &gst.altitude_sigma_m};
  for (std::size_t i = 0; i < 7; ++i) {
    if (!parse_optional_number(s.field(i + 2), *outputs[i]))
      return bad_field(s, i + 2, "a number");
  }
  return gst;
}

}  // namespace rv::firmware::sensors
