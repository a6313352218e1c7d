#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "rv/core/error.hpp"
#include "rv/sim/astm_g173.hpp"

namespace {

// A temporary table, removed when the test is done with it.
struct TempTable {
  std::filesystem::path path;
  TempTable(const std::string& name, const std::string& text)
      : path(std::filesystem::temp_directory_path() / ("rv_world_" + name + ".csv")) {
    std::ofstream(path) << text;
  }
  ~TempTable() { std::filesystem::remove(path); }
  TempTable(const TempTable&) = delete;
  TempTable& operator=(const TempTable&) = delete;
};

rv::sim::SolarReferenceSpectra read_text(const std::string& name, const std::string& text) {
  const TempTable table(name, text);
  return rv::sim::read_astm_g173_csv(table.path);
}

const std::string kTitle = "ASTM G173-03 Reference Spectra Derived from SMARTS v. 2.9.2,,,\n";
const std::string kHeader = "wavelength,extraterrestrial,global,direct\n";

}  // namespace

TEST_CASE("the built-in ASTM G173-03 table reads with its published totals") {
  const auto& s = rv::sim::astm_g173();
  CHECK(s.extraterrestrial.min_nm() == 280.0);
  CHECK(s.extraterrestrial.max_nm() == 4000.0);
  CHECK(s.extraterrestrial.size() == 2002);
  CHECK(s.extraterrestrial.value_at(280.0) == doctest::Approx(0.082));
  // ASTM G173-03: the tabulated 280–4000 nm part of the 1366.1 W m⁻² solar constant is
  // 1347.9 W m⁻² (the rest lies beyond 4 µm), the global tilt 1000.4, the direct 900.1.
  // Integrals of the piecewise-linear table; 0.1 % and 1 % cover the standard's rounding.
  CHECK(s.extraterrestrial.integral() == doctest::Approx(1347.9).epsilon(1e-3));
  CHECK(s.global_tilt.integral() == doctest::Approx(1000.4).epsilon(1e-2));
  CHECK(s.direct_normal.integral() == doctest::Approx(900.1).epsilon(1e-2));
}

TEST_CASE("a malformed ASTM table is refused naming the file and line") {
  CHECK_THROWS_WITH_AS(read_text("title", kHeader + "280,1,1,1\n"),
                       doctest::Contains(":1: not an ASTM G173 table"), rv::Error);
  CHECK_THROWS_WITH_AS(read_text("header", kTitle + "wavelength_nm,etr\n280,1,1,1\n"),
                       doctest::Contains(":2: bad header"), rv::Error);
  CHECK_THROWS_WITH_AS(read_text("cell", kTitle + kHeader + "280,1,1,1\n281,x,1,1\n"),
                       doctest::Contains(":4: field 'extraterrestrial'"), rv::Error);
  CHECK_THROWS_WITH_AS(read_text("count", kTitle + kHeader + "280,1,1,1\n281,1,1\n"),
                       doctest::Contains(":4: wrong number of cells"), rv::Error);
  CHECK_THROWS_WITH_AS(read_text("order", kTitle + kHeader + "280,1,1,1\n279,1,1,1\n"),
                       doctest::Contains(":4: field 'wavelength': non-monotonic"), rv::Error);
  CHECK_THROWS_WITH_AS(read_text("negative", kTitle + kHeader + "280,1,1,1\n281,1,-1,1\n"),
                       doctest::Contains("negative irradiance"), rv::Error);
  CHECK_THROWS_WITH_AS(read_text("short", kTitle + kHeader + "280,1,1,1\n"),
                       doctest::Contains("truncated"), rv::Error);
  CHECK_THROWS_WITH_AS(rv::sim::read_astm_g173_csv("/nonexistent/astm.csv"),
                       doctest::Contains("cannot open"), rv::Error);
  // CRLF line ends are accepted.
  const auto ok = read_text("crlf",
                            "ASTM G173-03 x,,,\r\n"
                            "wavelength,extraterrestrial,global,direct\r\n"
                            "280,1,2,3\r\n281,4,5,6\r\n");
  CHECK(ok.direct_normal.value_at(281) == 6.0);
}
