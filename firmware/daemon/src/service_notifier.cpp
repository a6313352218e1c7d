#include "rv/firmware/service_notifier.hpp"

#include <systemd/sd-daemon.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include <spdlog/spdlog.h>

namespace rv::firmware {

ServiceNotifier::ServiceNotifier() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  enabled_ = socket != nullptr && socket[0] != '\0';
  std::uint64_t usec = 0;
  // > 0: the unit has WatchdogSec= and the watchdog is meant for this process.
  if (sd_watchdog_enabled(/*unset_environment=*/0, &usec) > 0 && usec > 0)
    watchdog_ = std::chrono::microseconds(static_cast<std::int64_t>(usec));
}

void ServiceNotifier::send(std::string_view message) const {
  if (!enabled_)
    return;
  const std::string text(message);
  const int result = sd_notify(/*unset_environment=*/0, text.c_str());
  // A lost notification must not stop the rig; say so once per message in the log.
  if (result < 0)
    spdlog::warn("rigd: sd_notify('{}') failed: error {}", text, -result);
}

void ServiceNotifier::ready(std::string_view status) const {
  send("READY=1\nSTATUS=" + std::string(status));
}
void ServiceNotifier::status(std::string_view status) const {
  send("STATUS=" + std::string(status));
}
void ServiceNotifier::watchdog_ping() const {
  send("WATCHDOG=1");
}
void ServiceNotifier::stopping() const {
  send("STOPPING=1\nSTATUS=shutting down");
}

}  // namespace rv::firmware
