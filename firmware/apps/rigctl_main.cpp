// rigctl: asks rigd one thing over its control socket and prints the answer, as a short
// summary or (--json) the daemon's reply verbatim. Exit 0 on an ok reply, 1 on an error
// reply or when rigd cannot be reached or does not answer within --timeout, 2 on a bad
// command line, 3 for `status` when the rig is not ready (so that scripts can wait on it).
// `rigctl export SESSION_DIR --out DIR` is the exception: it reads a session directory
// itself (no daemon) and writes its sensor history (run_export below).
#include <CLI/CLI.hpp>

#include <chrono>
#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include "rv/core/build_info.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/control_client.hpp"
#include "rv/firmware/control_protocol.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/sensor_export.hpp"

namespace {

constexpr int kExitError = 1;
constexpr int kExitUsage = 2;
constexpr int kExitNotReady = 3;

namespace fw = rv::firmware;
using nlohmann::json;

std::string text(const json& value) {
  if (value.is_null())
    return "-";
  if (value.is_string())
    return value.get<std::string>();
  return value.dump();
}

void print_capture(const json& capture) {
  std::cout << "capture " << text(capture.value("capture", json())) << ": "
            << text(capture.value("state", json())) << ", skew "
            << (capture.value("skew_ms", json()).is_null() ? std::string("not measured")
                                                           : text(capture["skew_ms"]) + " ms")
            << " (" << text(capture.value("verdict", json())) << ")";
  const json flags = capture.value("flags", json::array());
  if (!flags.empty()) {
    std::cout << ", flags";
    for (const auto& flag : flags)
      std::cout << " " << text(flag);
  }
  std::cout << "\n";
}

void print_summary(fw::ControlCommand command, const json& reply) {
  switch (command) {
    case fw::ControlCommand::status:
      std::cout << "rig '" << text(reply["rig"]) << "' "
                << (reply.value("ready", false) ? "ready" : "NOT READY")
                << (reply.value("simulated", false) ? " (simulated)" : "") << "\n";
      if (reply.contains("not_ready_reasons"))
        for (const auto& reason : reply["not_ready_reasons"])
          std::cout << "  why      " << text(reason) << "\n";
      std::cout << "  session  " << text(reply["session"])
                << (reply.value("resumed_session", false) ? " (resumed after an interruption)" : "")
                << "\n"
                << "  captures " << text(reply["captures"])
                << " this run\n"
                // The no-space sentence is a `why` line already: said once (issue 22).
                << "  space    "
                << (reply["space"].value("fits", true) ? text(reply["space"]["message"])
                                                       : "not enough (see why)")
                << "\n"
                << "  gnss     " << text(reply["gnss"]) << ", met " << text(reply["met"]) << "\n";
      if (!reply["last_capture"].is_null()) {
        std::cout << "  last     ";
        print_capture(reply["last_capture"]);
      }
      if (!reply["last_refusal"].is_null())
        std::cout << "  refused  " << text(reply["last_refusal"]) << "\n";
      return;
    case fw::ControlCommand::fire:
      print_capture(reply);
      return;
    case fw::ControlCommand::captures:
      for (const auto& capture : reply["captures"])
        print_capture(capture);
      if (reply["captures"].empty())
        std::cout << "no captures in this session\n";
      return;
    case fw::ControlCommand::cameras:
      for (const auto& camera : reply["cameras"])
        std::cout << text(camera["id"]) << " (" << text(camera["role"])
                  << "): " << text(camera["model"]) << " serial " << text(camera["serial"])
                  << " via " << text(camera["driver"]) << " on " << text(camera["port"])
                  << (camera.value("answered_last_capture", true)
                          ? std::string()
                          : "; NOT ANSWERING: " + text(camera["problem"]))
                  << "\n";
      return;
    case fw::ControlCommand::sensors:
      std::cout << "gnss " << text(reply["gnss"]["source"]) << ": " << text(reply["gnss"]["state"])
                << "\nmet  " << text(reply["met"]["source"]) << ": " << text(reply["met"]["state"])
                << "\n";
      return;
    case fw::ControlCommand::shutdown:
      std::cout << text(reply["message"]) << "\n";
      return;
  }
}

// rigctl export SESSION_DIR --out DIR [--json]: the session's GNSS and met history as CSV
// and JSON (docs/formats/sensor-export.md), read offline from the session directory.
int run_export(int argc, char** argv) {
  std::string session_dir;
  std::string out_dir;
  bool as_json = false;
  CLI::App app{"rigctl export: write a session's GNSS and weather history as CSV and JSON"};
  app.name("rigctl export");
  app.add_option("session", session_dir, "The session directory (ROOT/NAME)")->required();
  app.add_option("--out", out_dir, "Directory to write gnss.csv, met.csv, gaps.csv, sensors.json")
      ->type_name("DIR")
      ->required();
  app.add_flag("--json", as_json, "Print the summary as JSON");
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& success) {
    return app.exit(success);
  } catch (const CLI::ParseError& error) {
    std::cerr << "rigctl export: " << error.what() << " (see 'rigctl export --help')\n";
    return kExitUsage;
  }
  try {
    const auto summary = fw::export_sensor_history(session_dir, out_dir);
    if (as_json) {
      json files = json::array();
      for (const auto& file : summary.files)
        files.push_back(file.string());
      std::cout << json{{"ok", true},
                        {"session", summary.session},
                        {"gnss_rows", summary.gnss_rows},
                        {"met_rows", summary.met_rows},
                        {"gap_rows", summary.gap_rows},
                        {"time_offset_rows", summary.time_offset_rows},
                        {"capture_rows", summary.capture_rows},
                        {"files", files}}
                       .dump(2)
                << "\n";
    } else {
      std::cout << "session '" << summary.session << "': " << summary.gnss_rows << " GNSS fixes, "
                << summary.met_rows << " met samples, " << summary.gap_rows << " gaps written to "
                << out_dir << " (gnss.csv, met.csv, gaps.csv, sensors.json)\n";
    }
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "rigctl export: " << error.what() << "\n";
    return kExitError;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "export")
    return run_export(argc - 1, argv + 1);
  for (int i = 2; i < argc; ++i)
    if (std::string(argv[i]) == "export") {
      // `export` reads a session directory and talks to no daemon: --socket/--config mean
      // nothing to it (issue 22: CLI11 listed the arguments back in reverse).
      std::cerr << "rigctl: 'export' must be the first word and takes no --socket or --config: "
                   "rigctl export SESSION_DIR --out DIR [--json]\n";
      return kExitUsage;
    }
  std::string socket_path;
  std::string config_path;
  std::string command_name;
  bool as_json = false;
  double timeout_s = 0;
  std::optional<std::size_t> limit;

