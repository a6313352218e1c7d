// libFuzzer target: arbitrary bytes as control-socket request lines (issue 22). Checks that
// nothing crashes, that every line gets either a request or one error reply, and that every
// reply is a single line of valid JSON with "ok" false and an "error" sentence, as the
// protocol promises (docs/formats/control-protocol.md).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <variant>

#include "rv/firmware/control_protocol.hpp"

using namespace rv::firmware;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::size_t start = 0;
  while (start <= bytes.size()) {
    const std::size_t end = std::min(bytes.find('\n', start), bytes.size());
    const auto parsed = parse_control_request(bytes.substr(start, end - start));
    if (const auto* failure = std::get_if<ControlParseError>(&parsed)) {
      const std::string line = reply_line(failure->reply);
      if (line.empty() || line.back() != '\n' || line.find('\n') != line.size() - 1)
        std::abort();
      const auto reply = nlohmann::json::parse(line, nullptr, false);
      if (reply.is_discarded() || !reply.is_object() || reply.value("ok", true) ||
          !reply["error"].is_string())
        std::abort();
    } else {
      const auto& request = std::get<ControlRequest>(parsed);
      if (request.limit && request.command != ControlCommand::captures)
        std::abort();
    }
    start = end + 1;
  }
  return 0;
}
