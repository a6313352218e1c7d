#pragma once
// rigd's control protocol, without any socket: one JSON object per line (docs/formats/
// control-protocol.md). A request is {"id": any, "cmd": NAME, ...}; a reply carries the same
// id and "ok": true with the command's fields, or "ok": false with "error": one sentence.
// Parsing never throws: every bad line becomes an error reply, so the socket code only
// moves bytes. Pure functions, unit-tested without a daemon.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace rv::firmware {

// Longest request line accepted, without its '\n'. A longer line is answered with an error
// and the connection is closed (the rest of the line cannot be resynchronised cheaply).
inline constexpr std::size_t kMaxControlLineBytes = 64 * 1024;

enum class ControlCommand { status, fire, captures, cameras, sensors, shutdown };
std::string_view to_string(ControlCommand command) noexcept;
std::optional<ControlCommand> parse_control_command(std::string_view name) noexcept;

struct ControlRequest {
  nlohmann::json id;  // echoed verbatim (null when the request had none)
  ControlCommand command = ControlCommand::status;
  // captures: how many of the most recent captures to list (absent: all).
  std::optional<std::size_t> limit{};
};

// A line that is not a valid request: the reply to send back (ok: false).
struct ControlParseError {
  nlohmann::json reply;
};

// Parses one line (without '\n'; a trailing '\r' is tolerated).
std::variant<ControlRequest, ControlParseError> parse_control_request(std::string_view line);

nlohmann::json make_ok_reply(const nlohmann::json& id,
                             nlohmann::json fields = nlohmann::json::object());
nlohmann::json make_error_reply(const nlohmann::json& id, std::string_view message);
// The reply to a line longer than kMaxControlLineBytes.
nlohmann::json make_oversize_reply();

// One reply as a line: compact JSON, invalid UTF-8 replaced, '\n' at the end.
std::string reply_line(const nlohmann::json& reply);

}  // namespace rv::firmware
