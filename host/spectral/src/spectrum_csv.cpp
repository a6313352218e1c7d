#include "rv/spectral/spectrum_csv.hpp"

#include <fstream>
#include <sstream>

#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/core/parse.hpp"

namespace rv::spectral {
namespace {

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ','))
    cells.emplace_back(trim(cell));
  if (!line.empty() && line.back() == ',')
    cells.emplace_back();
  return cells;
}

}  // namespace

std::vector<Spectrum> read_spectra_csv(const std::filesystem::path& path, const std::string& unit) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) {
    throw Error({.file = file, .expected = "a readable CSV spectral table"}, "cannot open file");
  }
  std::vector<std::string> header;
  std::vector<double> wavelengths;
  std::vector<std::vector<double>> columns;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    const auto body = trim(line);
    if (body.empty() || body.front() == '#')
      continue;
    const auto cells = split_cells(line);
    if (header.empty()) {
      if (cells.size() < 2 || cells.front() != "wavelength_nm") {
        throw Error({.file = file,
                     .line = line_number,
                     .expected = "a header 'wavelength_nm,<column>[,…]'",
                     .got = "'" + std::string(body) + "'"},
                    "bad header");
      }
      for (std::size_t c = 1; c < cells.size(); ++c) {
        if (cells[c].empty()) {
          throw Error({.file = file, .line = line_number, .expected = "a column name"},
                      "empty column name in header, column " + std::to_string(c + 1));
        }
      }
      header = cells;
      columns.resize(header.size() - 1);
      continue;
    }
    if (cells.size() != header.size()) {
      throw Error({.file = file,
                   .line = line_number,
                   .expected = std::to_string(header.size()) + " cells as in the header",
                   .got = std::to_string(cells.size())},
                  "wrong number of cells");
    }
    const double wavelength =
        parse_finite_double(cells[0], {.file = file, .line = line_number, .field = header[0]});
    if (!wavelengths.empty() && !(wavelength > wavelengths.back())) {
      throw Error({.file = file,
                   .line = line_number,
                   .field = header[0],
                   .expected = "wavelengths increasing strictly (previous " +
                               std::to_string(wavelengths.back()) + " nm)",
                   .got = cells[0]},
                  "non-monotonic wavelength");
    }
    wavelengths.push_back(wavelength);
    for (std::size_t c = 1; c < cells.size(); ++c) {
      columns[c - 1].push_back(
          parse_finite_double(cells[c], {.file = file, .line = line_number, .field = header[c]}));
    }
  }
  if (header.empty()) {
    throw Error({.file = file, .expected = "a header 'wavelength_nm,<column>[,…]'"},
                "empty spectral table");
  }
  if (wavelengths.size() < 2) {
    throw Error({.file = file, .expected = "at least two data rows"},
                "too few rows (" + std::to_string(wavelengths.size()) + ")");
  }
  std::vector<Spectrum> spectra;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    spectra.emplace_back(header[c + 1], wavelengths, std::move(columns[c]), unit, file);
  }
  return spectra;
}

void write_spectra_csv(const std::filesystem::path& path, const std::vector<Spectrum>& spectra) {
  if (spectra.empty())
    throw Error({.file = path.string()}, "no spectra to write");
  const auto& grid = spectra.front().wavelengths_nm();
  std::ostringstream out;
  out.precision(17);
  out << "wavelength_nm";
  for (const auto& s : spectra) {
    if (s.wavelengths_nm() != grid) {
      throw Error({.file = path.string(), .field = s.name()},
                  "spectra written to one table must share one wavelength grid");
    }
    out << ',' << s.name();
  }
  out << '\n';
  for (std::size_t i = 0; i < grid.size(); ++i) {
    out << grid[i];
    for (const auto& s : spectra)
      out << ',' << s.values()[i];
    out << '\n';
  }
  write_file_atomically(path, out.str());
}

}  // namespace rv::spectral
