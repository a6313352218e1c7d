#pragma once
// A strict reader for the machine-written JSON files the tools read back (bundle.json, the
// calibration files, the at-range camera model), beside the TOML one (toml_reader.hpp) and
// with the same messages: every value read names its file and its field, and says what was
// expected and what was found,
//   "out/bundle/bundle.json: field 'place.latitude_deg': bad bundle: expected a finite
//    number, got \"north\"".
// One reader instead of helpers rewritten per format (issue 23). nlohmann::json exceptions
// never leave it: a missing key, a wrong type, a non-finite number and malformed JSON are all
// rv::Error.
//
// Unlike the human-written TOML, a machine file may hold keys its reader does not need (a
// newer writer's additions, report-only fields): there is no finish().
//
//   const auto bundle = rv::JsonReader::parse_file(dir / "bundle.json", "bundle");
//   const double lat = bundle.object("place").number("latitude_deg");
//   for (const auto& band : bundle.array("bands")) names.push_back(band.string("name"));
//
// The subject ("bundle", "mirror calibration") makes the descriptions: "incomplete SUBJECT"
// for a missing key, "bad SUBJECT" for a wrong value, "not a SUBJECT" for a wrong schema.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/core/error.hpp"

namespace rv {

class JsonReader {
 public:
  // Reads and parses a file; a directory, a missing or unreadable file and malformed JSON are
  // rv::Error naming the file, and for malformed JSON the 1-based line and column of the
  // offending character: "bundle.json:12:5: malformed JSON: syntax error ...".
  static JsonReader parse_file(const std::filesystem::path& path, std::string subject);
  // Parses text; `file_name` is what messages call it.
  static JsonReader parse_string(std::string_view text, std::string file_name, std::string subject);
  // A reader over a document the caller keeps alive for the reader's lifetime.
  static JsonReader view(const nlohmann::json& document, std::string file_name,
                         std::string subject);

  const std::string& file() const noexcept { return state_->file; }
  const std::string& subject() const noexcept { return state_->subject; }
  // This value's path from the root ("" for the root, "place", "bands[2]").
  const std::string& path() const noexcept { return path_; }
  // The path of a key of this object ("place.latitude_deg").
  std::string field(std::string_view key) const;
  const nlohmann::json& json() const noexcept { return *node_; }

  // Present and not null. Does not read anything.
  bool contains(std::string_view key) const;

  // Any value, present and not null ("incomplete SUBJECT: expected WHAT, got missing").
  JsonReader at(std::string_view key, std::string_view what = "a value") const;
  // Objects and arrays. optional_* give nullopt for an absent or null key.
  JsonReader object(std::string_view key) const;
  std::optional<JsonReader> optional_object(std::string_view key) const;
  std::vector<JsonReader> array(std::string_view key) const;  // the elements, "key[i]"
  std::vector<JsonReader> elements() const;                   // this value must be an array

  // Numbers are finite (a NaN written as null, or a string, is refused).
  double number(std::string_view key) const;
  std::optional<double> optional_number(std::string_view key) const;
  double as_number() const;
  // Integers in [min, max].
  std::int64_t integer(std::string_view key, std::int64_t min, std::int64_t max) const;
  std::string string(std::string_view key) const;
  std::optional<std::string> optional_string(std::string_view key) const;
  std::string as_string() const;
  bool boolean(std::string_view key) const;
  // An array of finite numbers; `count` > 0 requires exactly that many.
  std::vector<double> numbers(std::string_view key, std::size_t count = 0) const;
  std::vector<double> as_numbers(std::size_t count = 0) const;

  // The root's "schema" must be `expected` ("not a SUBJECT: expected "rv.bundle", got …").
  void expect_schema(std::string_view key, std::string_view expected) const;

  // For the checks a format adds (ranges, consistency): "FILE: field 'PATH.KEY': DESCRIPTION:
  // expected E, got G". An empty key names this value.
  [[noreturn]] void fail(std::string_view key, std::string description, std::string expected = {},
                         std::string got = {}) const;
  // "bad SUBJECT" with the expectation.
  [[noreturn]] void bad(std::string_view key, std::string expected, std::string got = {}) const;

 private:
  struct State {
    std::shared_ptr<const nlohmann::json> document;  // null for a view
    std::string file, subject;
  };
  JsonReader(std::shared_ptr<const State> state, const nlohmann::json* node, std::string path);
  JsonReader child(const nlohmann::json& node, std::string path) const;
  const nlohmann::json& member(std::string_view key, std::string_view what) const;
  std::string path_for(std::string_view key) const { return key.empty() ? path_ : field(key); }

  std::shared_ptr<const State> state_;
  const nlohmann::json* node_;
  std::string path_;
};

// The 1-based line and column of byte `offset` (0-based) in `text`; columns count bytes.
struct TextPosition {
  int line = 1;
  int column = 1;
};
TextPosition text_position(std::string_view text, std::size_t offset) noexcept;

// A JSON value as messages quote it: its text, shortened with "..." past 60 characters.
std::string json_for_message(const nlohmann::json& value);

}  // namespace rv
