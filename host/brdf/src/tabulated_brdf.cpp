#include "rv/brdf/tabulated_brdf.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "parameter_checks.hpp"
#include "rv/brdf/hemisphere.hpp"
#include "rv/brdf/quadrature.hpp"
#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"
#include "rv/core/toml_reader.hpp"

namespace rv::brdf {
namespace {

constexpr double kGridTolerance_deg = 1e-6;  // a grid angle may differ from i·step by this

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    const auto first = field.find_first_not_of(" \t\r");
    const auto last = field.find_last_not_of(" \t\r");
    fields.push_back(first == std::string::npos ? std::string{}
                                                : field.substr(first, last - first + 1));
  }
  if (!line.empty() && line.back() == ',')
    fields.emplace_back();
  return fields;
}

[[noreturn]] void fail_at(const std::string& file, int line, const std::string& field,
                          const std::string& expected, const std::string& got,
                          const std::string& what) {
  throw Error({.file = file, .line = line, .field = field, .expected = expected, .got = got}, what);
}

// The uniform axis 0, step, ..., last formed by the distinct values, or an error.
std::vector<double> uniform_axis(std::vector<double> values, double last, const std::string& file,
                                 const std::string& name) {
  std::sort(values.begin(), values.end());
  std::vector<double> axis;
  for (double v : values)
    if (axis.empty() || v - axis.back() > kGridTolerance_deg)
      axis.push_back(v);
  if (axis.size() < 2 || std::abs(axis.front()) > kGridTolerance_deg ||
      std::abs(axis.back() - last) > kGridTolerance_deg) {
    throw Error({.file = file,
                 .field = name,
                 .expected = "a grid from 0 to " + detail::format_value(last) + " deg",
                 .got = std::to_string(axis.size()) + " distinct values from " +
                        detail::format_value(axis.empty() ? 0 : axis.front()) + " to " +
                        detail::format_value(axis.empty() ? 0 : axis.back())},
                "tabulated BRDF: irregular grid");
  }
  const double step = last / static_cast<double>(axis.size() - 1);
  for (std::size_t i = 0; i < axis.size(); ++i) {
    if (std::abs(axis[i] - step * static_cast<double>(i)) > kGridTolerance_deg) {
      throw Error({.file = file,
                   .field = name,
                   .expected = "uniform spacing " + detail::format_value(step) + " deg",
                   .got = detail::format_value(axis[i]) + " as value " + std::to_string(i)},
                  "tabulated BRDF: irregular grid");
    }
  }
  return axis;
}

}  // namespace

