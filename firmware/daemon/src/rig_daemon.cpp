#include "rv/firmware/rig_daemon.hpp"

#include <boost/asio/post.hpp>

#include <algorithm>
#include <csignal>
#include <ctime>
#include <exception>
#include <utility>

#include <spdlog/spdlog.h>

#include "rv/core/error.hpp"
#include "rv/firmware/capture_clock.hpp"
#include "rv/firmware/capture_coordinator.hpp"
#include "rv/firmware/card_camera.hpp"
#include "rv/firmware/gphoto2_camera.hpp"
#include "rv/firmware/make_rig_gpio.hpp"
#include "rv/firmware/raw_source.hpp"
#include "rv/firmware/rig_worker.hpp"
#include "rv/firmware/session.hpp"
#include "rv/firmware/sim_camera.hpp"
#include "rv/firmware/simulated_rig_gpio.hpp"
#include "rv/firmware/transport/line_source.hpp"

namespace rv::firmware {

namespace {

// The session store as the sensor history writer's destination.
class SessionHistoryStoreImpl final : public HistoryStore {
 public:
  explicit SessionHistoryStoreImpl(Session& session) : session_(&session) {}
  void record_gnss(const std::vector<sensors::GnssFix>& fixes) override {
    session_->record_gnss(fixes);
  }
  void record_met(const std::vector<sensors::MetSample>& samples) override {
    session_->record_met(samples);
  }
  void record_time_offsets(const std::vector<sensors::PpsSample>& samples) override {
    session_->record_time_offsets(samples);
  }
  void open_gap(HistorySensor sensor, std::int64_t at_ns, std::string_view reason) override {
    session_->open_gap(sensor, at_ns, reason);
  }
  void close_gap(HistorySensor sensor, std::int64_t at_ns) override {
    session_->close_gap(sensor, at_ns);
  }
  void record_gap(HistorySensor sensor, std::int64_t start_ns, std::int64_t end_ns,
                  std::string_view reason) override {
    session_->record_gap(sensor, start_ns, end_ns, reason);
  }

 private:
  Session* session_;
};

std::string default_session_name(const RigConfig& config) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  return config.id + "-" + stamp;
}

nlohmann::json startup_json(const SessionStartup& startup) {
  nlohmann::json interrupted = nlohmann::json::array();
  for (const auto& found : startup.interrupted) {
    interrupted.push_back(
        {{"session", found.name},
         {"resumed", found.resumed},
         {"completed", found.recovery.completed},
         {"incomplete", found.recovery.incomplete},
         {"removed_temporary_files", found.recovery.removed_temporary_files.size()},
         {"notes", found.recovery.notes}});
  }
  return {{"resumed", startup.resumed},
          {"interrupted_sessions", std::move(interrupted)},
          {"unreadable_sessions", startup.unreadable},
          {"removed_half_built_sessions", startup.removed_temporaries}};
}

}  // namespace

