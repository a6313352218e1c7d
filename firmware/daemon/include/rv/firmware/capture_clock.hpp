#pragma once
// The UTC of a capture, with where it came from and how uncertain it is. Candidates, the
// smallest uncertainty wins:
//   gnss_pps      the system clock corrected by gpsd's latest PPS/TOFF offset (under 10 s
//                 old): the PPS edge is within ~1 µs of UTC; the offset's own precision
//                 (2^precision s) and the monotonic-to-realtime step add to it;
//   ntp           the system clock, when the kernel says it is synchronised (adjtimex(2):
//                 not TIME_ERROR); its uncertainty is the kernel's maxerror (µs), which
//                 chrony/ntpd maintain;
//   gnss          the latest NMEA fix's UTC plus the monotonic time since its first sentence
//                 arrived: receivers send an epoch's sentences up to ~0.5 s after the epoch
//                 (NMEA 0183 sets no bound), so 0.5 s standard uncertainty;
//   free_running  the system clock with nothing known about it: uncertainty unknown.
// Monotonic times here are CLOCK_MONOTONIC, the clock of the trigger edges on a rig and of
// every sensor sample.
#include <cstdint>
#include <optional>

#include "rv/firmware/capture_record.hpp"
#include "rv/firmware/sensors/sensor_records.hpp"

namespace rv::firmware {

struct ClockEvidence {
  std::int64_t now_monotonic_ns = 0;
  std::int64_t now_realtime_ns = 0;
  bool kernel_synchronised = false;  // adjtimex: not TIME_ERROR
  std::optional<std::int64_t> kernel_maxerror_ns{};
  std::optional<sensors::PpsSample> latest_pps{};  // gpsd PPS or TOFF
  std::optional<sensors::GnssFix> latest_fix{};    // the latest fix with a UTC time
};

// The clocks as they are now (adjtimex, CLOCK_MONOTONIC, CLOCK_REALTIME); the sensor
// evidence is filled in by the caller.
ClockEvidence read_system_clocks();

// UTC of the instant `monotonic_ns` (at most a few seconds before now).
StoreTime capture_time(std::int64_t monotonic_ns, const ClockEvidence& evidence);

inline constexpr std::int64_t kPpsMaxAgeNs = 10'000'000'000;
inline constexpr std::int64_t kNmeaTimeMaxAgeNs = 10'000'000'000;
inline constexpr std::int64_t kNmeaLatencyUncertaintyNs = 500'000'000;

}  // namespace rv::firmware