TabulatedGrid read_tabulated_csv(const std::filesystem::path& csv,
                                 std::span<const std::string> bands) {
  const std::string file = csv.string();
  std::ifstream in(csv);
  if (!in)
    throw Error({.file = file}, "cannot open tabulated BRDF '" + file + "'");
  std::string line;
  int line_number = 0;
  std::vector<std::string> header;
  int header_line = 0;
  struct Row {
    int line;
    double theta_i, theta_o, phi;
    std::vector<double> values;
  };
  std::vector<Row> rows;
  std::vector<std::size_t> columns;  // CSV column of each kept band
  TabulatedGrid grid;
  while (std::getline(in, line)) {
    ++line_number;
    const auto start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#')
      continue;
    std::vector<std::string> fields = split_csv(line);
    if (header.empty()) {
      header = fields;
      header_line = line_number;
      if (header.size() < 4 || header[0] != "theta_i_deg" || header[1] != "theta_o_deg" ||
          header[2] != "phi_d_deg") {
        fail_at(file, line_number, "header", "theta_i_deg,theta_o_deg,phi_d_deg,<band>,...",
                quote_for_message(line), "tabulated BRDF: bad header");
      }
      if (bands.empty()) {
        for (std::size_t c = 3; c < header.size(); ++c) {
          columns.push_back(c);
          grid.band_names.push_back(header[c]);
        }
      } else {
        for (const std::string& band : bands) {
          const auto it = std::find(header.begin() + 3, header.end(), band);
          if (it == header.end()) {
            fail_at(file, header_line, band, "a column named '" + band + "'",
                    quote_for_message(line), "tabulated BRDF: missing band '" + band + "'");
          }
          columns.push_back(static_cast<std::size_t>(it - header.begin()));
          grid.band_names.push_back(band);
        }
      }
      continue;
    }
    if (fields.size() != header.size()) {
      fail_at(file, line_number, "row", std::to_string(header.size()) + " fields",
              std::to_string(fields.size()), "tabulated BRDF: wrong number of fields");
    }
    auto number = [&](std::size_t c) {
      double v = 0.0;
      const std::string& s = fields[c];
      const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
      if (ec != std::errc{} || end != s.data() + s.size() || s.empty()) {
        fail_at(file, line_number, header[c], "a number", quote_for_message(s),
                "tabulated BRDF: not a number");
      }
      if (!std::isfinite(v)) {
        fail_at(file, line_number, header[c], "a finite number", s,
                "tabulated BRDF: non-finite value");
      }
      return v;
    };
    Row row{line_number, number(0), number(1), number(2), {}};
    for (const std::size_t c : columns) {
      const double v = number(c);
      if (v < 0.0) {
        fail_at(file, line_number, header[c], "a BRDF value >= 0 sr^-1", detail::format_value(v),
                "tabulated BRDF: negative value");
      }
      row.values.push_back(v);
    }
    rows.push_back(std::move(row));
  }
  if (header.empty())
    throw Error({.file = file}, "tabulated BRDF: no header line");
  std::vector<double> ti, to, ph;
  for (const Row& r : rows) {
    ti.push_back(r.theta_i);
    to.push_back(r.theta_o);
    ph.push_back(r.phi);
  }
  grid.theta_deg = uniform_axis(ti, 90.0, file, "theta_i_deg");
  const std::vector<double> theta_o = uniform_axis(to, 90.0, file, "theta_o_deg");
  grid.phi_deg = uniform_axis(ph, 180.0, file, "phi_d_deg");
  if (theta_o.size() != grid.theta_deg.size()) {
    throw Error({.file = file,
                 .field = "theta_o_deg",
                 .expected = "the same grid as theta_i_deg (" +
                             std::to_string(grid.theta_deg.size()) + " values)",
                 .got = std::to_string(theta_o.size()) + " values"},
                "tabulated BRDF: irregular grid");
  }
  const std::size_t nt = grid.theta_deg.size(), np = grid.phi_deg.size(), nb = columns.size();
  if (rows.size() != nt * nt * np) {
    throw Error({.file = file,
                 .field = "rows",
                 .expected = std::to_string(nt * nt * np) + " rows (" + std::to_string(nt) + " x " +
                             std::to_string(nt) + " x " + std::to_string(np) + ")",
                 .got = std::to_string(rows.size())},
                "tabulated BRDF: incomplete grid");
  }
  // Rows in grid order: θi slowest, then θo, φd fastest (each once).
  const double st = 90.0 / static_cast<double>(nt - 1), sp = 180.0 / static_cast<double>(np - 1);
  grid.values.assign(rows.size() * nb, 0.0);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::size_t i = r / (nt * np), o = (r / np) % nt, p = r % np;
    const Row& row = rows[r];
    if (std::abs(row.theta_i - st * static_cast<double>(i)) > kGridTolerance_deg ||
        std::abs(row.theta_o - st * static_cast<double>(o)) > kGridTolerance_deg ||
        std::abs(row.phi - sp * static_cast<double>(p)) > kGridTolerance_deg) {
      std::ostringstream expected;
      expected << "theta_i_deg=" << st * static_cast<double>(i)
               << ", theta_o_deg=" << st * static_cast<double>(o)
               << ", phi_d_deg=" << sp * static_cast<double>(p)
               << " (grid order: theta_i slowest, phi_d fastest)";
      fail_at(file, row.line, "row", expected.str(),
              detail::format_value(row.theta_i) + ", " + detail::format_value(row.theta_o) + ", " +
                  detail::format_value(row.phi),
              "tabulated BRDF: irregular grid (row out of order or duplicated)");
    }
    std::copy(row.values.begin(), row.values.end(),
              grid.values.begin() + static_cast<std::ptrdiff_t>(r * nb));
  }
  return grid;
}

