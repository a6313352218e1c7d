#include "rv/firmware/sensor_sim/nmea_receiver_sim.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "rv/core/error.hpp"
#include "rv/firmware/sensor_sim/nmea_format.hpp"
#include "rv/firmware/sensor_sim/utc_clock.hpp"

namespace rv::firmware::sensor_sim {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kEarthRadiusM = 6'371'000.0;  // mean radius: enough to turn noise into degrees
constexpr double kKnotM_s = 1852.0 / 3600.0;
constexpr double kGpsOrbitS = 43'082.0;  // half a sidereal day

// A made-up sky: PRN, elevation and azimuth at t = 0; they drift with the GPS orbit period.
struct SkySatellite {
  int prn;
  double elevation_deg;
  double azimuth_deg;
};
constexpr std::array<SkySatellite, 12> kSky{{{2, 71, 207},
                                             {5, 58, 95},
                                             {6, 48, 347},
                                             {9, 41, 132},
                                             {12, 36, 11},
                                             {13, 32, 69},
                                             {15, 27, 293},
                                             {17, 22, 304},
                                             {19, 18, 160},
                                             {20, 14, 240},
                                             {24, 10, 40},
                                             {25, 7, 186}}};

std::string padded(int value, int width) {
  std::string text = std::to_string(value);
  if (static_cast<int>(text.size()) < width)
    text.insert(0, static_cast<std::size_t>(width) - text.size(), '0');
  return text;
}

}  // namespace

std::string NmeaReceiverSimOptions::validate() const {
  if (talker != "GN" && talker != "GP")
    return "talker must be GN or GP, got '" + talker + "'";
  if (!(std::fabs(geoid_separation_m) < 200.0))
    return "geoid_separation_m must be within +-200 m, got " + std::to_string(geoid_separation_m);
  if (!(horizontal_jitter_m >= 0.0) || !(vertical_jitter_m >= 0.0))
    return "jitter must be >= 0 m";
  if (!(jitter_time_constant_s >= 0.0))
    return "jitter_time_constant_s must be >= 0";
  if (!(hdop >= 0.5 && hdop <= 20.0))
    return "hdop must be within 0.5..20";
  return {};
}

NmeaReceiverSim::NmeaReceiverSim(SimulatedPosition position, NmeaReceiverSimOptions options)
    : position_(position),
      options_(std::move(options)),
      random_(options_.seed),
      north_m_(options_.horizontal_jitter_m, options_.jitter_time_constant_s),
      east_m_(options_.horizontal_jitter_m, options_.jitter_time_constant_s),
      up_m_(options_.vertical_jitter_m, options_.jitter_time_constant_s) {
  if (const std::string problem = options_.validate(); !problem.empty())
    throw rv::Error("simulated GNSS receiver: " + problem);
  if (!(std::fabs(position.latitude_deg) <= 89.0) ||
      !(std::fabs(position.longitude_deg) <= 180.0) || !std::isfinite(position.height_m))
    throw rv::Error(
        "simulated GNSS receiver: position must have |latitude| <= 89 deg and "
        "|longitude| <= 180 deg, got " +
        std::to_string(position.latitude_deg) + ", " + std::to_string(position.longitude_deg));
}

