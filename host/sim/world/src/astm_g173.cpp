#include "rv/sim/astm_g173.hpp"

#include <fstream>
#include <string>
#include <vector>

#include "rv/core/data_path.hpp"
#include "rv/core/error.hpp"
#include "rv/core/parse.hpp"

namespace rv::sim {
namespace {

std::vector<std::string> split_cells(std::string_view line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    cells.emplace_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos)
      break;
    start = comma + 1;
  }
  return cells;
}

constexpr const char* kHeader = "wavelength,extraterrestrial,global,direct";

}  // namespace

SolarReferenceSpectra read_astm_g173_csv(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) {
    throw Error({.file = file, .expected = "the ASTM G173-03 table (CSV)"}, "cannot open file");
  }
  std::vector<double> wavelengths;
  std::vector<std::vector<double>> columns(3);
  std::string line;
  int line_number = 0;
  bool title_seen = false;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    const auto body = trim(line);
    if (body.empty())
      continue;
    if (!title_seen) {
      if (body.rfind("ASTM G173", 0) != 0) {
        throw Error({.file = file,
                     .line = line_number,
                     .expected = "a title line starting 'ASTM G173'",
                     .got = "'" + std::string(body) + "'"},
                    "not an ASTM G173 table");
      }
      title_seen = true;
      continue;
    }
    const auto cells = split_cells(body);
    if (!header_seen) {
      std::string joined;
      for (std::size_t c = 0; c < cells.size(); ++c)
        joined += (c ? "," : "") + cells[c];
      if (joined != kHeader) {
        throw Error({.file = file,
                     .line = line_number,
                     .expected = std::string("the header '") + kHeader + "'",
                     .got = "'" + std::string(body) + "'"},
                    "bad header");
      }
      header_seen = true;
      continue;
    }
    if (cells.size() != 4) {
      throw Error({.file = file,
                   .line = line_number,
                   .expected = "4 cells (wavelength, extraterrestrial, global, direct)",
                   .got = std::to_string(cells.size())},
                  "wrong number of cells");
    }
    static constexpr const char* kFields[4] = {"wavelength", "extraterrestrial", "global",
                                               "direct"};
    const double wavelength =
        parse_finite_double(cells[0], {.file = file, .line = line_number, .field = kFields[0]});
    if (!wavelengths.empty() && !(wavelength > wavelengths.back())) {
      throw Error({.file = file,
                   .line = line_number,
                   .field = kFields[0],
                   .expected = "wavelengths increasing strictly",
                   .got = cells[0]},
                  "non-monotonic wavelength");
    }
    wavelengths.push_back(wavelength);
    for (std::size_t c = 1; c < 4; ++c) {
      const double value =
          parse_finite_double(cells[c], {.file = file, .line = line_number, .field = kFields[c]});
      if (value < 0.0) {
        throw Error({.file = file,
                     .line = line_number,
                     .field = kFields[c],
                     .expected = "a spectral irradiance >= 0",
                     .got = cells[c]},
                    "negative irradiance");
      }
      columns[c - 1].push_back(value);
    }
  }
  if (!header_seen || wavelengths.size() < 2) {
    throw Error({.file = file, .expected = "a title, the header and at least two rows"},
                "truncated ASTM G173 table");
  }
  const std::string unit = "W m-2 nm-1";
  return SolarReferenceSpectra{
      spectral::Spectrum("extraterrestrial", wavelengths, std::move(columns[0]), unit, file),
      spectral::Spectrum("global", wavelengths, std::move(columns[1]), unit, file),
      spectral::Spectrum("direct", wavelengths, std::move(columns[2]), unit, file)};
}

const SolarReferenceSpectra& astm_g173() {
  // A function-local static: initialised once, thread-safe; a throw leaves it uninitialised
  // so the next call retries (C++20 [stmt.dcl]/4).
  static const SolarReferenceSpectra spectra =
      read_astm_g173_csv(data_file("solar/astm-g173-03.csv"));
  return spectra;
}

}  // namespace rv::sim