RigDaemon::RigDaemon(RigConfig config, DaemonOptions options)
    : config_(std::move(config)),
      options_(std::move(options)),
      signals_(io_),
      watchdog_timer_(io_),
      sensor_timer_(io_) {
  // 0. Whatever would refuse this start later is checked first, before any device is opened or
  // any session created or resumed (issue 22: a refused start left a session behind).
  const std::string rig_file = config_.source_file.string();
  if (!options_.simulate && config_.gnss.source == GnssSource::sim && !options_.sim_gnss_device)
    throw Error(
        {.file = rig_file,
         .field = "sensors.gnss.source",
         .expected = "a real receiver (nmea_serial, gpsd) or none; \"sim\" needs rigd --sim",
         .got = "sim"},
        "a simulated GNSS receiver needs rigd --sim");
  if (!options_.simulate && config_.met.source == MetSource::sim && !options_.sim_met_device)
    throw Error(
        {.file = rig_file,
         .field = "sensors.met.source",
         .expected = "a real station (wxt_serial, nmea_serial) or none; \"sim\" needs rigd --sim",
         .got = "sim"},
        "a simulated weather station needs rigd --sim");
  check_control_socket_available(io_, {options_.socket ? *options_.socket : config_.control.socket,
                                       config_.control.mode, config_.control.group});

  // 1. GPIO. --sim: the simulated driver whatever the rig file says.
  if (options_.simulate) {
    SimulatedGpioOptions sim;
    sim.seed = options_.sim_seed;
    gpio_ = std::make_unique<SimulatedRigGpio>(config_, sim);
  } else {
    gpio_ = make_rig_gpio(config_);
  }
  const bool simulated_time = dynamic_cast<SimulatedRigGpio*>(gpio_.get()) != nullptr;

  // 2. Cameras, in the rig file's order.
  std::shared_ptr<RawSource> raws;
  for (const auto& camera : config_.cameras) {
    if (camera.driver == CameraDriver::card) {
      // Fired by its lines, never downloaded, with or without --sim: there is nothing to
      // simulate (the simulated GPIO answers its release with a sync edge like any other).
      sim_cameras_.push_back(nullptr);
      cameras_.push_back(std::make_unique<CardCamera>(camera));
    } else if (options_.simulate || camera.driver == CameraDriver::sim) {
      if (!raws) {
        if (options_.sim_raws)
          raws = std::make_shared<VirtualRigRawSource>(*options_.sim_raws);
        else
          raws = std::make_shared<SyntheticRawSource>();
      }
      SimCameraOptions sim;
      sim.seed = options_.sim_seed;
      for (const auto& [camera_id, fault] : options_.sim_faults)
        if (camera_id == camera.id)
          sim.fault = fault;
      auto device = std::make_unique<SimCamera>(camera, raws, sim);
      sim_cameras_.push_back(device.get());
      cameras_.push_back(std::move(device));
    } else {
      auto device = GphotoCamera::open(camera);
      device->configure(CameraSettings{});
      sim_cameras_.push_back(nullptr);
      cameras_.push_back(std::move(device));
    }
  }
  if (simulated_time && !options_.simulate) {
    // A simulated GPIO with real cameras would mix clocks; the rig file's validation allows
    // it, rigd does not.
    for (std::size_t i = 0; i < sim_cameras_.size(); ++i)
      if (sim_cameras_[i] == nullptr && !cameras_[i]->leaves_images_on_card())
        throw Error("rig '" + config_.id +
                    "': a simulated GPIO driver needs simulated cameras "
                    "(use --sim, or driver = \"sim\" for every camera)");
  }

  for (const auto& sim_fault : options_.sim_faults) {
    const std::string& camera_id =
        sim_fault.first;  // a plain reference: clang 14 cannot capture a binding
    const bool known = std::any_of(config_.cameras.begin(), config_.cameras.end(),
                                   [&](const CameraConfig& c) { return c.id == camera_id; });
    if (!known)
      throw Error("--sim-fault: rig '" + config_.id + "' has no camera '" + camera_id + "'");
  }

  // 3. Session: lock the store, recover what a crash interrupted, resume or create.
  const auto root = options_.session_root ? *options_.session_root : config_.session_store;
  root_lock_ = std::make_unique<SessionRootLock>(root);
  SessionOptions store;
  store.file_system = options_.file_system;
  SessionChoice choice;
  choice.requested_name = options_.session_name;
  choice.resume_interrupted = !options_.new_session;
  choice.boot_id = current_boot_id();
  SessionStartup startup =
      start_session(root, config_.source_file, default_session_name(config_), choice, store);
  session_ = std::move(startup.session);
  resumed_ = startup.resumed;
  for (const auto& problem : startup.unreadable)
    spdlog::error("rigd: a session under {} cannot be opened: {}", root.string(), problem);
  for (const auto& found : startup.interrupted)
    spdlog::warn(
        "rigd: session '{}' was interrupted; recovery completed {} and marked {} "
        "incomplete capture(s){}",
        found.name, found.recovery.completed.size(), found.recovery.incomplete.size(),
        found.resumed ? "; resuming it" : "");
  nlohmann::json started = startup_json(startup);
  started["rig"] = config_.id;
  started["boot_id"] = choice.boot_id;
  started["simulated"] = options_.simulate;
  session_->log_event("daemon_started", started);

  // The GNSS receiver and the weather station, and where their history goes.
  history_store_ = std::make_unique<SessionHistoryStoreImpl>(*session_);
  history_ = std::make_unique<SensorHistoryWriter>(*history_store_);
  SensorHubOptions hub;
  hub.sim_gnss_device = options_.sim_gnss_device;
  hub.sim_met_device = options_.sim_met_device;
  sensors_ = std::make_unique<SensorHub>(io_, config_, hub);

  CoordinatorOptions coordinator;
  coordinator.simulated_time = simulated_time;
  coordinator.after_firing = [this](CaptureId id) { return record_capture_sensors(id); };
  coordinator.on_released = [this](std::size_t camera, std::int64_t release_ns) {
    if (SimCamera* sim = sim_cameras_.at(camera))
      sim->release(release_ns);
  };
  coordinator_ = std::make_unique<CaptureCoordinator>(config_, *gpio_, cameras_, *session_,
                                                      std::move(coordinator));

  // 4. The rig thread. A trigger press fires like `rigctl fire`; the result is logged.
  worker_ = std::make_unique<RigWorker>(*gpio_, simulated_time, [this](const EdgeEvent& edge) {
    const nlohmann::json result = fire_fields(edge.timestamp_ns);
    spdlog::info("rigd: trigger press: {}", result.dump());
  });

  // 5. The control socket.
  ControlSocketOptions socket{options_.socket ? *options_.socket : config_.control.socket,
                              config_.control.mode, config_.control.group};
  socket_path_ = socket.path;
  server_ = std::make_unique<ControlServer>(
      io_, std::move(socket),
      [this](const ControlRequest& request, ControlServer::Responder respond) {
        handle(request, std::move(respond));
      });

  indicators_ = std::make_unique<RigIndicators>(
      io_,
      [this](bool led, bool buzzer) {
        worker_->post([this, led, buzzer] {
          gpio_->set_status_led(led);
          gpio_->set_buzzer(buzzer);
        });
      },
      options_.indicator_time_scale);

  if (options_.handle_signals) {
    signals_.add(SIGTERM);
    signals_.add(SIGINT);
    signals_.async_wait([this](const boost::system::error_code& error, int) {
      if (!error)
        stop_on_loop();
    });
  }
}

