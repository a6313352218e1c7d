#pragma once
// A source of text lines from a sensor (a serial port, gpsd, a replayed log), driven by a
// Boost.Asio io_context. It delivers each complete line, without its CR/LF, with the
// CLOCK_MONOTONIC time (ns) at which the bytes that completed it were read, and reports its
// link state (connected, disconnected with a reason and since when). A source never throws
// at run time: a device that goes away is a state, retried with backoff, not an error.
//
// Threading: start() and stop() are called on the io_context's thread (or before it runs);
// the handlers run on it. stats() may be called from any thread.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace rv::firmware::transport {

// CLOCK_MONOTONIC in nanoseconds.
std::int64_t monotonic_now_ns() noexcept;
// The clock a source stamps lines and states with; an empty one means monotonic_now_ns.
using MonotonicClock = std::function<std::int64_t()>;

enum class LinkState {
  stopped,       // not started, or stop() was called
  connecting,    // an open or connect is in progress
  connected,     // the device is open and being read
  disconnected,  // it failed or went away; a retry is scheduled
};
std::string_view to_string(LinkState state) noexcept;

struct LinkStatus {
  LinkState state = LinkState::stopped;
  std::string reason;         // one sentence naming the device: why it is in this state
  std::int64_t since_ns = 0;  // monotonic time of the change
};

struct LineSourceStats {
  std::string source;  // what is read, e.g. "serial device '/dev/ttyACM0'"
  LinkStatus status;
  std::uint64_t bytes = 0;                   // bytes received
  std::uint64_t lines = 0;                   // lines delivered
  std::uint64_t overlong_lines = 0;          // lines over the limit, discarded
  std::uint64_t partial_lines = 0;           // unfinished lines dropped when the link broke
  std::uint64_t connects = 0;                // successful opens/connects
  std::uint64_t reconnects = 0;              // connects after the first
  std::uint64_t failures = 0;                // failed opens/connects plus links that broke
  std::string last_error;                    // the latest failure's sentence, empty if none
  std::optional<std::int64_t> last_line_ns;  // monotonic receipt time of the latest line
};
// For `rigctl status`: every field; state as its name; absent times as null.
nlohmann::json to_json(const LineSourceStats& stats);

using LineHandler = std::function<void(std::string_view line, std::int64_t received_ns)>;
using StatusHandler = std::function<void(const LinkStatus& status)>;

class LineSource {
 public:
  virtual ~LineSource() = default;
  // Begins opening/connecting; lines and states arrive through the handlers.
  virtual void start() = 0;
  // Closes the device and cancels retries; no handler is called afterwards. Idempotent.
  virtual void stop() = 0;
  virtual LineSourceStats stats() const = 0;
};

}  // namespace rv::firmware::transport
