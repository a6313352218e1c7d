#include "rv/core/json_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

namespace rv {
namespace {

// nlohmann's what() without its "[json.exception.parse_error.101] parse error at line 1,
// column 7: " prefix: the position is in the message already.
std::string parse_error_reason(const std::string& message) {
  const auto column = message.find("column ");
  const auto colon = column == std::string::npos ? column : message.find(": ", column);
  if (colon != std::string::npos)
    return message.substr(colon + 2);
  const auto bracket = message.find("] ");
  return bracket == std::string::npos ? message : message.substr(bracket + 2);
}

}  // namespace

TextPosition text_position(std::string_view text, std::size_t offset) noexcept {
  TextPosition position;
  const std::size_t end = std::min(offset, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++position.line;
      position.column = 1;
    } else {
      ++position.column;
    }
  }
  return position;
}

std::string json_for_message(const nlohmann::json& value) {
  constexpr std::size_t kMaxShown = 60;
  std::string text = value.dump();
  if (text.size() > kMaxShown)
    text = text.substr(0, kMaxShown) + "...";
  return text;
}

JsonReader::JsonReader(std::shared_ptr<const State> state, const nlohmann::json* node,
                       std::string path)
    : state_(std::move(state)), node_(node), path_(std::move(path)) {}

JsonReader JsonReader::parse_string(std::string_view text, std::string file_name,
                                    std::string subject) {
  auto document = std::make_shared<nlohmann::json>();
  try {
    *document = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    // error.byte is the 1-based position of the character that stopped the parser
    // (text.size() + 1 at an unexpected end of input).
    const auto where = text_position(text, error.byte > 0 ? error.byte - 1 : 0);
    throw Error({.file = file_name, .line = where.line, .column = where.column},
                "malformed JSON: " + parse_error_reason(error.what()));
  } catch (const nlohmann::json::exception& error) {  // e.g. out_of_range 406: number overflow
    throw Error({.file = file_name}, "malformed JSON: " + parse_error_reason(error.what()));
  }
  const nlohmann::json* root = document.get();
  auto state =
      std::make_shared<State>(State{std::move(document), std::move(file_name), std::move(subject)});
  return JsonReader(std::move(state), root, "");
}

JsonReader JsonReader::parse_file(const std::filesystem::path& path, std::string subject) {
  const std::string file = path.string();
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored))
    throw Error({.file = file}, "is a directory, not a JSON file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Error({.file = file}, std::string("cannot open JSON file: ") + std::strerror(errno));
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad())
    throw Error({.file = file}, "cannot read JSON file");
  return parse_string(text, file, std::move(subject));
}

JsonReader JsonReader::view(const nlohmann::json& document, std::string file_name,
                            std::string subject) {
  auto state = std::make_shared<State>(State{nullptr, std::move(file_name), std::move(subject)});
  return JsonReader(std::move(state), &document, "");
}