RigDaemon::~RigDaemon() {
  if (worker_)
    worker_->stop();  // before the objects it uses go
  server_.reset();
}

const std::filesystem::path& RigDaemon::socket_path() const noexcept {
  return socket_path_;
}
std::filesystem::path RigDaemon::session_directory() const {
  return session_->directory();
}

void RigDaemon::run() {
  worker_->start();
  sensors_->start();
  sensor_tick();
  spdlog::info("rigd: rig '{}' running, control socket {}, session {}{}", config_.id,
               socket_path().string(), session_->directory().string(),
               resumed_ ? " (resumed)" : "");
  // Readiness is computed on the rig thread (it owns the session); READY=1 follows it.
  // READY=1 first, then the readiness status, so the status line is not overwritten.
  worker_->post([this] {
    boost::asio::post(io_, [this, name = session_->name()] {
      notifier_.ready("rig '" + config_.id + "' running, session " + name);
      if (notifier_.watchdog_interval())
        watchdog_tick();
    });
    update_readiness();
  });
  io_.run();
  shutdown_step(kShutdownSteps[1]);
  worker_->stop();
  shutdown_step(kShutdownSteps[2]);
  server_.reset();  // closes the connections left and removes the socket file
  shutdown_step(kShutdownSteps[3]);
  sensors_->stop();
  shutdown_step(kShutdownSteps[4]);
  store_sensor_batch(
      sensors_->take_batch(transport::monotonic_now_ns(), false));  // the last samples
  shutdown_step(kShutdownSteps[5]);
  if (coordinator_->settle_refused_captures() > 0)
    spdlog::error(
        "rigd: stopping with {} capture(s) the store would not settle; the next start settles them",
        coordinator_->unsettled_captures());
  if (history_->problem())
    spdlog::error(
        "rigd: stopping with {} GNSS fix(es) and {} met sample(s) the store would not take ({})",
        history_->held_fixes(), history_->held_met(), *history_->problem());
  shutdown_step(kShutdownSteps[6]);
  gpio_->set_status_led(false);
  gpio_->set_buzzer(false);
  shutdown_step(kShutdownSteps[7]);
  try {
    session_->log_event("daemon_stopped", nlohmann::json::object());
  } catch (const std::exception& error) {
    // A full store: the next start will not find this clean stop and says "interrupted".
    spdlog::error("rigd: cannot record the stop in the session ({})", error.what());
  }
  shutdown_step(kShutdownSteps[8]);
}

