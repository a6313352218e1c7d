#pragma once
// A simulated NMEA 0183 GNSS receiver standing still at a configured position: one epoch of
// sentences per call, for the UTC time given (rigd --sim calls it once a second with the
// system clock's second). Each epoch is, in this order (NMEA 0183 v4.11 field layouts):
//   GGA  time, position, quality 1 (GPS), 8-11 satellites used, HDOP ~0.9, MSL, separation
//   GSA  A, 3 (3D), the used satellites' ids, PDOP, HDOP, VDOP
//   GSV  12 GPS satellites in view, 3 sentences of 4 (elevation, azimuth, SNR)
//   RMC  time, A, position, speed (knots) and course from the jitter, date ddmmyy, mode A
//   ZDA  time, day, month, year, local zone 00,00
//   GST  range RMS, error ellipse, latitude/longitude/height 1-sigma (1-3 m)
// with the configured talker (GN or GP; GSV always GP, as the satellites are GPS). The
// position wanders by seeded, time-correlated noise (~1 m) so the stream is not constant.
// The geoid separation is a made-up constant (option), not a geoid model: MSL = ellipsoidal
// height - separation. Lines have no line ending; PtyStream appends CR LF.
#include <cstdint>
#include <string>
#include <vector>

#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/sensor_sim/sim_random.hpp"

namespace rv::firmware::sensor_sim {

struct NmeaReceiverSimOptions {
  std::string talker = "GN";          // "GN" (multi-GNSS) or "GP"
  double geoid_separation_m = -34.0;  // made up; near the EGM96 value of the Great Lakes
  double horizontal_jitter_m = 1.0;   // 1-sigma per axis (north, east)
  double vertical_jitter_m = 1.5;     // 1-sigma
  double jitter_time_constant_s = 30.0;
  double hdop = 0.9;  // nominal; varies by +-0.1
  std::uint64_t seed = 20240601;

  std::string validate() const;  // empty if valid, else what is wrong
};

// What the last epoch reported (the truth a test compares the parsed fix with).
struct ReceiverEpoch {
  std::int64_t utc_unix_ms = 0;
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double ellipsoidal_height_m = 0.0;
  double altitude_msl_m = 0.0;
  int satellites_used = 0;
  int satellites_in_view = 0;
  double hdop = 0.0;
};

class NmeaReceiverSim {
 public:
  // Throws rv::Error if the options or the position are invalid.
  explicit NmeaReceiverSim(SimulatedPosition position, NmeaReceiverSimOptions options = {});

  // The sentences of the epoch at `utc_unix_ms` (the receiver reports it to the centisecond;
  // pass a whole second for a 1 Hz receiver).
  std::vector<std::string> epoch(std::int64_t utc_unix_ms);

  const ReceiverEpoch& last_epoch() const noexcept { return last_; }
  const SimulatedPosition& position() const noexcept { return position_; }

 private:
  SimulatedPosition position_;
  NmeaReceiverSimOptions options_;
  SimRandom random_;
  GaussMarkov north_m_;
  GaussMarkov east_m_;
  GaussMarkov up_m_;
  ReceiverEpoch last_{};
  bool has_last_ = false;
  double last_north_m_ = 0.0;
  double last_east_m_ = 0.0;
};

}  // namespace rv::firmware::sensor_sim
