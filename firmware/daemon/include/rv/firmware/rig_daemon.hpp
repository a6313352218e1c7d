#pragma once
// rigd itself: the drivers the rig file (or --sim) asks for, a new session in the session
// store, the rig thread (RigWorker: trigger watch and captures), the control socket and the
// signals, on one Boost.Asio event loop. Startup in dependency order (GPIO, cameras,
// session, rig thread, socket), shutdown in reverse.
//
// Every command is validated on the event loop and run on the rig thread, which owns the
// GPIO, the cameras and the Session; the reply is posted back. A fire is answered only after
// finish_capture, i.e. once the capture is durable.
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rv/firmware/control_protocol.hpp"
#include "rv/firmware/control_server.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/rig_indicators.hpp"
#include "rv/firmware/sensor_history_writer.hpp"
#include "rv/firmware/sensor_hub.hpp"
#include "rv/firmware/service_notifier.hpp"
#include "rv/firmware/session_startup.hpp"
#include "rv/firmware/sim_camera.hpp"

namespace rv::firmware {

class RigGpio;
class CameraDevice;
class Session;
class CaptureCoordinator;
class RigWorker;
class FileSystem;

struct DaemonOptions {
  bool simulate = false;                                // --sim: every driver simulated
  std::optional<std::filesystem::path> sim_raws{};      // --sim-raws: a virtual-rig run
  std::optional<std::filesystem::path> session_root{};  // --session-root: else the rig file's
  std::optional<std::filesystem::path> socket{};        // else [control] socket (tests)
  std::string session_name{};                           // empty: RIGID-YYYYMMDDTHHMMSSZ
  bool new_session = false;           // --new-session: never resume an interrupted session
  FileSystem* file_system = nullptr;  // the store's I/O seam (tests); null: real
  // --sim-fault CAMERA=KIND: a simulated camera that misbehaves (training, tests).
  std::vector<std::pair<std::string, SimCameraFault>> sim_faults{};
  double indicator_time_scale = 1.0;  // tests shorten the LED/buzzer patterns
  // Devices of the simulated GNSS receiver and met station (--sim: rigd_main starts them on
  // pseudo-terminals); without them a "sim" sensor is reported absent.
  std::optional<std::filesystem::path> sim_gnss_device{};
  std::optional<std::filesystem::path> sim_met_device{};
  std::int64_t sensor_flush_ns = 1'000'000'000;  // samples into the store this often
  bool handle_signals = true;                    // SIGTERM/SIGINT stop the daemon
  std::uint64_t sim_seed = 1;
  // Called at each step of the stop, in order, with the step's name (kShutdownSteps): the
  // fault campaign delivers signals and kills there (tests only; rigd leaves it empty).
  std::function<void(std::string_view step)> shutdown_step_hook{};
};

// The steps of a stop, in the order rigd takes them (RigDaemon::stop_on_loop, then run()).
inline constexpr std::array<std::string_view, 9> kShutdownSteps = {
    "stop requested",        "event loop finished", "rig thread stopped",
    "control socket closed", "sensors stopped",     "last sensor samples stored",
    "captures settled",      "indicators off",      "stop recorded"};

class RigDaemon {
 public:
  // Opens the drivers, creates the session, binds the socket. Throws rv::Error naming what
  // could not be opened.
  RigDaemon(RigConfig config, DaemonOptions options);
  ~RigDaemon();
  RigDaemon(const RigDaemon&) = delete;
  RigDaemon& operator=(const RigDaemon&) = delete;

  // Runs the event loop until shutdown (command or signal). Call once.
  void run();
  // Asks the daemon to stop; callable from any thread.
  void request_stop();

  const std::filesystem::path& socket_path() const noexcept;
  std::filesystem::path session_directory() const;
  bool resumed_session() const noexcept { return resumed_; }

 private:
  void handle(const ControlRequest& request, ControlServer::Responder respond);
  nlohmann::json answer(const ControlRequest& request);  // on the rig thread
  nlohmann::json status_fields();
  nlohmann::json cameras_fields() const;
  nlohmann::json sensors_fields() const;
  nlohmann::json captures_fields(std::optional<std::size_t> limit) const;
  nlohmann::json fire_fields(std::int64_t requested_ns);
  // Sentences saying why the rig is not ready; empty when it is (rig thread). `space` is
  // the free-space check of the next capture, made by the caller.
  std::vector<std::string> not_ready_reasons(const SpaceCheck& space);
  SpaceCheck next_capture_space();
  void update_readiness();              // rig thread: LED rest state and systemd STATUS
  std::string last_status_;             // io thread: the STATUS last sent
  void signal(IndicatorSignal signal);  // from the rig thread, played on the event loop
  void watchdog_tick();                 // event loop
  void sensor_tick();                   // event loop: the hub's batch to the rig thread
  void store_sensor_batch(const SensorBatch& batch);  // rig thread
  // Rig thread, after the fire sequence: the sensors at the capture, recorded; its flags.
  std::vector<std::string> record_capture_sensors(CaptureId id);
  void stop_on_loop();
  void shutdown_step(std::string_view step);  // logs it and calls the options' hook

  RigConfig config_;
  DaemonOptions options_;
  boost::asio::io_context io_;
  std::unique_ptr<RigGpio> gpio_;
  std::vector<std::unique_ptr<CameraDevice>> cameras_;
  std::vector<SimCamera*> sim_cameras_;  // the same objects, when simulated
  std::unique_ptr<SessionRootLock> root_lock_;
  std::unique_ptr<Session> session_;
  bool resumed_ = false;
  std::unique_ptr<CaptureCoordinator> coordinator_;
  std::optional<std::string> last_refusal_;
  // The sensor history's way into the store, holding what a full disk refuses (rig thread).
  std::unique_ptr<HistoryStore> history_store_;
  std::unique_ptr<SensorHistoryWriter> history_;
  std::unique_ptr<RigWorker> worker_;
  std::filesystem::path socket_path_;
  std::unique_ptr<ControlServer> server_;
  boost::asio::signal_set signals_;
  ServiceNotifier notifier_;
  boost::asio::steady_timer watchdog_timer_;
  bool heartbeat_returned_ = true;
  std::unique_ptr<RigIndicators> indicators_;
  std::unique_ptr<SensorHub> sensors_;
  boost::asio::steady_timer sensor_timer_;
  StoreTime pending_capture_time_{};  // the capture being fired, on CLOCK_MONOTONIC
  bool stopped_ = false;
};

}  // namespace rv::firmware