void RigDaemon::shutdown_step(std::string_view step) {
  spdlog::debug("rigd: stopping: {}", step);
  if (options_.shutdown_step_hook)
    options_.shutdown_step_hook(step);
}

void RigDaemon::sensor_tick() {
  if (stopped_)
    return;
  auto batch = std::make_shared<SensorBatch>(sensors_->take_batch(transport::monotonic_now_ns()));
  if (!batch->empty())
    worker_->post([this, batch] { store_sensor_batch(*batch); });
  // Readiness changes between captures too (a sensor's first sample, a filling disk, a
  // dropped fix): the LED's rest state and the systemd status follow it every tick.
  worker_->post([this] { update_readiness(); });
  sensor_timer_.expires_after(std::chrono::nanoseconds(options_.sensor_flush_ns));
  sensor_timer_.async_wait([this](const boost::system::error_code& error) {
    if (!error)
      sensor_tick();
  });
}

void RigDaemon::store_sensor_batch(const SensorBatch& batch) {
  // Nothing received is dropped silently: a batch the store refuses (disk full) is held and
  // written later (sensor_history_writer.hpp); while it is, the rig is not ready and says why.
  history_->store(batch);
}

std::vector<std::string> RigDaemon::record_capture_sensors(CaptureId id) {
  // The samples up to now first, so that the nearest ones are in the store.
  const std::int64_t now = transport::monotonic_now_ns();
  store_sensor_batch(sensors_->take_batch(now));
  std::vector<std::string> flags;
  SensorAtCapture at;
  try {
    at = session_->sensors_at(pending_capture_time_.monotonic_ns);
    session_->record_capture_sensors(id, at, pending_capture_time_);
  } catch (const std::exception& error) {
    session_->log_event("capture_sensors_failed", {{"error", error.what()}}, id);
    return {"sensors-not-recorded"};
  }
  // A sensor the rig does not have (or a simulated one without its stream) flags nothing.
  if (sensors_->state(HistorySensor::gnss, now) != "absent") {
    if (!at.gnss)
      flags.push_back("gnss-no-fix");
    else if (at.gnss->stale)
      flags.push_back("gnss-stale");
  }
  if (sensors_->state(HistorySensor::met, now) != "absent") {
    if (!at.met)
      flags.push_back("met-missing");
    else if (at.met->stale)
      flags.push_back("met-stale");
  }
  return flags;
}

void RigDaemon::watchdog_tick() {
  // Ping only if the rig thread answered the previous heartbeat: a rig thread stuck in a
  // driver call then stops the pings and systemd restarts rigd (WatchdogSec=).
  if (stopped_)
    return;
  if (heartbeat_returned_)
    notifier_.watchdog_ping();
  else
    spdlog::warn("rigd: the rig thread has not answered for a watchdog half-interval");
  heartbeat_returned_ = false;
  worker_->post([this] { boost::asio::post(io_, [this] { heartbeat_returned_ = true; }); });
  watchdog_timer_.expires_after(*notifier_.watchdog_interval() / 2);
  watchdog_timer_.async_wait([this](const boost::system::error_code& error) {
    if (!error)
      watchdog_tick();
  });
}