TabulatedBrdf::TabulatedBrdf(TabulatedGrid grid, std::string source) : grid_(std::move(grid)) {
  n_theta_ = grid_.theta_deg.size();
  n_phi_ = grid_.phi_deg.size();
  bands_ = grid_.band_names.size();
  if (n_theta_ < 2 || n_phi_ < 2 || bands_ == 0 ||
      grid_.values.size() != n_theta_ * n_theta_ * n_phi_ * bands_) {
    throw Error({.file = source,
                 .field = "values",
                 .expected = "nθ >= 2, nφ >= 2, >= 1 band and nθ² nφ bands values",
                 .got = std::to_string(grid_.values.size()) + " values"},
                "tabulated BRDF: inconsistent grid");
  }
  for (const double v : grid_.values) {
    if (!std::isfinite(v) || v < 0.0) {
      throw Error({.file = source,
                   .field = "values",
                   .expected = "finite values >= 0",
                   .got = detail::format_value(v)},
                  "tabulated BRDF: bad value");
    }
  }
  theta_step_deg_ = 90.0 / static_cast<double>(n_theta_ - 1);
  phi_step_deg_ = 180.0 / static_cast<double>(n_phi_ - 1);

  // ρ_dh at each grid θo (exact for the interpolant up to the θi quadrature): the φ integral
  // of a piecewise-linear function is the trapezoid rule; full azimuth = 2 × [0, π]; in θi,
  // 8-point Gauss–Legendre per cell of the linear interpolant times cos θ sin θ.
  const GaussLegendreRule rule = gauss_legendre_rule(8);
  dhr_.assign(n_theta_ * bands_, 0.0);
  std::vector<double> azimuthal(n_theta_);
  for (std::size_t o = 0; o < n_theta_; ++o) {
    for (std::size_t k = 0; k < bands_; ++k) {
      for (std::size_t i = 0; i < n_theta_; ++i) {
        double sum = 0.0;
        for (std::size_t p = 0; p + 1 < n_phi_; ++p)
          sum += 0.5 * (at(i, o, p, k) + at(i, o, p + 1, k));
        azimuthal[i] = 2.0 * sum * phi_step_deg_ * kRadiansPerDegree;
      }
      double total = 0.0;
      const double h = theta_step_deg_ * kRadiansPerDegree;
      for (std::size_t i = 0; i + 1 < n_theta_; ++i) {
        for (std::size_t q = 0; q < rule.nodes.size(); ++q) {
          const double s = 0.5 * (rule.nodes[q] + 1.0);
          const double theta = (static_cast<double>(i) + s) * h;
          const double value = (1.0 - s) * azimuthal[i] + s * azimuthal[i + 1];
          total += 0.5 * h * rule.weights[q] * value * std::cos(theta) * std::sin(theta);
        }
      }
      dhr_[o * bands_ + k] = total;
      if (total > 1.0 + 1e-3) {
        throw Error({.file = source,
                     .field = grid_.band_names[k],
                     .expected = "directional-hemispherical reflectance <= 1 + 1e-3",
                     .got = detail::format_value(total) +
                            " at theta_o = " + detail::format_value(grid_.theta_deg[o]) + " deg"},
                    "tabulated BRDF: reflects more energy than it receives (band '" +
                        grid_.band_names[k] + "')");
      }
    }
  }
  for (std::size_t i = 0; i < n_theta_; ++i)
    for (std::size_t o = 0; o < n_theta_; ++o)
      for (std::size_t p = 0; p < n_phi_; ++p)
        for (std::size_t k = 0; k < bands_; ++k) {
          const double a = at(i, o, p, k), b = at(o, i, p, k);
          const double m = std::max(a, b);
          if (m > 0.0)
            max_relative_asymmetry_ = std::max(max_relative_asymmetry_, std::abs(a - b) / m);
        }
}

void TabulatedBrdf::evaluate(const Vec3& wi, const Vec3& wo, std::span<double> out) const {
  if (wi.z <= 0.0 || wo.z <= 0.0) {
    std::fill(out.begin(), out.end(), 0.0);
    return;
  }
  const double ti = std::acos(std::min(1.0, wi.z)) / kRadiansPerDegree / theta_step_deg_;
  const double to = std::acos(std::min(1.0, wo.z)) / kRadiansPerDegree / theta_step_deg_;
  const double cross_z = wi.x * wo.y - wi.y * wo.x;
  const double dot_xy = wi.x * wo.x + wi.y * wo.y;
  const double phi =
      (cross_z == 0.0 && dot_xy == 0.0) ? 0.0 : std::atan2(std::abs(cross_z), dot_xy);
  const double tp = phi / kRadiansPerDegree / phi_step_deg_;
  auto cell = [](double x, std::size_t n, std::size_t& i) {
    i = std::min(static_cast<std::size_t>(std::max(0.0, x)), n - 2);
    return std::clamp(x - static_cast<double>(i), 0.0, 1.0);
  };
  std::size_t i = 0, o = 0, p = 0;
  const double fi = cell(ti, n_theta_, i), fo = cell(to, n_theta_, o), fp = cell(tp, n_phi_, p);
  for (std::size_t k = 0; k < bands_; ++k) {
    double value = 0.0;
    for (std::size_t a = 0; a < 2; ++a)
      for (std::size_t b = 0; b < 2; ++b)
        for (std::size_t c = 0; c < 2; ++c) {
          const double w = (a ? fi : 1.0 - fi) * (b ? fo : 1.0 - fo) * (c ? fp : 1.0 - fp);
          value += w * at(i + a, o + b, p + c, k);
        }
    out[k] = value;
  }
}

BrdfSample TabulatedBrdf::sample(const Vec3& wo, double u1, double u2) const {
  if (wo.z <= 0.0)
    return {};
  const Vec3 wi = sample_cosine_hemisphere(u1, u2);
  return {wi, cosine_hemisphere_pdf(wi)};
}

double TabulatedBrdf::pdf_sr(const Vec3& wi, const Vec3& wo) const {
  return wo.z > 0.0 ? cosine_hemisphere_pdf(wi) : 0.0;
}

double TabulatedBrdf::directional_hemispherical_reflectance(double cos_theta,
                                                            std::size_t band) const {
  const double x = std::acos(std::clamp(cos_theta, 0.0, 1.0)) / kRadiansPerDegree / theta_step_deg_;
  const std::size_t o = std::min(static_cast<std::size_t>(x), n_theta_ - 2);
  const double f = std::clamp(x - static_cast<double>(o), 0.0, 1.0);
  return (1.0 - f) * dhr_[o * bands_ + band] + f * dhr_[(o + 1) * bands_ + band];
}

}  // namespace rv::brdf
