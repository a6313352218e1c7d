#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "rv/core/json_reader.hpp"
#include "scratch_dir.hpp"

namespace {

using rv::JsonReader;

// What a reader asks of one document, and the message the user must see (its start: for
// malformed JSON, nlohmann's own reason follows).
struct ErrorCase {
  const char* name;
  const char* text;
  std::function<void(const JsonReader&)> read;
  const char* message;
};

std::string message_of(const ErrorCase& c) {
  try {
    c.read(JsonReader::parse_string(c.text, "t.json", "bundle"));
  } catch (const rv::Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("a foreign exception escaped: ") + e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("json reader: every refusal names the file and the field, and says what was expected") {
  const std::vector<ErrorCase> cases{
      {"missing key", R"({"place": {}})",
       [](const JsonReader& r) { (void)r.object("place").number("latitude_deg"); },
       "t.json: field 'place.latitude_deg': incomplete bundle: expected a number, got missing"},
      {"null counts as missing", R"({"a": null})", [](const JsonReader& r) { (void)r.number("a"); },
       "t.json: field 'a': incomplete bundle: expected a number, got missing"},
      {"string for a number", R"({"a": "north"})", [](const JsonReader& r) { (void)r.number("a"); },
       "t.json: field 'a': bad bundle: expected a number, got \"north\""},
      {"a number in an array", R"({"bands": [{"w": [1, "x"]}]})",
       [](const JsonReader& r) { (void)r.array("bands")[0].numbers("w"); },
       "t.json: field 'bands[0].w[1]': bad bundle: expected a number, got \"x\""},
      {"count of numbers", R"({"w": [1, 2]})", [](const JsonReader& r) { (void)r.numbers("w", 3); },
       "t.json: field 'w': bad bundle: expected 3 numbers, got 2"},
      {"object expected", R"({"place": 3})", [](const JsonReader& r) { (void)r.object("place"); },
       "t.json: field 'place': bad bundle: expected an object, got 3"},
      {"array expected", R"({"bands": {}})", [](const JsonReader& r) { (void)r.array("bands"); },
       "t.json: field 'bands': bad bundle: expected an array, got {}"},
      {"integer out of range", R"({"v": 7})",
       [](const JsonReader& r) { (void)r.integer("v", 1, 1); },
       "t.json: field 'v': out of range: expected an integer in [1, 1], got 7"},
      {"float for an integer", R"({"v": 1.5})",
       [](const JsonReader& r) { (void)r.integer("v", 0, 9); },
       "t.json: field 'v': bad bundle: expected an integer, got 1.5"},
      {"wrong schema", R"({"schema": "rv.other"})",
       [](const JsonReader& r) { r.expect_schema("schema", "rv.bundle"); },
       "t.json: field 'schema': not a bundle: expected \"rv.bundle\", got \"rv.other\""},
      {"no schema", R"([1])", [](const JsonReader& r) { r.expect_schema("schema", "rv.bundle"); },
       "t.json: field 'schema': not a bundle: expected \"rv.bundle\", got missing"},
      {"root is not an object", R"([1])", [](const JsonReader& r) { (void)r.string("utc"); },
       "t.json: bad bundle: expected an object, got [1]"},
      {"malformed", R"({"a": )", [](const JsonReader& r) { (void)r.number("a"); },
       "t.json:1:7: malformed JSON: syntax error while parsing value - unexpected end of input"},
      {"a format's own check", R"({"s": -1})",
       [](const JsonReader& r) {
         if (r.number("s") < 0)
           r.bad("s", ">= 0", "-1");
       },
       "t.json: field 's': bad bundle: expected >= 0, got -1"},
  };
  for (const ErrorCase& c : cases) {
    CAPTURE(c.name);
    const std::string message = message_of(c);
    CHECK_MESSAGE(message.rfind(c.message, 0) == 0, message);  // the message starts with it
  }
}

TEST_CASE("json reader: non-finite numbers never pass") {
  // nlohmann writes NaN and Inf as null; a reader asked for a number must refuse it, and a
  // huge literal that overflows a double parses as Inf: refused too.
  nlohmann::json doc = {{"nan", std::nan("")}, {"inf", 1e308 * 10}};
  const JsonReader r = JsonReader::view(doc, "v.json", "calibration");
  CHECK_THROWS_WITH(r.number("nan"),
                    "v.json: field 'nan': bad calibration: expected a finite number, got null");
  CHECK_THROWS_WITH(r.number("inf"),
                    "v.json: field 'inf': bad calibration: expected a finite number, got null");
  // nlohmann refuses the overflow while parsing (out_of_range 406): an rv::Error too.
  CHECK_THROWS_WITH_AS(JsonReader::parse_string(R"({"x": 1e999})", "o.json", "calibration"),
                       doctest::Contains("o.json: malformed JSON: number overflow"), rv::Error);
}

TEST_CASE("json reader: values read back as written, optional keys absent or null give nothing") {
  const JsonReader r = JsonReader::parse_string(
      R"({"schema": "rv.bundle", "n": 3, "x": -2.5, "s": "up", "b": true, "w": [400, 500.5], "o": {"k": 1},
          "z": null})",
      "t.json", "bundle");
  r.expect_schema("schema", "rv.bundle");
  CHECK(r.integer("n", 0, 10) == 3);
  CHECK(r.number("x") == -2.5);
  CHECK(r.string("s") == "up");
  CHECK(r.boolean("b"));
  CHECK(r.numbers("w", 2) == std::vector<double>{400, 500.5});
  CHECK(r.object("o").number("k") == 1);
  CHECK(r.object("o").path() == "o");
  CHECK_FALSE(r.optional_number("z").has_value());
  CHECK_FALSE(r.optional_string("absent").has_value());
  CHECK_FALSE(r.optional_object("z").has_value());
  CHECK(r.contains("x"));
  CHECK_FALSE(r.contains("z"));
}

TEST_CASE("json reader: files that are missing, directories or unreadable are refused by name") {
  const rv::test::TempDir dir("json_reader");
  CHECK_THROWS_WITH(JsonReader::parse_file(dir.path() / "absent.json", "bundle"),
                    doctest::Contains("absent.json: cannot open JSON file: No such file"));
  CHECK_THROWS_WITH(JsonReader::parse_file(dir.path(), "bundle"),
                    doctest::Contains("is a directory, not a JSON file"));
  std::ofstream(dir.path() / "ok.json") << R"({"a": 1})";
  CHECK(JsonReader::parse_file(dir.path() / "ok.json", "bundle").number("a") == 1);
}
