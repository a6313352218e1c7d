// rigd: the field rig daemon. `--check-config` loads and checks a rig file; otherwise rigd
// runs (rv::firmware::RigDaemon): trigger, GPIO, cameras, session store and the control
// socket, until SIGTERM, SIGINT or `rigctl shutdown`. `--sim` simulates every driver.
#include <CLI/CLI.hpp>

#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "rv/core/build_info.hpp"
#include "rv/core/error.hpp"
#include "rv/core/logging.hpp"
#include "rv/firmware/control_server.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/rig_daemon.hpp"
#include "rv/firmware/sensor_sim/simulated_sensors.hpp"

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <thread>

namespace {

constexpr int kExitFailure = 1;  // bad rig file or a failed operation
constexpr int kExitUsage = 2;    // bad command line

namespace fw = rv::firmware;

std::string version_text() {
  return std::string("rigd ") + rv::build_info::version + " (" + rv::build_info::git_describe + ")";
}

std::string line_text(const std::optional<unsigned>& line) {
  return line ? std::to_string(*line) : std::string("-");
}

void print_summary(const fw::RigConfig& config) {
  std::cout << "rig '" << config.id << "' (" << config.name << "): " << config.source_file.string()
            << " is valid\n";
  std::cout << "  gpio     " << fw::to_string(config.gpio.driver) << " on " << config.gpio.chip
            << ", trigger line " << config.gpio.trigger_line << " (debounce "
            << config.gpio.debounce_ms << " ms), status LED "
            << line_text(config.gpio.status_led_line) << ", buzzer "
            << line_text(config.gpio.buzzer_line) << "\n";
  for (const auto& camera : config.cameras) {
    std::cout << "  camera   " << fw::to_string(camera.role) << ": '" << camera.id << "' "
              << camera.model << " via " << fw::to_string(camera.driver);
    if (camera.port)
      std::cout << " port " << *camera.port;
    if (camera.serial)
      std::cout << " serial " << *camera.serial;
    std::cout << ", lag " << camera.shutter_lag_ms << " ms, lines wake " << camera.lines.wake
              << " release " << camera.lines.release << " sync " << line_text(camera.lines.sync)
              << "\n";
  }
  const auto& timing = config.timing;
  std::cout << "  timing   window " << timing.window_ms << " ms, wake lead " << timing.wake_lead_ms
            << " ms, lag compensation ";
  if (timing.lag_compensation) {
    std::cout << "on (at most " << timing.max_compensation_ms << " ms)\n";
  } else {
    std::cout << "off\n";
  }
  std::cout << "  gnss     " << fw::to_string(config.gnss.source);
  if (config.gnss.source == fw::GnssSource::gpsd) {
    std::cout << " at " << config.gnss.host << ":" << config.gnss.port;
  } else if (config.gnss.source == fw::GnssSource::nmea_serial) {
    std::cout << " on " << config.gnss.device << " at " << config.gnss.baud << " baud";
  }
  std::cout << "\n  met      " << fw::to_string(config.met.source);
  if (!config.met.device.empty()) {
    std::cout << " on " << config.met.device << " at " << config.met.baud << " baud";
  }
  std::cout << "\n  control  " << config.control.socket.string() << "\n";
  std::cout << "  sessions " << config.session_store.string() << "\n";
}

// "sky=vanishes" -> ("sky", vanishes_mid_capture); rv::Error naming the accepted kinds.
std::pair<std::string, fw::SimCameraFault> parse_sim_fault(const std::string& text) {
  const auto equals = text.find('=');
  const std::string camera = text.substr(0, equals);
  const std::string kind = equals == std::string::npos ? "" : text.substr(equals + 1);
  if (camera.empty() || kind.empty())
    throw rv::Error("--sim-fault '" + text + "': expected CAMERA=never-fires or CAMERA=vanishes");
  if (kind == "never-fires")
    return {camera, fw::SimCameraFault::never_fires};
  if (kind == "vanishes")
    return {camera, fw::SimCameraFault::vanishes_mid_capture};
  throw rv::Error("--sim-fault '" + text + "': unknown fault '" + kind +
                  "' (expected never-fires or vanishes)");
}

}  // namespace