std::vector<std::string> NmeaReceiverSim::epoch(std::int64_t utc_unix_ms) {
  const double dt_s =
      has_last_ ? static_cast<double>(utc_unix_ms - last_.utc_unix_ms) / 1000.0 : 1.0;
  const double north = north_m_.step(random_, dt_s);
  const double east = east_m_.step(random_, dt_s);
  const double up = up_m_.step(random_, dt_s);
  const double cos_lat = std::cos(position_.latitude_deg * kPi / 180.0);
  const double latitude = position_.latitude_deg + north / kEarthRadiusM * 180.0 / kPi;
  double longitude = position_.longitude_deg + east / (kEarthRadiusM * cos_lat) * 180.0 / kPi;
  if (longitude > 180.0)
    longitude -= 360.0;
  if (longitude < -180.0)
    longitude += 360.0;
  const double height = position_.height_m + up;
  const double msl = height - options_.geoid_separation_m;

  // Apparent motion from the jitter, as a stationary receiver reports it.
  double speed_m_s = 0.0;
  double course_deg = 0.0;
  if (has_last_ && dt_s > 0.0) {
    const double dn = north - last_north_m_;
    const double de = east - last_east_m_;
    speed_m_s = std::hypot(dn, de) / dt_s;
    course_deg = std::fmod(std::atan2(de, dn) * 180.0 / kPi + 360.0, 360.0);
  }

  const double t_s = static_cast<double>(utc_unix_ms) / 1000.0;
  const double hdop = options_.hdop + 0.1 * std::sin(2.0 * kPi * t_s / 900.0);
  const double vdop = 1.45 * hdop;
  const double pdop = std::hypot(hdop, vdop);
  const int used = std::clamp(
      static_cast<int>(std::lround(9.5 + 1.5 * std::sin(2.0 * kPi * t_s / 1800.0))), 8, 11);

  // The sky now: satellites sorted by elevation, the highest `used` in the solution.
  struct InView {
    int prn;
    int elevation;
    int azimuth;
    int snr;
  };
  std::vector<InView> sky;
  for (std::size_t i = 0; i < kSky.size(); ++i) {
    const double phase = 2.0 * kPi * t_s / kGpsOrbitS + static_cast<double>(i);
    const double elevation = std::clamp(kSky[i].elevation_deg + 4.0 * std::sin(phase), 1.0, 89.0);
    const double azimuth = std::fmod(kSky[i].azimuth_deg + 360.0 * t_s / kGpsOrbitS, 360.0);
    const double snr = std::clamp(20.0 + 0.3 * elevation + random_.gaussian(1.0), 10.0, 50.0);
    sky.push_back({kSky[i].prn, static_cast<int>(std::lround(elevation)),
                   static_cast<int>(std::lround(azimuth)) % 360,
                   static_cast<int>(std::lround(snr))});
  }
  std::vector<InView> by_elevation = sky;
  std::stable_sort(by_elevation.begin(), by_elevation.end(),
                   [](const InView& a, const InView& b) { return a.elevation > b.elevation; });

  const std::string& talker = options_.talker;
  const std::string time = nmea_time(utc_unix_ms);
  const NmeaCoordinate lat = nmea_latitude(latitude);
  const NmeaCoordinate lon = nmea_longitude(longitude);
  std::vector<std::string> lines;

  // GGA: time, lat, N/S, lon, E/W, quality, used, HDOP, MSL, M, separation, M, age, station.
  lines.push_back(nmea_sentence(
      talker, "GGA",
      {time, lat.value, lat.hemisphere, lon.value, lon.hemisphere, "1", padded(used, 2),
       fixed(hdop, 1), fixed(msl, 1), "M", fixed(options_.geoid_separation_m, 1), "M", "", ""}));
  // GSA: selection mode, fix mode, 12 id slots, PDOP, HDOP, VDOP.
  std::vector<std::string> gsa{"A", "3"};
  for (int slot = 0; slot < 12; ++slot)
    gsa.push_back(slot < used ? padded(by_elevation[static_cast<std::size_t>(slot)].prn, 2) : "");
  gsa.push_back(fixed(pdop, 1));
  gsa.push_back(fixed(hdop, 1));
  gsa.push_back(fixed(vdop, 1));
  lines.push_back(nmea_sentence(talker, "GSA", gsa));
  // GSV: sentence count, number, satellites in view, then 4 x (PRN, elevation, azimuth, SNR).
  const int in_view = static_cast<int>(sky.size());
  const int sentences = (in_view + 3) / 4;
  for (int n = 0; n < sentences; ++n) {
    std::vector<std::string> gsv{std::to_string(sentences), std::to_string(n + 1),
                                 padded(in_view, 2)};
    for (int k = n * 4; k < std::min(in_view, n * 4 + 4); ++k) {
      const InView& s = sky[static_cast<std::size_t>(k)];
      gsv.push_back(padded(s.prn, 2));
      gsv.push_back(padded(s.elevation, 2));
      gsv.push_back(padded(s.azimuth, 3));
      gsv.push_back(padded(s.snr, 2));
    }
    lines.push_back(nmea_sentence("GP", "GSV", gsv));
  }
  // RMC: time, status, lat, N/S, lon, E/W, speed (knots), course (true), date, magnetic
  // variation, its direction, mode indicator (NMEA 2.3).
  lines.push_back(nmea_sentence(
      talker, "RMC",
      {time, "A", lat.value, lat.hemisphere, lon.value, lon.hemisphere,
       fixed(speed_m_s / kKnotM_s, 2), fixed(course_deg, 1), nmea_date(utc_unix_ms), "", "", "A"}));
  // ZDA: time, day, month, year, local zone hours, minutes.
  const UtcBreakdown utc = utc_breakdown(utc_unix_ms);
  lines.push_back(nmea_sentence(
      talker, "ZDA",
      {time, padded(utc.day, 2), padded(utc.month, 2), padded(utc.year, 4), "00", "00"}));
  // GST: time, range RMS, semi-major, semi-minor, orientation, lat, lon, height 1-sigma (m).
  const double lat_sigma = 1.4 * hdop;
  const double lon_sigma = 1.1 * hdop;
  const double alt_sigma = 2.4 * hdop;
  lines.push_back(nmea_sentence(
      talker, "GST",
      {time, fixed(1.6 * hdop, 1), fixed(1.05 * lat_sigma, 1), fixed(0.95 * lon_sigma, 1), "8.0",
       fixed(lat_sigma, 1), fixed(lon_sigma, 1), fixed(alt_sigma, 1)}));

  last_ = {.utc_unix_ms = utc_unix_ms,
           .latitude_deg = latitude,
           .longitude_deg = longitude,
           .ellipsoidal_height_m = height,
           .altitude_msl_m = msl,
           .satellites_used = used,
           .satellites_in_view = in_view,
           .hdop = hdop};
  has_last_ = true;
  last_north_m_ = north;
  last_east_m_ = east;
  return lines;
}

}  // namespace rv::firmware::sensor_sim
