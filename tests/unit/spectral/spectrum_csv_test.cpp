#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "rv/core/error.hpp"
#include "rv/spectral/spectrum_csv.hpp"

namespace fs = std::filesystem;

namespace {

fs::path write_temp(const std::string& name, const std::string& text) {
  const auto dir = fs::temp_directory_path() / "rv-spectrum-csv";
  fs::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("a well-formed table loads every column") {
  const auto path =
      write_temp("ok.csv", "# comment\nwavelength_nm,a,b\n400,0.1,1\n410,0.2,2\r\n\n");
  const auto spectra = rv::spectral::read_spectra_csv(path);
  REQUIRE(spectra.size() == 2);
  CHECK(spectra[0].name() == "a");
  CHECK(spectra[1].value_at(405) == doctest::Approx(1.5));
}

TEST_CASE("malformed tables name the file, line and what was expected") {
  struct Case {
    const char* name;
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"header.csv", "lambda,a\n400,1\n410,2\n", ":1: bad header: expected a header"},
      {"order.csv", "wavelength_nm,a\n400,1\n400,2\n", ":3: field 'wavelength_nm': non-monotonic"},
      {"nan.csv", "wavelength_nm,a\n400,1\n410,nan\n", ":3: field 'a': non-finite number"},
      {"word.csv", "wavelength_nm,a\n400,1\n410,x1\n", ":3: field 'a': malformed number"},
      {"cells.csv", "wavelength_nm,a,b\n400,1,2\n410,2\n", ":3: wrong number of cells"},
      {"empty.csv", "", "empty spectral table"},
      {"short.csv", "wavelength_nm,a\n400,1\n", "too few rows"},
      {"blank-name.csv", "wavelength_nm,,b\n400,1,2\n410,1,2\n", "empty column name"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.name);
    const auto path = write_temp(c.name, c.text);
    CHECK_THROWS_WITH_AS(rv::spectral::read_spectra_csv(path), doctest::Contains(c.message),
                         rv::Error);
  }
  CHECK_THROWS_WITH_AS(rv::spectral::read_spectra_csv("/nonexistent/x.csv"),
                       doctest::Contains("/nonexistent/x.csv: cannot open file"), rv::Error);
}

TEST_CASE("a written table reads back exactly") {
  const rv::spectral::Spectrum a("a", {400, 410.5}, {0.1, 1.0 / 3.0});
  const auto dir = fs::temp_directory_path() / "rv-spectrum-csv";
  fs::create_directories(dir);
  rv::spectral::write_spectra_csv(dir / "rt.csv", {a});
  const auto back = rv::spectral::read_spectra_csv(dir / "rt.csv");
  CHECK(back.at(0).values() == a.values());
  CHECK(back.at(0).wavelengths_nm() == a.wavelengths_nm());
}
