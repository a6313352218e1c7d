#pragma once
// The rig's GNSS receiver and weather station inside rigd: for each, the line source the rig
// file names (gpsd, or a serial port speaking NMEA 0183 or the Vaisala WXT protocol; under
// --sim a simulated device on a pseudo-terminal, read through the same serial path), its
// parser, its state, and the samples not yet written to the session store.
//
// States (`rigctl sensors`, `rigctl status`):
//   absent        the rig file configures no such sensor
//   connecting    opening the device / connecting to gpsd
//   disconnected  the device went away or cannot be opened (the reason names it); retried
//   waiting       connected, nothing decoded yet
//   no-fix        GNSS only: the receiver talks but reports no position
//   stale         the newest sample is older than the staleness limit (default 10 s for
//                 GNSS, 120 s for met: a WXT sends its composite message every 5-60 s)
//   ok            a current sample
// Anything but ok and absent makes the rig "not ready" (the LED blinks), opens a gap in the
// session's sensor history, and flags the captures taken meanwhile; captures still proceed.
//
// Threading: start()/stop() and the sources run on the event loop; take_batch(), status()
// and the latest-value accessors may be called from any thread (the rig thread writes the
// batches into the session).
#include <boost/asio/io_context.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/sensor_history.hpp"
#include "rv/firmware/sensors/sensor_records.hpp"

namespace rv::firmware {

struct SensorHubOptions {
  // Devices for sources "sim" (the simulated receiver's and station's ptys).
  std::optional<std::filesystem::path> sim_gnss_device{};
  std::optional<std::filesystem::path> sim_met_device{};
  std::int64_t gnss_stale_ns = 10'000'000'000;
  std::int64_t met_stale_ns = 120'000'000'000;
};

// A gap opened or closed since the last batch.
struct GapChange {
  HistorySensor sensor = HistorySensor::gnss;
  bool opened = true;
  std::int64_t at_ns = 0;
  std::string reason{};
};

struct SensorBatch {
  std::vector<sensors::GnssFix> fixes{};
  std::vector<sensors::MetSample> met{};
  std::vector<sensors::PpsSample> offsets{};
  std::vector<GapChange> gaps{};
  bool empty() const noexcept {
    return fixes.empty() && met.empty() && offsets.empty() && gaps.empty();
  }
};

class SensorHub {
 public:
  SensorHub(boost::asio::io_context& io, const RigConfig& config, SensorHubOptions options = {});
  ~SensorHub();
  SensorHub(const SensorHub&) = delete;
  SensorHub& operator=(const SensorHub&) = delete;

  void start();
  void stop();

  // The samples decoded since the last call, and the gaps that opened or closed by `now_ns`
  // (CLOCK_MONOTONIC). `evaluate_gaps` false (the last batch, after stop()): samples only,
  // since a stopped source is not a sensor gap.
  SensorBatch take_batch(std::int64_t now_ns, bool evaluate_gaps = true);

  // {"gnss": {source, state, device, last_sample_age_s, latest {position, utm, mgrs},
  //  link {...}, parser {...}}, "met": {...}, "targets": [{name, range_m, azimuth_deg,
  //  east_m, north_m, up_m}] (once there is a fix)} for rigctl.
  nlohmann::json status(std::int64_t now_ns) const;
  // One sentence per sensor that is configured but not ok ("GNSS: no fix for 42 s").
  std::vector<std::string> problems(std::int64_t now_ns) const;
  // The state word of each sensor (see above).
  std::string state(HistorySensor sensor, std::int64_t now_ns) const;

  std::optional<sensors::GnssFix> latest_fix() const;        // the newest fix with a position
  std::optional<sensors::GnssFix> latest_timed_fix() const;  // the newest fix with a UTC date
  std::optional<sensors::PpsSample> latest_time_offset() const;

  struct Channel;  // one sensor: source, parser, state (sensor_hub.cpp)

 private:
  std::string state_locked(const Channel& channel, std::int64_t now_ns) const;

  mutable std::mutex mutex_;
  std::unique_ptr<Channel> gnss_;
  std::unique_ptr<Channel> met_;
  SensorBatch pending_;
  std::optional<sensors::GnssFix> latest_fix_;
  std::optional<sensors::GnssFix> latest_timed_fix_;
  std::optional<sensors::PpsSample> latest_offset_;
  std::vector<TargetPoint> targets_;
  SensorHubOptions options_;
};

}  // namespace rv::firmware
