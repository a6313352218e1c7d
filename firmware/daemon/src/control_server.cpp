#include "rv/firmware/control_server.hpp"

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/streambuf.hpp>
#include <boost/asio/write.hpp>

#include <grp.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <istream>
#include <string>
#include <system_error>
#include <utility>
#include <variant>

#include "rv/core/error.hpp"
#include "rv/core/logging.hpp"

namespace rv::firmware {

namespace asio = boost::asio;
using stream_protocol = asio::local::stream_protocol;

class ControlServer::Connection : public std::enable_shared_from_this<ControlServer::Connection> {
 public:
  Connection(ControlServer& server, stream_protocol::socket socket)
      : server_(server),
        socket_(std::move(socket)),
        buffer_(kMaxControlLineBytes + 1),
        grace_(server.io_) {}

  void start() { read_next(); }

  // At a stop: a busy connection closes after its reply; an idle one after a short grace, in
  // which a request the client has already sent (perhaps read, its completion not yet run) is
  // still read and answered — closing it at once would reset the client unanswered.
  void stop_when_idle() {
    closing_ = true;
    if (busy_)
      return;
    grace_.expires_after(std::chrono::milliseconds(200));
    grace_.async_wait([self = shared_from_this()](const boost::system::error_code& error) {
      if (!error && !self->busy_)
        self->close();
    });
  }

 private:
  void read_next() {
    if (closing_)
      return close();
    asio::async_read_until(
        socket_, buffer_, '\n',
        [self = shared_from_this()](const boost::system::error_code& error, std::size_t bytes) {
          self->on_read(error, bytes);
        });
  }

  void on_read(const boost::system::error_code& error, std::size_t bytes) {
    if (error == asio::error::not_found) {  // the buffer filled up without a newline
      return send(make_oversize_reply(), /*close_after=*/true);
    }
    if (error)
      return close();  // EOF, reset, or cancelled by stop()
    std::string line(bytes, '\0');
    std::istream stream(&buffer_);
    stream.read(line.data(), static_cast<std::streamsize>(bytes));
    line.pop_back();  // the '\n'
    auto parsed = parse_control_request(line);
    if (auto* failure = std::get_if<ControlParseError>(&parsed))
      return send(std::move(failure->reply), false);
    busy_ = true;
    const auto& request = std::get<ControlRequest>(parsed);
    // The event loop must not run out of work while a reply is being made elsewhere (a fire on
    // the rig thread): a stop in the meantime would end io.run() and close this connection
    // before the reply, though the capture was stored (issue 22: "no reply … End of file" for
    // a fire during shutdown). The guard lives until the reply's write has been started.
    auto work =
        std::make_shared<asio::executor_work_guard<asio::any_io_executor>>(socket_.get_executor());
    auto respond = [self = shared_from_this(), work](nlohmann::json reply) {
      asio::post(self->socket_.get_executor(), [self, work, reply = std::move(reply)]() mutable {
        self->send(std::move(reply), false);
        work->reset();
      });
    };
    try {
      server_.handler_(request, std::move(respond));
    } catch (const std::exception& failure) {
      send(make_error_reply(request.id, failure.what()), false);
    }
  }

  void send(nlohmann::json reply, bool close_after) {
    busy_ = true;
    out_ = reply_line(reply);
    asio::async_write(socket_, asio::buffer(out_),
                      [self = shared_from_this(), close_after](
                          const boost::system::error_code& error, std::size_t) {
                        self->busy_ = false;
                        if (error || close_after)
                          return self->close();
                        self->read_next();
                      });
  }

  void close() {
    boost::system::error_code ignored;
    grace_.cancel();
    socket_.shutdown(stream_protocol::socket::shutdown_both, ignored);
    socket_.close(ignored);
    server_.connections_.erase(shared_from_this());
  }

