// Source certificates (table-driven): good tables, and gaps / NaN / negative values that must
// be refused naming the file and the line.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "rv/calib/source_certificate.hpp"
#include "rv/core/error.hpp"
#include "rv/spectral/spectral_library.hpp"

namespace {

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("rv_cert_" + name + ".csv");
  std::ofstream(path) << text;
  return path;
}

std::string grid_table(double step, int skip_row = -1, const std::string& bad = "") {
  std::string text = "# sphere certificate\nwavelength_nm,low,high\n";
  int row = 0;
  for (double w = 300.0; w <= 1100.0; w += step, ++row) {
    if (row == skip_row) {
      if (bad.empty())
        continue;
      text += std::to_string(w) + "," + bad + ",0.02\n";
      continue;
    }
    text += std::to_string(w) + ",0.01,0.02\n";
  }
  return text;
}

}  // namespace

TEST_CASE("a certificate gives each setting's band radiance") {
  const auto path = write_temp("good", grid_table(10.0));
  const auto cert = rv::calib::read_source_certificate(path);
  REQUIRE(cert.settings.size() == 2);
  CHECK(rv::calib::setting_index(cert, "high") == 1);
  CHECK_THROWS_WITH_AS(rv::calib::setting_index(cert, "mid"), doctest::Contains("low, high"),
                       rv::Error);
  const auto response = rv::calib::load_camera_response("nikon-d70");
  // A spectrally flat source: the band average is the flat value exactly.
  for (const auto& r : response) {
    CHECK(rv::calib::band_radiance(cert.settings[0], r, "r") ==
          doctest::Approx(0.01).epsilon(1e-12));
    CHECK(rv::calib::band_radiance(cert.settings[1], r, "r") ==
          doctest::Approx(0.02).epsilon(1e-12));
  }
}

TEST_CASE("certificate errors name the file and the line") {
  struct Case {
    const char* name;
    std::string text;
    std::string message;
  };
  const Case cases[] = {
      // Row 30 (780 nm) and on missing: a 20 nm step in a 10 nm table → line 2 + 30 = 32.
      {"gap",
       [] {
         std::string t = "wavelength_nm,lamp\n";
         for (int w = 300; w <= 1100; w += 10)
           if (w < 600 || w > 640)
             t += std::to_string(w) + ",0.01\n";
         return t;
       }(),
       "gap"},
      {"nan", grid_table(10.0, 5, "nan"), ":8:"},  // header on line 2, row 5 on line 8
      {"empty", grid_table(10.0, 7, " "), ":10:"},
      {"negative", grid_table(10.0, 3, "-0.5"), ":6:"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const auto path = write_temp(c.name, c.text);
    try {
      rv::calib::read_source_certificate(path);
      FAIL("accepted a bad certificate");
    } catch (const rv::Error& e) {
      const std::string what = e.what();
      CHECK(what.find(path.string()) != std::string::npos);
      CHECK(what.find(c.message) != std::string::npos);
    }
  }
  CHECK_THROWS_AS(rv::calib::read_source_certificate("/nonexistent/cert.csv"), rv::Error);
}

TEST_CASE("a certificate that does not cover the channel response is refused") {
  const auto path = write_temp("narrow", "wavelength_nm,lamp\n500,0.01\n510,0.01\n520,0.01\n");
  const auto cert = rv::calib::read_source_certificate(path);
  const auto response = rv::calib::load_camera_response("nikon-d70");
  CHECK_THROWS_WITH_AS(rv::calib::band_radiance(cert.settings[0], response[1], "g"),
                       doctest::Contains("does not cover"), rv::Error);
}