int main(int argc, char** argv) {
  std::string config_path;
  bool check_config = false;
  bool json = false;
  std::string log_level = "info";
  bool simulate = false;
  std::string sim_raws;
  std::string session_root;
  std::string session_name;
  std::string socket_path;
  bool new_session = false;
  std::vector<std::string> sim_faults;
  std::string sim_gnss_log;
  std::string sim_met_log;
  bool no_sim_sensors = false;

  CLI::App app{"rigd: RenderView field rig daemon"};
  app.set_version_flag("--version", version_text());
  // Checked after parsing rather than with ->required(), so that a misspelt option is
  // reported as such instead of as a missing --config.
  app.add_option("--config", config_path, "Rig file (rigs/NAME.toml); required")->type_name("FILE");
  app.add_flag("--check-config", check_config,
               "Load and validate the rig file, print a summary, exit");
  app.add_flag("--json", json, "With --check-config: print the configuration as JSON")
      ->needs("--check-config");
  app.add_flag("--sim", simulate,
               "Simulate every driver (GPIO and cameras), whatever the rig file says");
  app.add_option(
         "--sim-raws", sim_raws,
         "With --sim: take the cameras' raw files from this virtual-rig run (manifest.json)")
      ->type_name("DIR")
      ->needs("--sim");
  app.add_option("--session-root", session_root,
                 "Create the session under DIR instead of the rig file's session store")
      ->type_name("DIR");
  app.add_option("--socket", socket_path,
                 "Listen on this control socket instead of [control] socket")
      ->type_name("PATH");
  app.add_option("--session-name", session_name,
                 "Write into this session (resumed if it exists) instead of a new dated one")
      ->type_name("NAME");
  app.add_flag("--new-session", new_session,
               "Start a new session even if the last one was interrupted (it is recovered and "
               "closed)");
  app.add_option("--sim-fault", sim_faults,
                 "With --sim: CAMERA=never-fires or CAMERA=vanishes (repeatable)")
      ->type_name("CAMERA=KIND")
      ->needs("--sim");
  app.add_option(
         "--sim-gnss-log", sim_gnss_log,
         "With --sim: replay this NMEA receiver log as the GNSS instead of a generated stream")
      ->type_name("FILE")
      ->check(
          CLI::Validator(CLI::ExistingFile).description(""))  // "FILE", not "FILE:FILE" in --help
      ->needs("--sim");
  app.add_option("--sim-met-log", sim_met_log,
                 "With --sim: replay this NMEA weather log (XDR, MDA, MWV, MTW) as the weather "
                 "station instead of a simulated WXT")
      ->type_name("FILE")
      ->check(CLI::Validator(CLI::ExistingFile).description(""))
      ->needs("--sim");
  app.add_flag("--no-sim-sensors", no_sim_sensors,
               "With --sim: no simulated GNSS receiver or weather station (both reported absent)")
      ->needs("--sim");
  app.add_option("--log-level", log_level,
                 "Messages on stderr: trace, debug, info, warn, error, critical, off")
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& success) {
    return app.exit(success);  // --help, --version
  } catch (const CLI::ParseError& error) {
    std::cerr << "rigd: " << error.what() << " (see 'rigd --help')\n";
    return kExitUsage;
  }
  if (config_path.empty()) {
    std::cerr << "rigd: --config FILE is required (see 'rigd --help')\n";
    return kExitUsage;
  }

  try {
    rv::init_logging(log_level);
  } catch (const rv::Error& error) {
    std::cerr << "rigd: " << error.what() << " (see 'rigd --help')\n";
    return kExitUsage;
  }

  try {
    const fw::RigConfig config = fw::load_rig_config(config_path);
    if (check_config) {
      // What only this machine can tell: the socket's group exists here.
      try {
        fw::check_control_group_exists(
            {config.control.socket, config.control.mode, config.control.group});
      } catch (rv::Error& error) {
        throw rv::Error(config_path + ": " + error.what());
      }
      if (json) {
        std::cout << fw::to_json(config).dump(2) << "\n";
      } else {
        print_summary(config);
      }
      return 0;
    }
    fw::DaemonOptions options;
    options.simulate = simulate;
    fw::RigConfig run_config = config;
    // --sim: the receiver and the station are simulated too, as byte streams on
    // pseudo-terminals that rigd reads through its serial path (docs/reference/
    // rigd-sensor-simulation.md), on a thread of their own.
    boost::asio::io_context sim_io;
    auto sim_work = boost::asio::make_work_guard(sim_io);
    std::unique_ptr<rv::firmware::sensor_sim::SimulatedSensors> sim_sensors;
    std::thread sim_thread;
    if (simulate && !no_sim_sensors) {
      const bool has_position = config.gnss.position.has_value() || !sim_gnss_log.empty();
      run_config.gnss.source = has_position ? fw::GnssSource::sim : fw::GnssSource::none;
      run_config.met.source = fw::MetSource::sim;
      const std::filesystem::path socket =
          socket_path.empty() ? config.control.socket : std::filesystem::path(socket_path);
      const std::filesystem::path dev_dir = socket.parent_path() / "sim-devices";
      std::filesystem::create_directories(dev_dir);
      rv::firmware::sensor_sim::SimulatedSensorsOptions sim_options;
      sim_options.simulate_all = has_position;
      if (!sim_gnss_log.empty())
        sim_options.gnss_replay_log = sim_gnss_log;
      if (!sim_met_log.empty())
        sim_options.met_replay_log = sim_met_log;
      sim_sensors = rv::firmware::sensor_sim::start_simulated_sensors(sim_io, run_config, dev_dir,
                                                                      sim_options);
      options.sim_gnss_device = sim_sensors->paths().gnss;
      options.sim_met_device = sim_sensors->paths().met;
      if (!sim_met_log.empty() && sim_sensors->paths().met) {
        // A replayed NMEA weather log is read as an NMEA station, through the same serial
        // path and parser as a real one.
        run_config.met.source = fw::MetSource::nmea_serial;
        run_config.met.device = sim_sensors->paths().met->string();
        run_config.met.baud = rv::firmware::sensor_sim::kSimulatedGnssBaud;
        options.sim_met_device.reset();
      }
      sim_thread = std::thread([&sim_io] { sim_io.run(); });
    } else if (simulate) {
      run_config.gnss.source = fw::GnssSource::none;
      run_config.met.source = fw::MetSource::none;
    }
    struct SimStop {  // the simulated devices stop with rigd, however it leaves
      boost::asio::io_context& io;
      std::thread& thread;
      ~SimStop() {
        io.stop();
        if (thread.joinable())
          thread.join();
      }
    } sim_stop{sim_io, sim_thread};
    if (!sim_raws.empty())
      options.sim_raws = sim_raws;
    if (!session_root.empty())
      options.session_root = session_root;
    options.session_name = session_name;
    if (!socket_path.empty())
      options.socket = socket_path;
    options.new_session = new_session;
    for (const auto& fault : sim_faults)
      options.sim_faults.push_back(parse_sim_fault(fault));
    fw::RigDaemon daemon(run_config, options);
    daemon.run();
    return 0;
  } catch (const rv::Error& error) {
    std::cerr << "rigd: " << error.what() << '\n';
    return kExitFailure;
  } catch (const std::exception& error) {
    std::cerr << "rigd: unexpected error: " << error.what() << '\n';
    return kExitFailure;
  }
}