  ControlServer& server_;
  stream_protocol::socket socket_;
  asio::streambuf buffer_;
  asio::steady_timer grace_;
  std::string out_;
  bool busy_ = false;
  bool closing_ = false;
};

namespace {

// True if a daemon answers on `path` (then the socket is not stale).
bool someone_listens(asio::io_context& io, const std::filesystem::path& path) {
  stream_protocol::socket probe(io);
  boost::system::error_code error;
  probe.connect(stream_protocol::endpoint(path.string()), error);
  return !error;
}

}  // namespace

void check_control_group_exists(const ControlSocketOptions& options) {
  if (options.group && ::getgrnam(options.group->c_str()) == nullptr)
    throw Error({.field = "control.group",
                 .expected = "a group of this machine (getent group)",
                 .got = *options.group},
                "cannot give the control socket '" + options.path.string() + "' to group '" +
                    *options.group + "': no such group");
}

void check_control_socket_available(asio::io_context& io, const ControlSocketOptions& options) {
  std::error_code fs_error;
  if (std::filesystem::is_socket(std::filesystem::symlink_status(options.path, fs_error)) &&
      someone_listens(io, options.path))
    throw Error("another daemon is listening on the control socket '" + options.path.string() +
                "'; stop it first");
  check_control_group_exists(options);
}

ControlServer::ControlServer(asio::io_context& io, ControlSocketOptions options, Handler handler)
    : io_(io),
      options_(std::move(options)),
      handler_(std::move(handler)),
      acceptor_(io),
      retry_timer_(io) {
  const std::string where = "control socket '" + options_.path.string() + "'";
  std::error_code fs_error;
  if (options_.path.has_parent_path())
    std::filesystem::create_directories(options_.path.parent_path(), fs_error);
  if (fs_error)
    throw Error("cannot create the directory of the " + where + ": " + fs_error.message());
  if (std::filesystem::is_socket(std::filesystem::symlink_status(options_.path, fs_error))) {
    if (someone_listens(io_, options_.path))
      throw Error("another daemon is listening on the " + where + "; stop it first");
    std::filesystem::remove(options_.path, fs_error);
  }
  boost::system::error_code error;
  acceptor_.open(stream_protocol(), error);
  if (!error)
    acceptor_.bind(stream_protocol::endpoint(options_.path.string()), error);
  if (error)
    throw Error("cannot bind the " + where + ": " + error.message());
  if (::chmod(options_.path.c_str(), static_cast<mode_t>(options_.mode & 07777)) != 0)
    throw_system_error(errno, "cannot set the mode of the " + where);
  if (options_.group) {
    check_control_group_exists(options_);
    const ::group* entry = ::getgrnam(options_.group->c_str());
    if (entry == nullptr)
      throw Error("cannot give the " + where + " to group '" + *options_.group +
                  "': no such group");
    if (::chown(options_.path.c_str(), static_cast<uid_t>(-1), entry->gr_gid) != 0)
      throw_system_error(errno, "cannot give the " + where + " to group '" + *options_.group + "'");
  }
  acceptor_.listen(asio::socket_base::max_listen_connections, error);
  if (error)
    throw Error("cannot listen on the " + where + ": " + error.message());
  accept_next();
}

ControlServer::~ControlServer() {
  boost::system::error_code ignored;
  retry_timer_.cancel();
  acceptor_.close(ignored);
  connections_.clear();
  std::error_code fs_ignored;
  std::filesystem::remove(options_.path, fs_ignored);
}

void ControlServer::accept_next() {
  acceptor_.async_accept(
      [this](const boost::system::error_code& error, stream_protocol::socket socket) {
        if (stopping_ || error == asio::error::operation_aborted)
          return;  // closed by stop()
        if (error)
          return retry_accept_after(error);
        retry_delay_ = std::chrono::milliseconds(10);
        auto connection = std::make_shared<Connection>(*this, std::move(socket));
        connections_.insert(connection);
        connection->start();
        accept_next();
      });
}

void ControlServer::retry_accept_after(const boost::system::error_code& error) {
  ++failed_accepts_;
  // Once per failure streak, not per retry: an EMFILE lasts as long as the descriptors do.
  if (retry_delay_ == std::chrono::milliseconds(10))
    spdlog::warn("rigd: control socket '{}': accept failed ({}); retrying", options_.path.string(),
                 error.message());
  retry_timer_.expires_after(retry_delay_);
  retry_delay_ = std::min(2 * retry_delay_, std::chrono::milliseconds(1000));
  retry_timer_.async_wait([this](const boost::system::error_code& cancelled) {
    if (cancelled || stopping_)
      return;
    accept_next();
  });
}

void ControlServer::stop() {
  stopping_ = true;
  boost::system::error_code ignored;
  retry_timer_.cancel();
  // Clients already queued in the backlog connected before the stop: take them, so that a
  // request they have sent is answered (closing the acceptor would reset them unanswered).
  acceptor_.non_blocking(true, ignored);
  for (;;) {
    boost::system::error_code error;
    stream_protocol::socket socket(io_);
    acceptor_.accept(socket, error);
    if (error)
      break;  // would_block: the backlog is empty
    auto connection = std::make_shared<Connection>(*this, std::move(socket));
    connections_.insert(connection);
    connection->start();
  }
  acceptor_.close(ignored);
  const auto open = connections_;  // stop_when_idle may erase from the set
  for (const auto& connection : open)
    connection->stop_when_idle();
}

}  // namespace rv::firmware
