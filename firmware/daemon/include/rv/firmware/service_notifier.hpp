#pragma once
// systemd's service notification protocol (sd_notify(3), sd_watchdog_enabled(3)) through
// libsystemd, for the Type=notify unit in firmware/systemd/rigd.service:
//   READY=1     once the rig thread runs and the control socket listens, so that units
//               ordered after rigd (and `systemctl start`) wait for a rig that can fire;
//   WATCHDOG=1  every half watchdog interval (WatchdogSec=), sent only while both the event
//               loop and the rig thread answer, so a hung rig thread gets rigd restarted;
//   STATUS=...  one line for `systemctl status` (ready / not ready and why, captures);
//   STOPPING=1  when shutdown begins.
// Outside systemd (no NOTIFY_SOCKET) every call does nothing.
#include <chrono>
#include <optional>
#include <string_view>

namespace rv::firmware {

class ServiceNotifier {
 public:
  ServiceNotifier();  // reads NOTIFY_SOCKET, WATCHDOG_USEC and WATCHDOG_PID once

  bool enabled() const noexcept { return enabled_; }
  // The watchdog interval systemd asked for; nullopt when the unit has no WatchdogSec.
  std::optional<std::chrono::microseconds> watchdog_interval() const noexcept { return watchdog_; }

  void ready(std::string_view status) const;
  void status(std::string_view status) const;
  void watchdog_ping() const;
  void stopping() const;

 private:
  void send(std::string_view message) const;

  bool enabled_ = false;
  std::optional<std::chrono::microseconds> watchdog_{};
};

}  // namespace rv::firmware
