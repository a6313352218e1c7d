#include "rv/firmware/control_client.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/local/stream_protocol.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/write.hpp>

#include <grp.h>
#include <sys/stat.h>

#include <cstdio>
#include <string>

#include "rv/core/error.hpp"
#include "rv/firmware/control_protocol.hpp"

namespace rv::firmware {

namespace asio = boost::asio;
using stream_protocol = asio::local::stream_protocol;

namespace {
// Who may use the socket, for a "permission denied": its group and mode, and what to do.
std::string permission_hint(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return "";
  const ::group* g = ::getgrgid(st.st_gid);
  const std::string name = g != nullptr ? g->gr_name : std::to_string(st.st_gid);
  return "; the socket belongs to group '" + name + "' (mode " +
         [&] {
           char mode[8];
           std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
           return std::string(mode);
         }() +
         "): add this user to it (usermod -aG " + name + " $USER, then log in again)";
}

// Runs one asynchronous operation on `io` for at most `timeout`; false when it did not finish
// (the socket is then closed, which cancels it).
template <typename Start>
bool finish_within(asio::io_context& io, stream_protocol::socket& socket,
                   std::chrono::milliseconds timeout, boost::system::error_code& error,
                   Start&& start) {
  bool done = false;
  io.restart();
  start([&](const boost::system::error_code& ec, auto&&...) {
    error = ec;
    done = true;
  });
  io.run_for(timeout);
  if (done)
    return true;
  boost::system::error_code ignored;
  socket.close(ignored);
  io.restart();
  io.run();
  return false;
}

std::string seconds(std::chrono::milliseconds t) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", static_cast<double>(t.count()) / 1000.0);
  return text;
}
}  // namespace

nlohmann::json send_control_request(const std::filesystem::path& socket_path,
                                    const nlohmann::json& request,
                                    std::chrono::milliseconds timeout) {
  const std::string where = "rigd's control socket '" + socket_path.string() + "'";
  asio::io_context io;
  stream_protocol::socket socket(io);
  boost::system::error_code error;
  // Every step with a deadline (asynchronous operations run for at most `timeout`): a daemon
  // that has stopped accepting or answering must not hang the client.
  if (!finish_within(io, socket, timeout, error, [&](auto handler) {
        socket.async_connect(stream_protocol::endpoint(socket_path.string()), handler);
      }))
    throw Error("no answer from " + where + " within " + seconds(timeout) +
                ": rigd is not accepting connections");
  if (error == asio::error::access_denied)
    throw Error("cannot connect to " + where + ": permission denied" +
                permission_hint(socket_path));
  if (error)
    throw Error("cannot connect to " + where + ": " + error.message() + " (is rigd running?)");
  const std::string line =
      request.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  if (!finish_within(io, socket, timeout, error,
                     [&](auto handler) { asio::async_write(socket, asio::buffer(line), handler); }))
    throw Error(where + " took no request within " + seconds(timeout));
  if (error)
    throw Error("cannot send the request to " + where + ": " + error.message());
  std::string reply_text;
  // Replies (a capture list) may be longer than requests; allow 64 MiB.
  std::size_t bytes = 0;
  if (!finish_within(io, socket, timeout, error, [&](auto handler) {
        asio::async_read_until(
            socket, asio::dynamic_buffer(reply_text, 64U << 20), '\n',
            [handler, &bytes](const boost::system::error_code& ec, std::size_t n) mutable {
              bytes = n;
              handler(ec);
            });
      }))
    throw Error("no reply from " + where + " within " + seconds(timeout) +
                " (a slow capture: give rigctl a longer --timeout)");
  if (error)
    throw Error("no reply from " + where + ": " + error.message());
  reply_text.resize(bytes - 1);
  nlohmann::json reply = nlohmann::json::parse(reply_text, nullptr, false);
  if (reply.is_discarded() || !reply.is_object())
    throw Error("the reply from " + where + " is not a JSON object");
  return reply;
}

}  // namespace rv::firmware
