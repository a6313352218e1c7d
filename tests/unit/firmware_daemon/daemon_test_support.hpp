#pragma once
// rigd in-process for the daemon suites: every driver simulated, a real UNIX socket in the
// test's temporary directory, the daemon's event loop on its own thread.
#include <filesystem>
#include <functional>
#include <optional>
#include <thread>
#include <utility>

#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/rig_daemon.hpp"
#include "scratch_dir.hpp"

namespace rv::test {

class RunningDaemon {
 public:
  // `adjust` may change the options (session name, faults, the store's file system).
  // `adjust_rig` may change rigs/sim.toml as loaded (e.g. a camera's driver).
  explicit RunningDaemon(const TempDir& dir,
                         const std::function<void(firmware::DaemonOptions&)>& adjust = {},
                         const std::function<void(firmware::RigConfig&)>& adjust_rig = {})
      : socket_(dir / "rigd.sock"), sessions_(dir / "sessions") {
    firmware::DaemonOptions options;
    options.simulate = true;
    options.session_root = sessions_;
    options.socket = socket_;
    options.session_name = "test";
    options.handle_signals = false;
    options.indicator_time_scale = 0.01;
    if (adjust)
      adjust(options);
    firmware::RigConfig rig = firmware::load_rig_config(RV_RIGS_DIR "/sim.toml");
    if (adjust_rig)
      adjust_rig(rig);
    daemon_.emplace(std::move(rig), options);
    thread_ = std::thread([this] { daemon_->run(); });
  }
  ~RunningDaemon() { stop(); }
  RunningDaemon(const RunningDaemon&) = delete;
  RunningDaemon& operator=(const RunningDaemon&) = delete;

  void stop() {
    if (!thread_.joinable())
      return;
    daemon_->request_stop();
    thread_.join();
  }
  void join() { thread_.join(); }  // after a shutdown command
  const std::filesystem::path& socket() const { return socket_; }
  const std::filesystem::path& sessions() const { return sessions_; }
  std::filesystem::path session_dir() const { return daemon_->session_directory(); }
  firmware::RigDaemon& daemon() { return *daemon_; }

 private:
  std::filesystem::path socket_;
  std::filesystem::path sessions_;
  std::optional<firmware::RigDaemon> daemon_;
  std::thread thread_;
};

}  // namespace rv::test
