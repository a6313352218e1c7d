#pragma once
// A simulated serial device: a pseudo-terminal pair (openpty) whose slave, in raw mode, is
// reached through a symlink at a chosen path, so a reader opens it exactly like a real
// /dev/serial/by-id/... device. Every `period` the generator is called and its lines are
// written to the master, each followed by `line_ending`, on a boost::asio::steady_timer.
//
// Writes never block the io_context: the master is non-blocking, and a line is dropped (and
// counted) when the pty's buffer is full or more than `max_backlog_bytes` wait unread in it
// (no reader, or a slow one) - like a device whose UART keeps transmitting into nothing.
// The backlog is the kernel's count of unread bytes (FIONREAD on the slave) plus the bytes
// written in the last 20 ms, which the kernel may not have counted yet.
// Lines are written whole or not at all, except that a line cut by a short write is finished
// at the next tick before anything new. A device that vanishes (`drop_for`, vanish_for())
// closes the master and the slave and removes the symlink, so its reader sees a hangup and
// then a missing device; after the window a new pty appears behind the same link, so the
// reader reconnects. The generator keeps being called while the device is absent (time goes
// on); its lines are dropped.
//
// Threading: all members are called on the io_context's thread (or before it runs).
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>

namespace rv::firmware::sensor_sim {

// Called once per period; returns the lines to send now (no line endings), possibly none.
using LineGenerator = std::function<std::vector<std::string>()>;

struct DropWindow {
  std::chrono::milliseconds after{0};     // from start()
  std::chrono::milliseconds duration{0};  // how long the device is gone
};

struct PtyStreamOptions {
  std::filesystem::path link{};            // the symlink to create, e.g. dir/gnss.tty
  std::chrono::milliseconds period{1000};  // generator cadence
  std::string line_ending = "\r\n";        // NMEA and the WXT end lines with CR LF
  std::size_t max_backlog_bytes = 4096;    // unread bytes beyond which lines are dropped
  bool align_to_realtime = false;          // first tick 20 ms after a multiple of `period` on
                                           // CLOCK_REALTIME (a 1 Hz receiver reports whole seconds)
  std::optional<DropWindow> drop_for{};

  std::string validate() const;  // empty if valid, else what is wrong
};

struct PtyStreamStats {
  std::filesystem::path link;
  std::string slave_path;   // the pty behind the link now ("" while absent)
  bool present = false;     // the device exists (not vanished, not stopped)
  std::uint64_t ticks = 0;  // generator calls
  std::uint64_t lines_written = 0;
  std::uint64_t lines_dropped = 0;  // buffer full, backlog over the limit, or device absent
  std::uint64_t bytes_written = 0;
  std::uint64_t vanishings = 0;  // times the device went away
  std::string last_error;        // latest failure to recreate the pty, "" if none
};

class PtyStream {
 public:
  // Opens the pty and creates the link (replacing a stale symlink at that path). Throws
  // rv::Error naming the link if the options are invalid, the pty cannot be opened, or a
  // file that is not a symlink is in the way.
  PtyStream(boost::asio::io_context& io, PtyStreamOptions options, LineGenerator generator);
  ~PtyStream();  // stop()
  PtyStream(const PtyStream&) = delete;
  PtyStream& operator=(const PtyStream&) = delete;

  // Begins the schedule (the first tick after one period, or aligned) and the drop window.
  void start();
  // Cancels the timers, closes the pty and removes the link; idempotent.
  void stop();
  // The device goes away now for `duration`, then comes back behind the same link.
  void vanish_for(std::chrono::milliseconds duration);

  const std::filesystem::path& link() const noexcept;
  PtyStreamStats stats() const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;  // shared with pending timer handlers
};

}  // namespace rv::firmware::sensor_sim
