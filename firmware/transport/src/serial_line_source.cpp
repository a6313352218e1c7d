#include "rv/firmware/transport/serial_line_source.hpp"

#include <boost/asio/post.hpp>
#include <boost/asio/serial_port.hpp>
#include <boost/asio/steady_timer.hpp>

#include <chrono>
#include <utility>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/firmware/transport/line_intake.hpp"

namespace rv::firmware::transport {

namespace asio = boost::asio;

std::string SerialLineOptions::validate() const {
  if (device.empty())
    return "the serial device path is empty";
  if (baud == 0)
    return "the baud rate of '" + device + "' must be positive";
  if (max_line_bytes == 0)
    return "max_line_bytes of '" + device + "' must be positive";
  if (read_chunk_bytes == 0)
    return "read_chunk_bytes of '" + device + "' must be positive";
  return backoff.validate();
}

struct SerialLineSource::Impl : std::enable_shared_from_this<SerialLineSource::Impl> {
  Impl(asio::io_context& io, SerialLineOptions opts, LineHandler on_line, StatusHandler on_status)
      : options(std::move(opts)),
        name("serial device '" + options.device + "'"),
        port(io),
        retry_timer(io),
        backoff(options.backoff),
        intake(name, options.max_line_bytes, options.clock, std::move(on_line),
               std::move(on_status)),
        chunk(options.read_chunk_bytes) {}

  void start() {
    if (running)
      return;
    running = true;
    backoff.reset();
    asio::post(port.get_executor(), [self = shared_from_this(), generation = generation] {
      if (self->running && generation == self->generation)
        self->try_open();
    });
  }

  // `notify`: report the `stopped` state (not from the destructor, whose owner may be
  // half-destroyed).
  void stop(bool notify) {
    if (!notify)
      intake.detach_handlers();
    if (!running)
      return;
    running = false;
    ++generation;
    retry_timer.cancel();
    boost::system::error_code ignored;
    port.close(ignored);
    intake.set_stopped(name + " is stopped");
  }

  void try_open() {
    intake.set_connecting("opening " + name);
    boost::system::error_code error;
    port.open(options.device, error);
    const char* step = "open";
    if (!error) {
      step = "configure";
      using serial = asio::serial_port_base;
      port.set_option(serial::baud_rate(options.baud), error);
      if (!error)
        port.set_option(serial::character_size(8), error);
      if (!error)
        port.set_option(serial::parity(serial::parity::none), error);
      if (!error)
        port.set_option(serial::stop_bits(serial::stop_bits::one), error);
      if (!error)
        port.set_option(serial::flow_control(serial::flow_control::none), error);
    }
    if (error) {
      boost::system::error_code ignored;
      port.close(ignored);
      return fail("cannot " + std::string(step) + " " + name + ": " + error.message());
    }
    intake.set_connected("opened " + name + " at " + std::to_string(options.baud) + " baud, 8N1");
    read_next();
  }

  void read_next() {
    port.async_read_some(asio::buffer(chunk),
                         [self = shared_from_this(), generation = generation](
                             const boost::system::error_code& error, std::size_t bytes) {
                           self->on_read(generation, error, bytes);
                         });
  }

  void on_read(std::uint64_t read_generation, const boost::system::error_code& error,
               std::size_t bytes) {
    if (!running || read_generation != generation)
      return;  // stopped or a stale read
    if (bytes > 0 && intake.on_bytes(std::string_view(chunk.data(), bytes)) > 0)
      backoff.reset();  // lines flow again: the next failure retries quickly
    if (error) {
      boost::system::error_code ignored;
      port.close(ignored);
      const std::string what = error == asio::error::eof
                                   ? name + " was closed (end of file)"
                                   : "reading " + name + " failed: " + error.message();
      return fail(what);
    }
    read_next();
  }

  void fail(std::string reason) {
    ++generation;
    const std::int64_t delay_ms = backoff.next_delay_ms();
    intake.set_disconnected(std::move(reason) + "; retrying in " + std::to_string(delay_ms) +
                            " ms");
    retry_timer.expires_after(std::chrono::milliseconds(delay_ms));
    retry_timer.async_wait([self = shared_from_this(),
                            generation = generation](const boost::system::error_code& error) {
      if (error || !self->running || generation != self->generation)
        return;
      self->try_open();
    });
  }

  SerialLineOptions options;
  std::string name;
  asio::serial_port port;
  asio::steady_timer retry_timer;
  ReconnectBackoff backoff;
  LineIntake intake;
  std::vector<char> chunk;
  bool running = false;
  std::uint64_t generation = 0;  // bumped on each close, so late handlers do nothing
};

namespace {
SerialLineOptions checked(SerialLineOptions options) {
  if (const std::string problem = options.validate(); !problem.empty())
    throw Error("invalid serial line source: " + problem);
  return options;
}
}  // namespace

SerialLineSource::SerialLineSource(asio::io_context& io, SerialLineOptions options,
                                   LineHandler on_line, StatusHandler on_status)
    : impl_(std::make_shared<Impl>(io, checked(std::move(options)), std::move(on_line),
                                   std::move(on_status))) {}

SerialLineSource::~SerialLineSource() {
  impl_->stop(/*notify=*/false);
}

void SerialLineSource::start() {
  impl_->start();
}
void SerialLineSource::stop() {
  impl_->stop(/*notify=*/true);
}
LineSourceStats SerialLineSource::stats() const {
  return impl_->intake.stats();
}

}  // namespace rv::firmware::transport
