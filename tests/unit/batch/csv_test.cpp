// RFC 4180 quoting, table-driven, and a round trip through an independent reader.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "csv_reader.hpp"
#include "rv/batch/csv.hpp"

namespace rv::batch {
namespace {

TEST_CASE("fields are quoted exactly when RFC 4180 requires it") {
  struct Case {
    std::string text, field;
  };
  const std::vector<Case> cases = {
      {"plain", "plain"},
      {"", ""},
      {"0.125", "0.125"},
      {" leading space", " leading space"},  // spaces are data (section 2, rule 4)
      {"a,b", "\"a,b\""},                    // rule 6
      {"say \"hi\"", "\"say \"\"hi\"\"\""},  // rule 7
      {"\"", "\"\"\"\""},
      {"two\r\nlines", "\"two\r\nlines\""},  // rule 6
      {"lf\nonly", "\"lf\nonly\""},
      {"cr\ronly", "\"cr\ronly\""},
      {"[\"camo_green\",\"camo_brown\"]", "\"[\"\"camo_green\"\",\"\"camo_brown\"\"]\""},
  };
  for (const auto& c : cases) {
    INFO("text: " << c.text);
    CHECK(csv_field(c.text) == c.field);
  }
  CHECK(csv_record({"id", "a,b", ""}) == "id,\"a,b\",\r\n");
  CHECK(csv_record({""}) == "\"\"\r\n");  // not a blank line, which readers skip
}

TEST_CASE("records read back field for field") {
  const std::vector<std::vector<std::string>> records = {
      {"id", "message", "value"},
      {"0001", "failed: \"bundle\" missing,\r\nsee log", "[1,2]"},
      {"0002", "", " x "},
  };
  std::string text;
  for (const auto& record : records)
    text += csv_record(record);
  CHECK(test::read_csv(text) == records);
}

}  // namespace
}  // namespace rv::batch