void RigDaemon::request_stop() {
  boost::asio::post(io_, [this] { stop_on_loop(); });
}

void RigDaemon::stop_on_loop() {
  if (stopped_ || !server_)
    return;
  stopped_ = true;
  shutdown_step(kShutdownSteps[0]);
  notifier_.stopping();
  sensor_timer_.cancel();
  sensors_->stop();  // its reads and retry timers would keep the event loop running
  boost::system::error_code ignored;
  signals_.cancel(ignored);
  watchdog_timer_.cancel();
  indicators_->stop();
  server_->stop();  // busy connections finish their reply; then io_.run() runs out of work
}

void RigDaemon::handle(const ControlRequest& request, ControlServer::Responder respond) {
  if (request.command == ControlCommand::shutdown) {
    respond(make_ok_reply(request.id, {{"message", "rigd is shutting down"}}));
    request_stop();
    return;
  }
  worker_->post([this, request, respond = std::move(respond)] {
    try {
      respond(make_ok_reply(request.id, answer(request)));
    } catch (const std::exception& error) {
      respond(make_error_reply(request.id, error.what()));
    }
  });
}

nlohmann::json RigDaemon::answer(const ControlRequest& request) {
  switch (request.command) {
    case ControlCommand::status:
      return status_fields();
    case ControlCommand::cameras:
      return cameras_fields();
    case ControlCommand::sensors:
      return sensors_fields();
    case ControlCommand::captures:
      return captures_fields(request.limit);
    case ControlCommand::fire: {
      nlohmann::json fields = fire_fields(gpio_->now_ns());
      if (fields.contains("error"))
        throw Error(fields.at("error").get<std::string>());
      return fields;
    }
    case ControlCommand::shutdown:
      break;
  }
  return nlohmann::json::object();
}

nlohmann::json RigDaemon::fire_fields(std::int64_t requested_ns) {
  signal(IndicatorSignal::capture_started);
  // The request on CLOCK_MONOTONIC (the sensors' clock): on a rig the GPIO clock is
  // CLOCK_MONOTONIC already; the simulated one is mapped through "how long ago".
  ClockEvidence clocks = read_system_clocks();
  clocks.latest_pps = sensors_->latest_time_offset();
  clocks.latest_fix = sensors_->latest_timed_fix();
  const std::int64_t ago_ns = gpio_->now_ns() - requested_ns;
  pending_capture_time_ = capture_time(clocks.now_monotonic_ns - ago_ns, clocks);
  StoreTime requested = pending_capture_time_;
  requested.monotonic_ns = requested_ns;  // the capture's own stamps are on the GPIO clock
  nlohmann::json result;
  try {
    const CaptureSummary summary = coordinator_->fire(requested);
    last_refusal_.reset();
    const bool clean = summary.state == CaptureState::complete && summary.flags.empty();
    signal(clean ? IndicatorSignal::capture_clean : IndicatorSignal::capture_flagged);
    result = to_json(summary);
  } catch (const std::exception& error) {
    last_refusal_ = error.what();
    signal(IndicatorSignal::capture_refused);
    result = {{"error", error.what()}};
  }
  update_readiness();
  return result;
}

void RigDaemon::signal(IndicatorSignal signal) {
  boost::asio::post(io_, [this, signal] { indicators_->signal(signal); });
}

SpaceCheck RigDaemon::next_capture_space() {
  return session_->check_space(cameras_.size() * CoordinatorOptions{}.expected_file_bytes);
}