std::string JsonReader::field(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

JsonReader JsonReader::child(const nlohmann::json& node, std::string path) const {
  return JsonReader(state_, &node, std::move(path));
}

void JsonReader::fail(std::string_view key, std::string description, std::string expected,
                      std::string got) const {
  throw Error({.file = state_->file,
               .field = path_for(key),
               .expected = std::move(expected),
               .got = std::move(got)},
              std::move(description));
}

void JsonReader::bad(std::string_view key, std::string expected, std::string got) const {
  fail(key, "bad " + state_->subject, std::move(expected), std::move(got));
}

bool JsonReader::contains(std::string_view key) const {
  if (!node_->is_object())
    return false;
  const auto it = node_->find(key);
  return it != node_->end() && !it->is_null();
}

const nlohmann::json& JsonReader::member(std::string_view key, std::string_view what) const {
  if (!node_->is_object())
    fail("", "bad " + state_->subject, "an object", json_for_message(*node_));
  const auto it = node_->find(key);
  if (it == node_->end() || it->is_null())
    fail(key, "incomplete " + state_->subject, std::string(what), "missing");
  return *it;
}

JsonReader JsonReader::at(std::string_view key, std::string_view what) const {
  return child(member(key, what), field(key));
}

JsonReader JsonReader::object(std::string_view key) const {
  const nlohmann::json& value = member(key, "an object");
  if (!value.is_object())
    bad(key, "an object", json_for_message(value));
  return child(value, field(key));
}

std::optional<JsonReader> JsonReader::optional_object(std::string_view key) const {
  if (!contains(key))
    return std::nullopt;
  return object(key);
}

std::vector<JsonReader> JsonReader::array(std::string_view key) const {
  return at(key, "an array").elements();
}

std::vector<JsonReader> JsonReader::elements() const {
  if (!node_->is_array())
    bad("", "an array", json_for_message(*node_));
  std::vector<JsonReader> out;
  out.reserve(node_->size());
  for (std::size_t i = 0; i < node_->size(); ++i)
    out.push_back(child((*node_)[i], path_ + "[" + std::to_string(i) + "]"));
  return out;
}

double JsonReader::as_number() const {
  if (!node_->is_number())
    bad("", "a number", node_->is_null() ? "missing" : json_for_message(*node_));
  const double value = node_->get<double>();
  if (!std::isfinite(value))
    bad("", "a finite number", json_for_message(*node_));
  return value;
}

double JsonReader::number(std::string_view key) const {
  return at(key, "a number").as_number();
}

std::optional<double> JsonReader::optional_number(std::string_view key) const {
  if (!contains(key))
    return std::nullopt;
  return number(key);
}

std::int64_t JsonReader::integer(std::string_view key, std::int64_t min, std::int64_t max) const {
  const nlohmann::json& value = member(key, "an integer");
  if (!value.is_number_integer())
    bad(key, "an integer", json_for_message(value));
  const std::int64_t v = value.is_number_unsigned() && value.get<std::uint64_t>() > INT64_MAX
                             ? INT64_MAX
                             : value.get<std::int64_t>();
  if (v < min || v > max || (value.is_number_unsigned() && value.get<std::uint64_t>() > INT64_MAX))
    fail(key, "out of range",
         "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]",
         json_for_message(value));
  return v;
}

std::string JsonReader::as_string() const {
  if (!node_->is_string())
    bad("", "a string", node_->is_null() ? "missing" : json_for_message(*node_));
  return node_->get<std::string>();
}

std::string JsonReader::string(std::string_view key) const {
  return at(key, "a string").as_string();
}

std::optional<std::string> JsonReader::optional_string(std::string_view key) const {
  if (!contains(key))
    return std::nullopt;
  return string(key);
}

bool JsonReader::boolean(std::string_view key) const {
  const nlohmann::json& value = member(key, "true or false");
  if (!value.is_boolean())
    bad(key, "true or false", json_for_message(value));
  return value.get<bool>();
}

std::vector<double> JsonReader::as_numbers(std::size_t count) const {
  const std::vector<JsonReader> items = elements();
  if (count > 0 && items.size() != count)
    bad("", std::to_string(count) + " numbers", std::to_string(items.size()));
  std::vector<double> out;
  out.reserve(items.size());
  for (const JsonReader& item : items)
    out.push_back(item.as_number());
  return out;
}

std::vector<double> JsonReader::numbers(std::string_view key, std::size_t count) const {
  return at(key, "an array of numbers").as_numbers(count);
}

void JsonReader::expect_schema(std::string_view key, std::string_view expected) const {
  const std::string quoted = "\"" + std::string(expected) + "\"";
  if (!node_->is_object() || !contains(key))
    fail(key, "not a " + state_->subject, quoted, "missing");
  const nlohmann::json& value = (*node_)[std::string(key)];
  if (!value.is_string() || value.get<std::string>() != expected)
    fail(key, "not a " + state_->subject, quoted, json_for_message(value));
}

}  // namespace rv
