#include "rv/calib/source_certificate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>

#include "rv/core/error.hpp"
#include "rv/core/parse.hpp"
#include "rv/spectral/spectral_library.hpp"
#include "rv/spectral/spectrum_csv.hpp"

namespace rv::calib {
namespace {

// 1-based line numbers of the data rows (not the header, comments or blank lines).
std::vector<int> data_row_lines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<int> lines;
  std::string line;
  int number = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string_view text = trim(line);
    if (text.empty() || text.front() == '#')
      continue;
    if (!header_seen) {
      header_seen = true;
      continue;
    }
    lines.push_back(number);
  }
  return lines;
}

}  // namespace

SourceCertificate read_source_certificate(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw Error({.file = path.string(), .field = "source", .expected = "a source certificate CSV"},
                "source certificate not found");
  SourceCertificate certificate;
  certificate.file = path;
  // read_spectra_csv checks every cell (empty, NaN, text) and names file, line and column.
  certificate.settings = spectral::read_spectra_csv(path, "W m-2 sr-1 nm-1");
  if (certificate.settings.empty())
    throw Error({.file = path.string(), .expected = "at least one radiance column"},
                "source certificate without a setting");
  const std::vector<int> lines = data_row_lines(path);
  const std::vector<double>& grid = certificate.settings.front().wavelengths_nm();
  const auto line_of = [&](std::size_t row) {
    return row < lines.size() ? std::optional<int>(lines[row]) : std::nullopt;
  };
  std::vector<double> steps;
  for (std::size_t i = 1; i < grid.size(); ++i)
    steps.push_back(grid[i] - grid[i - 1]);
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                   sorted.end());
  const double median_step = sorted[sorted.size() / 2];
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (steps[i] > 4.0 * median_step) {
      throw Error({.file = path.string(),
                   .line = line_of(i + 1),
                   .field = "wavelength_nm",
                   .expected = "a step of at most 4 × the median step " +
                               std::to_string(median_step) + " nm",
                   .got = std::to_string(grid[i]) + " → " + std::to_string(grid[i + 1]) + " nm"},
                  "gap in the source certificate's wavelength grid");
    }
  }
  for (const spectral::Spectrum& s : certificate.settings) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.values()[i] < 0.0)
        throw Error({.file = path.string(),
                     .line = line_of(i),
                     .field = s.name(),
                     .expected = "a radiance ≥ 0 W m-2 sr-1 nm-1",
                     .got = std::to_string(s.values()[i])},
                    "negative radiance in the source certificate");
    }
  }
  return certificate;
}

std::size_t setting_index(const SourceCertificate& certificate, const std::string& name) {
  std::string names;
  for (std::size_t i = 0; i < certificate.settings.size(); ++i) {
    if (certificate.settings[i].name() == name)
      return i;
    names += (i ? ", " : "") + certificate.settings[i].name();
  }
  throw Error({.file = certificate.file.string(),
               .field = "setting",
               .expected = "one of " + names,
               .got = "'" + name + "'"},
              "unknown source setting");
}

double band_radiance(const spectral::Spectrum& radiance, const spectral::Spectrum& response,
                     const std::string& what) {
  const double total = response.integral();
  if (!(total > 0.0) || !std::isfinite(total))
    throw Error({.field = what, .expected = "a response with ∫r dλ > 0"},
                "invalid channel response");
  const double lo = std::max(radiance.min_nm(), response.min_nm());
  const double hi = std::min(radiance.max_nm(), response.max_nm());
  if (!(hi > lo) || response.integral(lo, hi) < (1.0 - 1e-3) * total)
    throw Error(
        {.field = what,
         .expected = "a certificate covering the response " + std::to_string(response.min_nm()) +
                     "–" + std::to_string(response.max_nm()) + " nm",
         .got =
             std::to_string(radiance.min_nm()) + "–" + std::to_string(radiance.max_nm()) + " nm"},
        "the source certificate does not cover the channel response");
  const std::array<const spectral::Spectrum*, 2> factors{&radiance, &response};
  const double value = spectral::integrate_product(factors, lo, hi) / response.integral(lo, hi);
  if (!std::isfinite(value))
    throw Error({.field = what, .expected = "a finite band radiance"},
                "band radiance is not finite");
  return value;
}

std::vector<spectral::Spectrum> load_camera_response(const std::string& name_or_file) {
  std::vector<spectral::Spectrum> curves;
  if (std::filesystem::is_regular_file(name_or_file)) {
    curves = spectral::read_spectra_csv(name_or_file, "relative");
  } else {
    curves = spectral::load_spectra(name_or_file);
  }
  if (curves.size() != 3)
    throw Error({.file = name_or_file,
                 .field = "camera_response",
                 .expected = "three curves r, g, b",
                 .got = std::to_string(curves.size())},
                "camera response must hold one curve per colour");
  return curves;
}

}  // namespace rv::calib
