#include "rv/calib/colour_model.hpp"

#include <algorithm>
#include <cmath>

#include "rv/core/error.hpp"

namespace rv::calib {

std::string to_string(ColourModelKind kind) {
  switch (kind) {
    case ColourModelKind::linear3x3:
      return "linear-3x3";
    case ColourModelKind::root_polynomial2:
      return "root-polynomial-2";
    case ColourModelKind::polynomial2:
      return "polynomial-2";
  }
  return "?";
}
std::size_t term_count(ColourModelKind kind) {
  return kind == ColourModelKind::linear3x3 ? 3 : kind == ColourModelKind::root_polynomial2 ? 6 : 9;
}
std::vector<std::string> term_names(ColourModelKind kind) {
  switch (kind) {
    case ColourModelKind::linear3x3:
      return {"R", "G", "B"};
    case ColourModelKind::root_polynomial2:
      return {"R", "G", "B", "sqrt(RG)", "sqrt(GB)", "sqrt(RB)"};
    case ColourModelKind::polynomial2:
      return {"R", "G", "B", "R^2", "G^2", "B^2", "RG", "GB", "RB"};
  }
  return {};
}

std::vector<double> model_terms(ColourModelKind kind, const std::array<double, 3>& x) {
  const double r = x[0], g = x[1], b = x[2];
  switch (kind) {
    case ColourModelKind::linear3x3:
      return {r, g, b};
    case ColourModelKind::root_polynomial2:
      return {r,
              g,
              b,
              std::sqrt(std::max(0.0, r * g)),
              std::sqrt(std::max(0.0, g * b)),
              std::sqrt(std::max(0.0, r * b))};
    case ColourModelKind::polynomial2:
      return {r, g, b, r * r, g * g, b * b, r * g, g * b, r * b};
  }
  return {};
}

color::XYZ ColourModel::apply(const std::array<double, 3>& measured) const {
  const std::array<double, 3> x{measured[0] / input_scale, measured[1] / input_scale,
                                measured[2] / input_scale};
  const auto f = model_terms(kind, x);
  std::array<double, 3> xyz{};
  for (std::size_t j = 0; j < f.size() && j < columns.size(); ++j) {
    for (std::size_t i = 0; i < 3; ++i)
      xyz[i] += columns[j][i] * f[j];
  }
  if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2])) {
    throw Error({.field = to_string(kind), .expected = "finite camera values"},
                "colour model gave a non-finite XYZ");
  }
  return {xyz[0], xyz[1], xyz[2]};
}

}  // namespace rv::calib
