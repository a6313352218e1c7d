#pragma once
// The sensors of `rigd --sim`: a simulated NMEA GNSS receiver (or a replayed receiver log) and
// a simulated Vaisala WXT, each a PtyStream behind a symlink in `dir`:
//   dir/gnss.tty  NMEA 0183, one epoch a second (open it at 4800 baud: meaningless on a pty)
//   dir/met.tty   WXT ASCII composite 0R0 every 5 s (open it at 19200 baud), or a replayed
//                 NMEA weather log, one epoch a second
// The daemon then reads them with the same SerialLineSource and parsers as a real rig.
// GNSS is simulated when the rig's sensors.gnss source is "sim" (its position is used), when
// a replay log is given, or with `simulate_all`; met when sensors.met source is "sim", a
// replay log is given, or with `simulate_all`.
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include <boost/asio/io_context.hpp>

#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/sensor_sim/nmea_receiver_sim.hpp"
#include "rv/firmware/sensor_sim/pty_stream.hpp"
#include "rv/firmware/sensor_sim/replay_file.hpp"
#include "rv/firmware/sensor_sim/utc_clock.hpp"
#include "rv/firmware/sensor_sim/wxt_station_sim.hpp"

namespace rv::firmware::sensor_sim {

inline constexpr unsigned kSimulatedGnssBaud = 4800;
inline constexpr unsigned kSimulatedMetBaud = 19200;

struct SimulatedSensorsOptions {
  bool simulate_all = false;  // both sensors, whatever the rig's sources say
  // Replay this receiver log on gnss.tty instead of generating NMEA.
  std::optional<std::filesystem::path> gnss_replay_log{};
  ReplayOptions gnss_replay{};
  // Replay this NMEA weather log (XDR, MDA, MWV, MTW sentences, e.g. gpsd's bundg_zeus_9) on
  // met.tty, one epoch a second, instead of the simulated WXT; rigd must then read met.tty
  // as an NMEA station (sensors.met source "nmea-serial").
  std::optional<std::filesystem::path> met_replay_log{};
  std::chrono::milliseconds met_replay_period{1000};  // one epoch group per tick
  // The receiver's position; default: the rig's sensors.gnss position.
  std::optional<SimulatedPosition> position{};
  std::chrono::milliseconds gnss_period{1000};
  std::chrono::milliseconds met_period{5000};
  NmeaReceiverSimOptions receiver{};
  // The weather model's latitude/longitude are replaced by the receiver's position when known.
  WxtStationSimOptions station{};
  UtcClock utc_clock{};                       // empty: CLOCK_REALTIME
  std::optional<DropWindow> gnss_drop_for{};  // make the devices vanish for a while
  std::optional<DropWindow> met_drop_for{};
};

struct SimulatedSensorPaths {
  std::optional<std::filesystem::path> gnss;  // dir/gnss.tty when GNSS is simulated
  std::optional<std::filesystem::path> met;   // dir/met.tty when met is simulated
};

class SimulatedSensors {
 public:
  SimulatedSensors(std::unique_ptr<PtyStream> gnss, std::unique_ptr<PtyStream> met);
  ~SimulatedSensors();  // stop()
  SimulatedSensors(const SimulatedSensors&) = delete;
  SimulatedSensors& operator=(const SimulatedSensors&) = delete;

  const SimulatedSensorPaths& paths() const noexcept { return paths_; }
  // The streams (null when that sensor is not simulated), for stats and vanish_for().
  PtyStream* gnss() noexcept { return gnss_.get(); }
  PtyStream* met() noexcept { return met_.get(); }
  // Closes both devices and removes their links; idempotent.
  void stop();

 private:
  std::unique_ptr<PtyStream> gnss_;
  std::unique_ptr<PtyStream> met_;
  SimulatedSensorPaths paths_;
};

// Creates `dir` if needed, the devices in it, and starts their schedules on `io`. Throws
// rv::Error naming the device or file (no position for a generated GNSS stream, an unreadable
// replay log, a pty that cannot be opened, a non-symlink file in the way).
std::unique_ptr<SimulatedSensors> start_simulated_sensors(boost::asio::io_context& io,
                                                          const RigConfig& config,
                                                          const std::filesystem::path& dir,
                                                          SimulatedSensorsOptions options = {});

}  // namespace rv::firmware::sensor_sim
