#include "rv/firmware/control_protocol.hpp"

#include <array>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace rv::firmware {

namespace {

constexpr std::array<std::pair<ControlCommand, std::string_view>, 6> kCommands{{
    {ControlCommand::status, "status"},
    {ControlCommand::fire, "fire"},
    {ControlCommand::captures, "captures"},
    {ControlCommand::cameras, "cameras"},
    {ControlCommand::sensors, "sensors"},
    {ControlCommand::shutdown, "shutdown"},
}};

std::string command_list() {
  std::string list;
  for (const auto& [command, name] : kCommands) {
    if (!list.empty())
      list += ", ";
    list += name;
  }
  return list;
}

ControlParseError fail(const nlohmann::json& id, const std::string& message) {
  return ControlParseError{make_error_reply(id, message)};
}

}  // namespace

std::string_view to_string(ControlCommand command) noexcept {
  for (const auto& [value, name] : kCommands)
    if (value == command)
      return name;
  return "?";
}

std::optional<ControlCommand> parse_control_command(std::string_view name) noexcept {
  for (const auto& [value, text] : kCommands)
    if (text == name)
      return value;
  return std::nullopt;
}

std::variant<ControlRequest, ControlParseError> parse_control_request(std::string_view line) {
  if (!line.empty() && line.back() == '\r')
    line.remove_suffix(1);
  if (line.size() > kMaxControlLineBytes)
    return ControlParseError{make_oversize_reply()};
  // A key given twice is refused (issue 22: {"cmd":"status","cmd":"fire"} fired, JSON parsers
  // keeping the last): the parser's callback sees every key of every object (RFC 8259 §4
  // leaves duplicates' meaning open, so a command must not depend on it).
  std::vector<std::set<std::string>> keys;
  std::optional<std::string> duplicate;
  const nlohmann::json::parser_callback_t check_keys = [&](int, nlohmann::json::parse_event_t event,
                                                           nlohmann::json& parsed) {
    using event_t = nlohmann::json::parse_event_t;
    if (event == event_t::object_start)
      keys.emplace_back();
    else if (event == event_t::object_end && !keys.empty())
      keys.pop_back();
    else if (event == event_t::key && !keys.empty() &&
             !keys.back().insert(parsed.get<std::string>()).second && !duplicate)
      duplicate = parsed.get<std::string>();
    return true;
  };
  const nlohmann::json request =
      nlohmann::json::parse(line, check_keys, /*allow_exceptions=*/false);
  if (request.is_discarded())
    return fail(nullptr, "the request is not valid JSON");
  if (duplicate)
    return fail(request.is_object() && request.contains("id") ? request.at("id") : nlohmann::json(),
                "field '" + *duplicate + "' is given twice in the request");
  if (!request.is_object())
    return fail(nullptr,
                "the request must be a JSON object such as {\"id\": 1, \"cmd\": \"status\"}");
  const nlohmann::json id = request.contains("id") ? request.at("id") : nlohmann::json();
  const auto cmd = request.find("cmd");
  if (cmd == request.end())
    return fail(id, "the request has no field 'cmd' (one of " + command_list() + ")");
  if (!cmd->is_string())
    return fail(id, "field 'cmd' must be a string (one of " + command_list() + "), got " +
                        std::string(cmd->type_name()));
  const auto command = parse_control_command(cmd->get_ref<const std::string&>());
  if (!command)
    return fail(id, "unknown command '" + cmd->get_ref<const std::string&>() +
                        "': expected one of " + command_list());
  ControlRequest parsed{id, *command, std::nullopt};
  for (const auto& [key, value] : request.items()) {
    if (key == "id" || key == "cmd")
      continue;
    if (*command == ControlCommand::captures && key == "limit") {
      if (!value.is_number_unsigned())
        return fail(id, "field 'limit' must be a non-negative integer, got " +
                            std::string(value.type_name()));
      parsed.limit = value.get<std::size_t>();
      continue;
    }
    return fail(id,
                "command '" + std::string(to_string(*command)) + "' takes no field '" + key + "'");
  }
  return parsed;
}

nlohmann::json make_ok_reply(const nlohmann::json& id, nlohmann::json fields) {
  nlohmann::json reply = nlohmann::json::object();
  reply["id"] = id;
  reply["ok"] = true;
  for (auto& [key, value] : fields.items()) {
    if (key == "id" || key == "ok")
      continue;
    reply[key] = std::move(value);
  }
  return reply;
}

nlohmann::json make_error_reply(const nlohmann::json& id, std::string_view message) {
  return nlohmann::json{{"id", id}, {"ok", false}, {"error", std::string(message)}};
}

nlohmann::json make_oversize_reply() {
  return make_error_reply(nullptr, "the request line is longer than " +
                                       std::to_string(kMaxControlLineBytes) +
                                       " bytes; closing the connection");
}

std::string reply_line(const nlohmann::json& reply) {
  return reply.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace rv::firmware
