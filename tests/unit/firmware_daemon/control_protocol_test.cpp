#include <doctest/doctest.h>

#include <string>
#include <variant>

#include "rv/firmware/control_protocol.hpp"

namespace fw = rv::firmware;
using nlohmann::json;

namespace {

// The error reply for `line`, or a failed check if it parsed.
json error_for(const std::string& line) {
  auto parsed = fw::parse_control_request(line);
  REQUIRE_MESSAGE(std::holds_alternative<fw::ControlParseError>(parsed), "line: " << line);
  return std::get<fw::ControlParseError>(parsed).reply;
}

}  // namespace

TEST_CASE("every command parses and its id is echoed") {
  for (const char* name : {"status", "fire", "captures", "cameras", "sensors", "shutdown"}) {
    const json request{{"id", {{"nested", 7}}}, {"cmd", name}};
    auto parsed = fw::parse_control_request(request.dump());
    REQUIRE(std::holds_alternative<fw::ControlRequest>(parsed));
    const auto& value = std::get<fw::ControlRequest>(parsed);
    CHECK(fw::to_string(value.command) == name);
    CHECK(value.id == json{{"nested", 7}});
  }
  auto parsed = fw::parse_control_request("{\"cmd\":\"captures\",\"limit\":3}\r");
  REQUIRE(std::holds_alternative<fw::ControlRequest>(parsed));
  CHECK(std::get<fw::ControlRequest>(parsed).id.is_null());
  CHECK(std::get<fw::ControlRequest>(parsed).limit == 3U);
}

TEST_CASE("bad lines get one-sentence error replies") {
  struct Case {
    std::string line;
    std::string message_part;
    json id;
  };
  const Case cases[] = {
      {"", "not valid JSON", nullptr},
      {"{\"id\": 1, \"cmd\": ", "not valid JSON", nullptr},
      {"not json at all", "not valid JSON", nullptr},
      {"[1, 2]", "must be a JSON object", nullptr},
      {"\"status\"", "must be a JSON object", nullptr},
      {"{\"id\": 4}", "no field 'cmd'", 4},
      {"{\"id\": 5, \"cmd\": 3}", "field 'cmd' must be a string", 5},
      {"{\"id\": 6, \"cmd\": null}", "field 'cmd' must be a string", 6},
      {"{\"id\": 7, \"cmd\": \"launch\"}", "unknown command 'launch'", 7},
      {"{\"id\": 8, \"cmd\": \"STATUS\"}", "unknown command 'STATUS'", 8},
      {"{\"id\": 9, \"cmd\": \"captures\", \"limit\": \"all\"}", "field 'limit' must be", 9},
      {"{\"id\": 10, \"cmd\": \"captures\", \"limit\": -1}", "field 'limit' must be", 10},
      {"{\"id\": 11, \"cmd\": \"fire\", \"force\": true}", "takes no field 'force'", 11},
      // A key twice is refused, not resolved by the parser's last-wins (issue 22: this fired).
      {"{\"id\": 12, \"cmd\": \"status\", \"cmd\": \"fire\"}", "field 'cmd' is given twice", 12},
      {"{\"id\": 13, \"id\": 14, \"cmd\": \"status\"}", "field 'id' is given twice", 14},
      {"{\"id\": 15, \"cmd\": \"captures\", \"limit\": 1, \"limit\": 2}",
       "field 'limit' is given twice", 15},
  };
  for (const auto& c : cases) {
    CAPTURE(c.line);
    const json reply = error_for(c.line);
    CHECK(reply["ok"] == false);
    CHECK(reply["id"] == c.id);
    const std::string message = reply["error"].get<std::string>();
    CHECK(message.find(c.message_part) != std::string::npos);
    CHECK(message.find('\n') == std::string::npos);
  }
}

TEST_CASE("a line over the limit is refused and says so") {
  const std::string huge = "{\"id\":1,\"cmd\":\"status\",\"pad\":\"" +
                           std::string(fw::kMaxControlLineBytes, 'x') + "\"}";
  const json reply = error_for(huge);
  CHECK(reply["ok"] == false);
  CHECK(reply["error"].get<std::string>().find("longer than 65536 bytes") != std::string::npos);
}

TEST_CASE("replies are single lines, also with invalid UTF-8 in them") {
  const json reply = fw::make_error_reply("a\nb", std::string("bad \xff byte"));
  const std::string line = fw::reply_line(reply);
  CHECK(line.back() == '\n');
  CHECK(line.find('\n') == line.size() - 1);
  CHECK(json::parse(line)["id"] == "a\nb");
  const json ok = fw::make_ok_reply(3, {{"ok", false}, {"id", 9}, {"x", 1}});
  CHECK(ok["ok"] == true);
  CHECK(ok["id"] == 3);
  CHECK(ok["x"] == 1);
}

TEST_CASE("invalid UTF-8 in a request is an error, not a crash") {
  const json reply = error_for(std::string("{\"id\":1,\"cmd\":\"\xff\xfe\"}"));
  CHECK(reply["ok"] == false);
}
