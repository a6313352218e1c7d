#pragma once
// A blocking client of rigd's control socket (rigctl, and the tests): connect, send one
// request line, read one reply line.
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>

namespace rv::firmware {

// How long a client waits for rigd to take and answer a request (a fire waits for the capture
// to be stored: give it longer).
inline constexpr std::chrono::milliseconds kDefaultControlTimeout{10'000};

// Sends `request` to the daemon listening on `socket_path` and returns its reply. Throws
// rv::Error with one sentence when nobody listens there ("is rigd running?"), the socket's
// permissions keep this user out (naming its owner group), no reply comes within `timeout`
// (connect, send and receive each), the connection breaks, or the reply is not a JSON object.
nlohmann::json send_control_request(const std::filesystem::path& socket_path,
                                    const nlohmann::json& request,
                                    std::chrono::milliseconds timeout = kDefaultControlTimeout);

}  // namespace rv::firmware
