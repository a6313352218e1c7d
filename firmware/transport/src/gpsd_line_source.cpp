#include "rv/firmware/transport/gpsd_line_source.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>

#include <array>
#include <chrono>
#include <concepts>
#include <utility>

#include "rv/core/error.hpp"
#include "rv/firmware/transport/line_intake.hpp"

namespace rv::firmware::transport {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

std::string GpsdLineOptions::validate() const {
  if (host.empty())
    return "the gpsd host is empty";
  if (port == 0)
    return "the gpsd port must be in 1..65535";
  if (max_line_bytes == 0)
    return "max_line_bytes must be positive";
  if (connect_timeout_ms < 1)
    return "connect_timeout_ms must be positive";
  return backoff.validate();
}

struct GpsdLineSource::Impl : std::enable_shared_from_this<GpsdLineSource::Impl> {
  Impl(asio::io_context& io, GpsdLineOptions opts, LineHandler on_line, StatusHandler on_status)
      : options(std::move(opts)),
        name("gpsd at " + options.host + ":" + std::to_string(options.port)),
        resolver(io),
        socket(io),
        retry_timer(io),
        connect_timer(io),
        backoff(options.backoff),
        intake(name, options.max_line_bytes, options.clock, std::move(on_line),
               std::move(on_status)) {}

  void start() {
    if (running)
      return;
    running = true;
    backoff.reset();
    asio::post(socket.get_executor(), [self = shared_from_this(), generation = generation] {
      if (self->running && generation == self->generation)
        self->try_connect();
    });
  }

  void stop(bool notify) {
    if (!notify)
      intake.detach_handlers();
    if (!running)
      return;
    running = false;
    close();
    retry_timer.cancel();
    intake.set_stopped(name + " is stopped");
  }

  void close() {
    ++generation;
    resolver.cancel();
    connect_timer.cancel();
    boost::system::error_code ignored;
    socket.close(ignored);
  }

  // A completion handler that runs only while its connection attempt is current (stop() or a
  // failure bumps the generation). Constrained, so Asio's overload checks see its signature.
  template <typename Handler>
  struct Current {
    std::shared_ptr<Impl> self;
    std::uint64_t generation;
    Handler handler;

    template <typename... Args>
    requires std::invocable<Handler&, Args...>
    void operator()(Args&&... args) {
      if (!self->running || generation != self->generation)
        return;
      handler(std::forward<Args>(args)...);
    }
  };
  template <typename Handler>
  Current<Handler> current(Handler handler) {
    return Current<Handler>{shared_from_this(), generation, std::move(handler)};
  }

  void try_connect() {
    intake.set_connecting("connecting to " + name);
    watch_sent = false;
    connect_timer.expires_after(std::chrono::milliseconds(options.connect_timeout_ms));
    connect_timer.async_wait(current([this](const boost::system::error_code& error) {
      if (!error)
        fail("connecting to " + name + " timed out after " +
             std::to_string(options.connect_timeout_ms) + " ms");
    }));
    resolver.async_resolve(
        options.host, std::to_string(options.port),
        current([this](const boost::system::error_code& error, tcp::resolver::results_type found) {
          if (error)
            return fail("cannot resolve " + name + ": " + error.message());
          asio::async_connect(
              socket, found,
              current([this](const boost::system::error_code& connect_error, const tcp::endpoint&) {
                if (connect_error)
                  return fail("cannot connect to " + name + ": " + connect_error.message());
                connect_timer.cancel();
                intake.set_connected("connected to " + name);
                read_next();
              }));
        }));
  }

  void read_next() {
    socket.async_read_some(
        asio::buffer(chunk),
        current([this](const boost::system::error_code& error, std::size_t bytes) {
          if (bytes > 0 && intake.on_bytes(std::string_view(chunk.data(), bytes)) > 0) {
            backoff.reset();
            if (!watch_sent)
              send_watch();  // the first line is gpsd's VERSION banner
          }
          if (error)
            return fail(error == asio::error::eof
                            ? name + " closed the connection"
                            : "reading from " + name + " failed: " + error.message());
          read_next();
        }));
  }

  void send_watch() {
    watch_sent = true;
    asio::async_write(socket, asio::buffer(options.watch_command),
                      current([this](const boost::system::error_code& error, std::size_t) {
                        if (error)
                          fail("sending WATCH to " + name + " failed: " + error.message());
                      }));
  }

  void fail(std::string reason) {
    close();
    const std::int64_t delay_ms = backoff.next_delay_ms();
    intake.set_disconnected(std::move(reason) + "; retrying in " + std::to_string(delay_ms) +
                            " ms");
    retry_timer.expires_after(std::chrono::milliseconds(delay_ms));
    retry_timer.async_wait(current([this](const boost::system::error_code& error) {
      if (!error)
        try_connect();
    }));
  }

  GpsdLineOptions options;
  std::string name;
  tcp::resolver resolver;
  tcp::socket socket;
  asio::steady_timer retry_timer;
  asio::steady_timer connect_timer;
  ReconnectBackoff backoff;
  LineIntake intake;
  std::array<char, 4096> chunk{};
  bool running = false;
  bool watch_sent = false;
  std::uint64_t generation = 0;  // bumped on each close, so late handlers do nothing
};

namespace {
GpsdLineOptions checked(GpsdLineOptions options) {
  if (const std::string problem = options.validate(); !problem.empty())
    throw Error("invalid gpsd line source: " + problem);
  return options;
}
}  // namespace

GpsdLineSource::GpsdLineSource(asio::io_context& io, GpsdLineOptions options, LineHandler on_line,
                               StatusHandler on_status)
    : impl_(std::make_shared<Impl>(io, checked(std::move(options)), std::move(on_line),
                                   std::move(on_status))) {}

GpsdLineSource::~GpsdLineSource() {
  impl_->stop(/*notify=*/false);
}

void GpsdLineSource::start() {
  impl_->start();
}
void GpsdLineSource::stop() {
  impl_->stop(/*notify=*/true);
}
LineSourceStats GpsdLineSource::stats() const {
  return impl_->intake.stats();
}

}  // namespace rv::firmware::transport
