#include <doctest/doctest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "rv/core/error.hpp"
#include "rv/image/sidecar.hpp"
#include "test_dir.hpp"

namespace fs = std::filesystem;
using rv::image::test::entries;
using rv::image::test::fresh_dir;

namespace {

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("a JSON sidecar is pretty, ends with a newline and reads back equal") {
  const auto dir = fresh_dir("sidecar-round-trip");
  const nlohmann::json value = {{"bands", {"R", "G"}}, {"exposure_s", 0.004}};
  rv::image::write_json_sidecar(dir / "bundle.json", value);
  const auto text = slurp(dir / "bundle.json");
  CHECK(text == value.dump(2) + "\n");
  CHECK(rv::image::read_json_file(dir / "bundle.json") == value);
  CHECK(entries(dir) == std::vector<std::string>{"bundle.json"});
}

TEST_CASE("malformed JSON is reported with the file, line and column") {
  const auto dir = fresh_dir("sidecar-malformed");
  struct Case {
    const char* text;
    int line;
    int column;
  };
  const Case cases[] = {
      {"{\n  \"a\": ,\n}\n", 2, 8},     // unexpected ','
      {"[1,\n2]x", 2, 3},               // trailing garbage
      {"{\"a\": 1", 1, 8},              // end of input, just past the last character
      {"", 1, 1},                       // empty file
      {"{\n\n   \"b\": tru }", 3, 12},  // bad literal: stops at the space after "tru"
  };
  for (const auto& c : cases) {
    CAPTURE(c.text);
    const auto path = dir / "bad.json";
    std::ofstream(path) << c.text;
    try {
      (void)rv::image::read_json_file(path);
      FAIL("expected rv::Error");
    } catch (const rv::Error& error) {
      CHECK(error.context().file == path.string());
      CHECK(error.context().line == c.line);
      CHECK(error.context().column == c.column);
      const std::string prefix =
          path.string() + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": ";
      CHECK(std::string(error.what()).starts_with(prefix));
      CHECK(std::string(error.what()).find("json.exception") == std::string::npos);
    }
  }
}

TEST_CASE("text positions count lines and byte columns from 1") {
  CHECK(rv::image::text_position("abc", 0).column == 1);
  CHECK(rv::image::text_position("a\nbc", 3).line == 2);
  CHECK(rv::image::text_position("a\nbc", 3).column == 2);
  CHECK(rv::image::text_position("a\n", 99).line == 2);  // past the end: clamped
}

TEST_CASE("a missing JSON file is an error naming it") {
  const auto dir = fresh_dir("sidecar-missing");
  CHECK_THROWS_WITH_AS((void)rv::image::read_json_file(dir / "absent.json"),
                       doctest::Contains("absent.json"), rv::Error);
  CHECK_THROWS_AS(rv::image::write_json_sidecar(dir / "no" / "x.json", nlohmann::json::object()),
                  rv::Error);
  CHECK(entries(dir).empty());
}
