#pragma once
// The control socket of rigd: a UNIX stream socket (never TCP) on the event loop, JSON lines
// in both directions (control_protocol.hpp). Many clients at once; each connection has at
// most one request in flight (the next line is read once its reply is written). A line over
// kMaxControlLineBytes gets an error reply and the connection is closed; any other bad line
// gets an error reply and the connection stays usable. A failed accept() (the process out of
// file descriptors, EMFILE; the system's, ENFILE; a client gone before it was accepted) is
// logged and retried after a pause that doubles from 10 ms to 1 s: the server keeps serving
// once descriptors are free again (issue 22: one EMFILE had stopped it for good while rigd
// went on answering the watchdog).
#include <boost/asio/io_context.hpp>
#include <boost/asio/local/stream_protocol.hpp>
#include <boost/asio/steady_timer.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "rv/firmware/control_protocol.hpp"

namespace rv::firmware {

struct ControlSocketOptions {
  std::filesystem::path path;
  unsigned mode = 0660;              // permission bits of the socket file
  std::optional<std::string> group;  // group that owns it (getgrnam); absent: the daemon's
};

// What would make the socket refuse to start, checked without touching it: a daemon already
// listening on the path (rv::Error "another daemon is listening …"), a group that does not
// exist on this machine. rigd checks this before it creates or resumes a session (issue 22: a
// refused start had left a session with a daemon_started event).
void check_control_socket_available(boost::asio::io_context& io,
                                    const ControlSocketOptions& options);
// The group part alone (for `rigd --check-config`, where a running daemon is no error).
void check_control_group_exists(const ControlSocketOptions& options);

class ControlServer {
 public:
  // Sends one reply; may be called from any thread, exactly once per request.
  using Responder = std::function<void(nlohmann::json reply)>;
  using Handler = std::function<void(const ControlRequest& request, Responder respond)>;

  // Creates the parent directory if needed, removes a stale socket file (one nobody
  // listens on), binds, sets mode and group, listens. Throws rv::Error naming the path when
  // it cannot, or when another daemon is listening there.
  ControlServer(boost::asio::io_context& io, ControlSocketOptions options, Handler handler);
  ~ControlServer();  // closes everything and removes the socket file
  ControlServer(const ControlServer&) = delete;
  ControlServer& operator=(const ControlServer&) = delete;

  // Stops accepting; idle connections close now, busy ones after their reply is written.
  // Must be called on the event loop's thread.
  void stop();
  const std::filesystem::path& path() const noexcept { return options_.path; }
  // accept() failures so far (each retried).
  std::size_t failed_accepts() const noexcept { return failed_accepts_; }

  class Connection;

 private:
  void accept_next();
  void retry_accept_after(const boost::system::error_code& error);

  boost::asio::io_context& io_;
  ControlSocketOptions options_;
  Handler handler_;
  boost::asio::local::stream_protocol::acceptor acceptor_;
  std::set<std::shared_ptr<Connection>> connections_;
  boost::asio::steady_timer retry_timer_;
  std::chrono::milliseconds retry_delay_{10};
  std::size_t failed_accepts_ = 0;
  bool stopping_ = false;
  friend class Connection;
};

}  // namespace rv::firmware