  CLI::App app{"rigctl: ask rigd (status, fire, captures, cameras, sensors, shutdown)"};
  app.footer(
      "Offline, without rigd: rigctl export SESSION_DIR --out DIR [--json] writes a session's GNSS "
      "and\n"
      "weather history (see 'rigctl export --help'); 'export' must be the first word.");
  app.set_version_flag("--version", std::string("rigctl ") + rv::build_info::version);
  auto* socket_option = app.add_option("--socket", socket_path,
                                       "rigd's control socket (default: "
                                       "/run/renderview/rigd.sock)")
                            ->type_name("PATH");
  app.add_option("--config", config_path, "Take the socket from this rig file's [control]")
      ->type_name("FILE")
      ->excludes(socket_option);
  app.add_option("command", command_name, "status, fire, captures, cameras, sensors or shutdown")
      ->required();
  app.add_flag("--json", as_json, "Print the daemon's JSON reply");
  app.add_option("--timeout", timeout_s,
                 "Seconds to wait for rigd to accept and answer (default 10; 120 for fire, which "
                 "waits for the "
                 "capture to be stored)")
      ->check(CLI::Range(0.01, 86400.0));
  app.add_option("--limit", limit, "captures: list only the newest N")
      ->check(CLI::NonNegativeNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& success) {
    return app.exit(success);
  } catch (const CLI::ParseError& error) {
    std::cerr << "rigctl: " << error.what() << " (see 'rigctl --help')\n";
    return kExitUsage;
  }
  const auto command = fw::parse_control_command(command_name);
  if (!command) {
    std::cerr << "rigctl: unknown command '" << command_name
              << "': expected status, fire, captures, cameras, sensors or shutdown\n";
    return kExitUsage;
  }
  if (limit && *command != fw::ControlCommand::captures) {
    std::cerr << "rigctl: --limit is for 'captures' only\n";
    return kExitUsage;
  }
  const auto timeout = std::chrono::milliseconds(
      static_cast<long long>(1000.0 * (timeout_s > 0                          ? timeout_s
                                       : *command == fw::ControlCommand::fire ? 120.0
                                                                              : 10.0)));

  try {
    std::filesystem::path path = "/run/renderview/rigd.sock";
    if (!socket_path.empty())
      path = socket_path;
    if (!config_path.empty())
      path = fw::load_rig_config(config_path).control.socket;
    json request{{"id", 1}, {"cmd", command_name}};
    if (limit)
      request["limit"] = *limit;
    const json reply = fw::send_control_request(path, request, timeout);
    const bool ok = reply.value("ok", false);
    if (as_json) {
      std::cout << reply.dump(2) << "\n";
    } else if (ok) {
      print_summary(*command, reply);
    } else {
      std::cerr << "rigctl: rigd says: " << text(reply.value("error", json())) << "\n";
    }
    if (ok && *command == fw::ControlCommand::status && !reply.value("ready", false))
      return kExitNotReady;
    return ok ? 0 : kExitError;
  } catch (const rv::Error& error) {
    std::cerr << "rigctl: " << error.what() << "\n";
    return kExitError;
  } catch (const std::exception& error) {
    std::cerr << "rigctl: unexpected error: " << error.what() << "\n";
    return kExitError;
  }
}
