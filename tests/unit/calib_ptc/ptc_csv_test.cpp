// The precomputed-statistics CSV (docs/formats/ptc-statistics.md): table-driven bad input,
// each naming the file, line and column; a round trip.
#include <doctest/doctest.h>

#include <string>

#include "rv/calib/ptc_csv.hpp"
#include "rv/core/error.hpp"

using namespace rv::calib;

namespace {
const std::string kHeader =
    "exposure_s,photons_per_pixel,mean_bright_dn,var_bright_dn2,mean_dark_dn,var_dark_dn2\n";
}

TEST_CASE("a good CSV: rows per channel, an empty photon count is 'unknown'") {
  const std::string text =
      "# "
      "comment\nchannel,exposure_s,photons_per_pixel,mean_bright_dn,var_bright_dn2,mean_dark_dn,"
      "var_dark_dn2\r\n"
      "r,0.01,100,80,5,64,1\n"
      "g,0.01,,90,6,64,1\n"
      "r,0.02,200,96,9,64,1\n";
  const auto series = parse_ptc_statistics_csv(text, "t.csv");
  REQUIRE(series.size() == 2);
  CHECK(series[0].channel == "r");
  CHECK(series[0].points.size() == 2);
  CHECK(*series[0].points[1].photons_per_pixel == 200.0);
  CHECK_FALSE(series[1].points[0].photons_per_pixel);
  // Round trip through the writer.
  const auto again = parse_ptc_statistics_csv(to_ptc_statistics_csv(series), "again.csv");
  REQUIRE(again.size() == 2);
  CHECK(again[0].points[1].variance_dn2 == 9.0);
  CHECK(again[0].points[0].pixel_count == 0);
}

TEST_CASE("bad CSVs name the file, the line and the column") {
  struct Case {
    const char* name;
    std::string text;
    const char* message;
  };
  const Case cases[] = {
      {"missing column",
       "exposure_s,photons_per_pixel,mean_bright_dn,var_bright_dn2,mean_dark_dn\n1,1,1,1,1\n",
       "t.csv:1: field 'var_dark_dn2': bad header: missing column"},
      {"unknown column", "exposure_s,gain\n", "t.csv:1: field 'gain': bad header: unknown column"},
      {"repeated column", "exposure_s,exposure_s\n", "repeated column"},
      {"NaN", kHeader + "0.01,1,NaN,1,1,1\n", "t.csv:2: field 'mean_bright_dn'"},
      {"Inf", kHeader + "0.01,1,1,inf,1,1\n", "t.csv:2: field 'var_bright_dn2'"},
      {"malformed", kHeader + "0.01,1,1,1,1,1x\n", "t.csv:2: field 'var_dark_dn2'"},
      {"negative variance", kHeader + "0.01,1,1,-1,1,1\n",
       "field 'var_bright_dn2': value out of range"},
      {"zero exposure", kHeader + "0,1,1,1,1,1\n", "field 'exposure_s': value out of range"},
      {"short row", kHeader + "0.01,1,1\n", "t.csv:2: wrong number of cells"},
      {"no rows", kHeader, "no statistics"},
      {"empty", "", "bad header"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    CHECK_THROWS_WITH_AS(parse_ptc_statistics_csv(c.text, "t.csv"), doctest::Contains(c.message),
                         rv::Error);
  }
  CHECK_THROWS_WITH_AS(read_ptc_statistics_csv("/nonexistent/ptc.csv"),
                       doctest::Contains("cannot open file"), rv::Error);
}
