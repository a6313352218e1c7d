#include "rv/calib/ptc_csv.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "rv/core/error.hpp"
#include "rv/core/parse.hpp"

namespace rv::calib {
namespace {

constexpr std::array<const char*, 6> kRequired = {"exposure_s",     "photons_per_pixel",
                                                  "mean_bright_dn", "var_bright_dn2",
                                                  "mean_dark_dn",   "var_dark_dn2"};
constexpr std::array<const char*, 3> kOptional = {"channel", "saturated_fraction", "pixel_count"};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos)
      break;
    start = comma + 1;
  }
  return cells;
}

bool known(std::string_view name) {
  for (const char* c : kRequired)
    if (name == c)
      return true;
  for (const char* c : kOptional)
    if (name == c)
      return true;
  return false;
}

std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace

std::vector<PtcChannelSeries> parse_ptc_statistics_csv(std::string_view text,
                                                       const std::string& file) {
  std::vector<PtcChannelSeries> series;
  std::map<std::string, std::size_t> column;
  int line_number = 0;
  bool have_header = false;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string_view line =
        trim(text.substr(start, end == std::string_view::npos ? end : end - start));
    start = end == std::string_view::npos ? text.size() + 1 : end + 1;
    ++line_number;
    if (line.empty() || line.front() == '#')
      continue;
    const std::vector<std::string_view> cells = split(line);
    if (!have_header) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        const std::string name(cells[i]);
        if (!known(name))
          throw Error(
              {.file = file,
               .line = line_number,
               .field = name,
               .expected =
                   "exposure_s, photons_per_pixel, mean_bright_dn, var_bright_dn2, mean_dark_dn, "
                   "var_dark_dn2 and optionally channel, saturated_fraction, pixel_count",
               .got = "'" + name + "'"},
              "bad header: unknown column");
        if (!column.emplace(name, i).second)
          throw Error({.file = file, .line = line_number, .field = name},
                      "bad header: repeated column");
      }
      for (const char* required : kRequired)
        if (!column.contains(required))
          throw Error({.file = file,
                       .line = line_number,
                       .field = required,
                       .expected = "a column named " + std::string(required),
                       .got = "none"},
                      "bad header: missing column");
      have_header = true;
      continue;
    }
    if (cells.size() != column.size())
      throw Error({.file = file,
                   .line = line_number,
                   .expected = std::to_string(column.size()) + " cells",
                   .got = std::to_string(cells.size())},
                  "wrong number of cells");
    const auto cell = [&](const char* name) { return cells[column.at(name)]; };
    const auto number = [&](const char* name) {
      return parse_finite_double(cell(name),
                                 ErrorContext{.file = file, .line = line_number, .field = name});
    };
    const auto bad = [&](const char* name, const char* expected) {
      throw Error({.file = file,
                   .line = line_number,
                   .field = name,
                   .expected = expected,
                   .got = "'" + std::string(cell(name)) + "'"},
                  "value out of range");
    };
    PtcPoint p;
    p.exposure_s = number("exposure_s");
    if (p.exposure_s <= 0.0)
      bad("exposure_s", "a time > 0 s");
    if (!cell("photons_per_pixel").empty()) {
      p.photons_per_pixel = number("photons_per_pixel");
      if (*p.photons_per_pixel < 0.0)
        bad("photons_per_pixel", "a count ≥ 0");
    }
    p.mean_dn = number("mean_bright_dn");
    p.variance_dn2 = number("var_bright_dn2");
    if (p.variance_dn2 < 0.0)
      bad("var_bright_dn2", "a variance ≥ 0");
    p.dark_mean_dn = number("mean_dark_dn");
    p.dark_variance_dn2 = number("var_dark_dn2");
    if (p.dark_variance_dn2 < 0.0)
      bad("var_dark_dn2", "a variance ≥ 0");
    if (column.contains("saturated_fraction")) {
      p.saturated_fraction = number("saturated_fraction");
      if (p.saturated_fraction < 0.0 || p.saturated_fraction > 1.0)
        bad("saturated_fraction", "a fraction in [0, 1]");
    }
    if (column.contains("pixel_count")) {
      const double n = number("pixel_count");
      if (n < 0.0 || n != std::floor(n) || n > 1e15)
        bad("pixel_count", "a whole number ≥ 0");
      p.pixel_count = static_cast<std::size_t>(n);
    }
    const std::string channel = column.contains("channel") ? std::string(cell("channel")) : "mono";
    if (channel.empty())
      bad("channel", "a channel name");
    auto it = std::find_if(series.begin(), series.end(),
                           [&](const PtcChannelSeries& s) { return s.channel == channel; });
    if (it == series.end()) {
      series.push_back({.channel = channel, .points = {}, .floor_pixels = 0});
      it = series.end() - 1;
    }
    it->points.push_back(p);
  }
  if (!have_header)
    throw Error({.file = file, .line = 1, .expected = "a header line", .got = "an empty file"},
                "bad header");
  if (series.empty())
    throw Error({.file = file, .expected = "at least one row", .got = "none"}, "no statistics");
  return series;
}

std::vector<PtcChannelSeries> read_ptc_statistics_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Error({.file = path.string()}, "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_ptc_statistics_csv(text.str(), path.string());
}

std::string to_ptc_statistics_csv(const std::vector<PtcChannelSeries>& series) {
  std::string out =
      "channel,exposure_s,photons_per_pixel,mean_bright_dn,var_bright_dn2,mean_dark_dn,var_dark_"
      "dn2,"
      "saturated_fraction,pixel_count\n";
  for (const PtcChannelSeries& s : series) {
    for (const PtcPoint& p : s.points) {
      out += s.channel + "," + number_text(p.exposure_s) + "," +
             (p.photons_per_pixel ? number_text(*p.photons_per_pixel) : std::string()) + "," +
             number_text(p.mean_dn) + "," + number_text(p.variance_dn2) + "," +
             number_text(p.dark_mean_dn) + "," + number_text(p.dark_variance_dn2) + "," +
             number_text(p.saturated_fraction) + "," + std::to_string(p.pixel_count) + "\n";
    }
  }
  return out;
}

}  // namespace rv::calib
