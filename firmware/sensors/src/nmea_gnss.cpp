#include "rv/firmware/sensors/nmea_gnss.hpp"

#include "rv/firmware/sensors/utc_time.hpp"

namespace rv::firmware::sensors {
namespace {

constexpr std::int32_t half_day_ms = 12 * 3'600'000;

// Returns the decoded sentence, or nullptr with the rejection stored in `result`. Takes only
// lvalues: a pointer into a temporary variant would dangle.
template <typename T>
const T* decoded_or(const Decoded<T>&& decoded, DecodeResult& result) = delete;
template <typename T>
const T* decoded_or(const Decoded<T>& decoded, DecodeResult& result) {
  if (const auto* rejection = std::get_if<Rejection>(&decoded)) {
    result.rejection = *rejection;
    return nullptr;
  }
  return &std::get<T>(decoded);
}

}  // namespace

bool is_nmea_gnss_type(std::string_view type) noexcept {
  return type == "GGA" || type == "RMC" || type == "GSA" || type == "GSV" || type == "ZDA" ||
         type == "GST";
}

NmeaGnssAccumulator::Epoch* NmeaGnssAccumulator::epoch_for(
    std::optional<std::int32_t> time_of_day_ms, unsigned type_bit, std::int64_t monotonic_ns,
    const std::string& talker) {
  if (open_ && time_of_day_ms && open_->time_of_day_ms &&
      *open_->time_of_day_ms != *time_of_day_ms) {
    emit(*open_);
    open_.reset();
  }
  if (!open_) {
    if (emitted_any_ && time_of_day_ms && last_emitted_time_of_day_ms_ == time_of_day_ms) {
      ++late_sentences_;
      learned_cycle_ |= type_bit;
      return nullptr;
    }
    open_.emplace();
    open_->fix.monotonic_ns = monotonic_ns;
    open_->fix.source = SensorSource::nmea;
    open_->fix.talker = talker;
  }
  if (!open_->time_of_day_ms)
    open_->time_of_day_ms = time_of_day_ms;
  open_->types |= type_bit;
  return &*open_;
}

void NmeaGnssAccumulator::after_merge(Epoch& epoch) {
  if (learned_cycle_ != 0 && (epoch.types & learned_cycle_) == learned_cycle_) {
    emit(epoch);
    open_.reset();
  }
}

void NmeaGnssAccumulator::emit(Epoch& epoch) {
  GnssFix& fix = epoch.fix;
  const std::int64_t now_ns = fix.monotonic_ns;
  if (gsa_ && now_ns - gsa_monotonic_ns_ <= constellation_max_age_ns) {
    if (!fix.mode)
      fix.mode = gsa_->mode;
    if (!fix.pdop)
      fix.pdop = gsa_->pdop;
    if (!fix.hdop)
      fix.hdop = gsa_->hdop;
    if (!fix.vdop)
      fix.vdop = gsa_->vdop;
    if (!fix.satellites_used && gsa_used_since_fix_ > 0)
      fix.satellites_used = gsa_used_since_fix_;
  }
  int in_view = 0;
  bool any_in_view = false;
  for (const auto& [talker, entry] : in_view_by_talker_) {
    if (now_ns - entry.monotonic_ns <= constellation_max_age_ns) {
      in_view += entry.count;
      any_in_view = true;
    }
  }
  if (any_in_view)
    fix.satellites_in_view = in_view;

  if (epoch.time_of_day_ms) {
    fix.utc_time_of_day_ms = epoch.time_of_day_ms;
    if (epoch.date) {
      last_date_ = epoch.date;
      last_date_time_of_day_ms_ = *epoch.time_of_day_ms;
      fix.utc_unix_ms = unix_ms_from_utc(*epoch.date, *epoch.time_of_day_ms);
    } else if (last_date_) {
      if (*epoch.time_of_day_ms < last_date_time_of_day_ms_ - half_day_ms) {
        last_date_ = civil_from_days(days_from_civil(*last_date_) + 1);  // midnight passed
      }
      last_date_time_of_day_ms_ = *epoch.time_of_day_ms;
      fix.utc_unix_ms = unix_ms_from_utc(*last_date_, *epoch.time_of_day_ms);
    }
  }
  if (fix.altitude_msl_m && fix.geoid_separation_m) {
    fix.ellipsoidal_height_m = *fix.altitude_msl_m + *fix.geoid_separation_m;
  }

  learned_cycle_ = epoch.types;
  last_emitted_time_of_day_ms_ = epoch.time_of_day_ms;
  emitted_any_ = true;
  gsa_used_since_fix_ = 0;
  ++fixes_emitted_;
  if (sink_)
    sink_(fix);
}

void NmeaGnssAccumulator::flush() {
  if (open_) {
    emit(*open_);
    open_.reset();
  }
}

DecodeResult NmeaGnssAccumulator::consume(const NmeaSentence& sentence, std::int64_t monotonic_ns) {
  DecodeResult result;
  const std::string talker(sentence.talker);
  const std::string_view type = sentence.type;

  if (type == "GGA") {
    const auto decoded = decode_gga(sentence);
    const auto* gga = decoded_or(decoded, result);
    if (!gga)
      return result;
    Epoch* epoch = epoch_for(gga->time_of_day_ms, gga_bit, monotonic_ns, talker);
    if (!epoch)
      return result;
    GnssFix& fix = epoch->fix;
    fix.quality = gga->quality;
    if (gga->quality != FixQuality::none) {
      fix.latitude_deg = gga->latitude_deg;
      fix.longitude_deg = gga->longitude_deg;
      fix.altitude_msl_m = gga->altitude_msl_m;
      epoch->position_from_gga = gga->latitude_deg.has_value();
      fix.talker = talker;
    } else if (gga->latitude_deg || gga->altitude_msl_m) {
      ++result.invalid_values;  // a position with quality 0 is stale
    }
    fix.geoid_separation_m = gga->geoid_separation_m;
    fix.satellites_used = gga->satellites_used;
    if (gga->hdop)
      fix.hdop = gga->hdop;
    fix.dgps_age_s = gga->dgps_age_s;
    after_merge(*epoch);
  } else if (type == "RMC") {
    const auto decoded = decode_rmc(sentence);
    const auto* rmc = decoded_or(decoded, result);
    if (!rmc)
      return result;
    Epoch* epoch = epoch_for(rmc->time_of_day_ms, rmc_bit, monotonic_ns, talker);
    if (!epoch)
      return result;
    GnssFix& fix = epoch->fix;
    if (rmc->date)
      epoch->date = rmc->date;
    if (rmc->valid) {
      if (!epoch->position_from_gga) {
        fix.latitude_deg = rmc->latitude_deg;
        fix.longitude_deg = rmc->longitude_deg;
      }
      fix.speed_m_s = rmc->speed_m_s;
      fix.course_deg = rmc->course_deg;
    } else if (rmc->latitude_deg || rmc->speed_m_s) {
      ++result.invalid_values;
    }
    if (!fix.quality)
      fix.quality = rmc->quality;
    after_merge(*epoch);
  } else if (type == "ZDA") {
    const auto decoded = decode_zda(sentence);
    const auto* zda = decoded_or(decoded, result);
    if (!zda)
      return result;
    Epoch* epoch = epoch_for(zda->time_of_day_ms, zda_bit, monotonic_ns, talker);
    if (!epoch)
      return result;
    if (zda->date)
      epoch->date = zda->date;
    after_merge(*epoch);
  } else if (type == "GST") {
    const auto decoded = decode_gst(sentence);
    const auto* gst = decoded_or(decoded, result);
    if (!gst)
      return result;
    Epoch* epoch = epoch_for(gst->time_of_day_ms, gst_bit, monotonic_ns, talker);
    if (!epoch)
      return result;
    GnssFix& fix = epoch->fix;
    fix.range_rms_m = gst->range_rms_m;
    fix.error_ellipse_major_m = gst->major_m;
    fix.error_ellipse_minor_m = gst->minor_m;
    fix.error_ellipse_orientation_deg = gst->orientation_deg;
    fix.latitude_sigma_m = gst->latitude_sigma_m;
    fix.longitude_sigma_m = gst->longitude_sigma_m;
    fix.altitude_sigma_m = gst->altitude_sigma_m;
    after_merge(*epoch);
  } else if (type == "GSA") {
    const auto decoded = decode_gsa(sentence);
    const auto* gsa = decoded_or(decoded, result);
    if (!gsa)
      return result;
    gsa_ = *gsa;
    gsa_monotonic_ns_ = monotonic_ns;
    gsa_used_since_fix_ += gsa->satellites_used;  // GN receivers send one GSA per system
  } else if (type == "GSV") {
    const auto decoded = decode_gsv(sentence);
    const auto* gsv = decoded_or(decoded, result);
    if (!gsv)
      return result;
    if (in_view_by_talker_.size() < 16 || in_view_by_talker_.count(talker) != 0) {
      in_view_by_talker_[talker] =
          InView{.count = gsv->satellites_in_view, .monotonic_ns = monotonic_ns};
    }
  } else {
    result.rejection = Rejection{.reason = RejectReason::bad_framing,
                                 .field = 0,
                                 .detail = "not a GNSS sentence: " + std::string(type)};
  }
  return result;
}

}  // namespace rv::firmware::sensors
