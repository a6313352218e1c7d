#pragma once
// Lines from a serial device (an NMEA GNSS receiver, a Vaisala WXT) through
// boost::asio::serial_port: 8N1, no flow control, raw mode (Asio's open() clears ICANON,
// ECHO, ICRNL, OPOST, ...). When the device fails to open or goes away (read error, EOF,
// EIO/ENXIO from an unplugged USB adapter) the source reports `disconnected` with the
// reason, and reopens the same path after a backoff on the io_context's timers; use a
// stable path (/dev/serial/by-id/..., a udev symlink) so a re-enumerated adapter is found.
// docs/reference/rigd-transport-geodesy.md documents states, limits and counters.
#include <cstddef>
#include <memory>
#include <string>

#include <boost/asio/io_context.hpp>

#include "rv/firmware/transport/line_source.hpp"
#include "rv/firmware/transport/reconnect_backoff.hpp"

namespace rv::firmware::transport {

struct SerialLineOptions {
  std::string device;                 // e.g. "/dev/ttyACM0"
  unsigned baud = 4800;               // NMEA 0183 default; a WXT5x0 uses 19200
  std::size_t max_line_bytes = 4096;  // longer lines are discarded and counted
  std::size_t read_chunk_bytes = 1024;
  BackoffPolicy backoff{};
  MonotonicClock clock{};  // empty: CLOCK_MONOTONIC

  std::string validate() const;  // empty if valid, else what is wrong
};

class SerialLineSource final : public LineSource {
 public:
  // Throws rv::Error if the options are invalid (an empty device, baud 0, ...); a device
  // that is absent is not an error here but a `disconnected` state after start().
  SerialLineSource(boost::asio::io_context& io, SerialLineOptions options, LineHandler on_line,
                   StatusHandler on_status = {});
  ~SerialLineSource() override;
  SerialLineSource(const SerialLineSource&) = delete;
  SerialLineSource& operator=(const SerialLineSource&) = delete;

  void start() override;
  void stop() override;
  LineSourceStats stats() const override;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;  // shared with pending handlers, which outlive stop()
};

}  // namespace rv::firmware::transport