std::vector<std::string> RigDaemon::not_ready_reasons(const SpaceCheck& space) {
  std::vector<std::string> reasons;
  if (!space.fits)
    reasons.push_back(space.message);
  const auto& health = coordinator_->camera_health();
  for (std::size_t i = 0; i < health.size(); ++i)
    if (!health[i].answered)
      reasons.push_back(health[i].problem);
  for (auto& problem : sensors_->problems(transport::monotonic_now_ns()))
    reasons.push_back(std::move(problem));
  if (const std::size_t n = coordinator_->unsettled_captures(); n > 0)
    reasons.push_back(
        std::to_string(n) +
        " capture(s) whose outcome the session store refused to record: settled when it "
        "takes writes again");
  if (history_->problem())
    reasons.push_back("the sensor history is not being stored (" + *history_->problem() +
                      "): " + std::to_string(history_->held_fixes()) + " GNSS fix(es) and " +
                      std::to_string(history_->held_met()) + " met sample(s) held in memory");
  return reasons;
}

void RigDaemon::update_readiness() {
  coordinator_->settle_refused_captures();  // once the store takes writes again
  const auto reasons = not_ready_reasons(next_capture_space());
  const bool ready = reasons.empty();
  std::string status = ready ? "ready" : "not ready: " + reasons.front();
  status += "; " + std::to_string(coordinator_->captures_fired()) + " capture(s) this run";
  boost::asio::post(io_, [this, ready, status = std::move(status)] {
    indicators_->set_ready(ready);
    if (status != last_status_)
      notifier_.status(status);  // systemd hears of changes only
    last_status_ = status;
  });
}

nlohmann::json RigDaemon::status_fields() {
  const SpaceCheck space = next_capture_space();  // one statvfs for both
  const auto reasons = not_ready_reasons(space);
  nlohmann::json status{
      {"rig", config_.id},
      {"name", config_.name},
      {"simulated", options_.simulate},
      {"gpio", dynamic_cast<SimulatedRigGpio*>(gpio_.get()) ? "sim" : "gpiod"},
      {"session", session_->directory().string()},
      {"captures", coordinator_->captures_fired()},
      {"cameras", cameras_.size()},
      {"ready", reasons.empty()},
      {"not_ready_reasons", reasons},
      {"resumed_session", resumed_},
      {"space",
       {{"fits", space.fits},
        {"available_bytes", space.available_bytes},
        {"needed_bytes", space.needed_bytes},
        {"message", space.message}}},
      {"gnss", sensors_->state(HistorySensor::gnss, transport::monotonic_now_ns())},
      {"met", sensors_->state(HistorySensor::met, transport::monotonic_now_ns())}};
  const auto last = coordinator_->last_capture();
  status["last_capture"] = last ? to_json(*last) : nlohmann::json();
  status["last_refusal"] = last_refusal_ ? nlohmann::json(*last_refusal_) : nlohmann::json();
  return status;
}

nlohmann::json RigDaemon::cameras_fields() const {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < cameras_.size(); ++i) {
    const auto& config = config_.cameras[i];
    const auto& identity = cameras_[i]->identity();
    list.push_back({{"id", config.id},
                    {"role", std::string(to_string(config.role))},
                    {"driver", sim_cameras_[i]                        ? "sim"
                               : cameras_[i]->leaves_images_on_card() ? "card"
                                                                      : "gphoto2"},
                    {"model", identity.model},
                    {"serial", identity.serial},
                    {"port", identity.port},
                    {"answered_last_capture", coordinator_->camera_health()[i].answered},
                    {"problem", coordinator_->camera_health()[i].problem},
                    {"shutter_lag_estimate_ms",
                     static_cast<double>(coordinator_->lag_estimator().estimate_ns(i)) / 1e6}});
  }
  return {{"cameras", std::move(list)}};
}

nlohmann::json RigDaemon::sensors_fields() const {
  return sensors_->status(transport::monotonic_now_ns());
}

nlohmann::json RigDaemon::captures_fields(std::optional<std::size_t> limit) const {
  const auto records = session_->captures();
  std::size_t first = 0;
  if (limit && *limit < records.size())
    first = records.size() - *limit;
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = first; i < records.size(); ++i)
    list.push_back(to_json(records[i]));
  return {{"captures", std::move(list)}};
}

}  // namespace rv::firmware
