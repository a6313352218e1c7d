#include "rv/spectral/spectrum.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "rv/core/error.hpp"

namespace rv::spectral {
namespace {

std::string number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

// Linear interpolation inside sample interval i (wavelengths[i] <= x <= wavelengths[i+1]).
double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, std::size_t i,
                   double x) {
  const double t = (x - xs[i]) / (xs[i + 1] - xs[i]);
  return ys[i] + t * (ys[i + 1] - ys[i]);
}

// Index of the interval holding x (clamped to the last interval at the upper end).
std::size_t interval_of(const std::vector<double>& xs, double x) {
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  const auto index = static_cast<std::size_t>(std::distance(xs.begin(), it));
  return std::clamp<std::size_t>(index == 0 ? 0 : index - 1, 0, xs.size() - 2);
}

// Gauss–Legendre nodes and weights on [−1, 1] (Abramowitz & Stegun, Table 25.4), ascending
// nodes so that the forward sweep over factor intervals stays monotonic.
struct GaussRule {
  std::size_t count;
  std::array<double, 4> nodes;
  std::array<double, 4> weights;
};

const GaussRule& gauss_rule_for_degree(std::size_t degree) {
  static const GaussRule two{
      2, {-0.5773502691896257645, 0.5773502691896257645, 0, 0}, {1, 1, 0, 0}};
  static const GaussRule three{3,
                               {-0.7745966692414833770, 0.0, 0.7745966692414833770, 0},
                               {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0, 0}};
  static const GaussRule four{
      4,
      {-0.8611363115940525752, -0.3399810435848562648, 0.3399810435848562648,
       0.8611363115940525752},
      {0.3478548451374538574, 0.6521451548625461426, 0.6521451548625461426, 0.3478548451374538574}};
  if (degree <= 3)
    return two;
  if (degree <= 5)
    return three;
  return four;
}

}  // namespace

Spectrum::Spectrum(std::string name, std::vector<double> wavelengths_nm, std::vector<double> values,
                   std::string unit, std::string source)
    : name_(std::move(name)),
      unit_(std::move(unit)),
      source_(std::move(source)),
      wavelengths_nm_(std::move(wavelengths_nm)),
      values_(std::move(values)) {
  const ErrorContext where{.file = source_, .field = name_};
  if (wavelengths_nm_.size() != values_.size()) {
    throw Error(where, "spectrum has " + std::to_string(wavelengths_nm_.size()) +
                           " wavelengths but " + std::to_string(values_.size()) + " values");
  }
  if (values_.size() < 2) {
    throw Error(where,
                "spectrum needs at least two samples, has " + std::to_string(values_.size()));
  }
  for (std::size_t i = 0; i < values_.size(); ++i) {
    if (!std::isfinite(wavelengths_nm_[i]) || !std::isfinite(values_[i])) {
      throw Error(where, "sample " + std::to_string(i) + " is not finite (" +
                             number(wavelengths_nm_[i]) + " nm, " + number(values_[i]) + ")");
    }
    if (i > 0 && !(wavelengths_nm_[i] > wavelengths_nm_[i - 1])) {
      throw Error(where, "wavelengths must increase strictly: " + number(wavelengths_nm_[i]) +
                             " nm follows " + number(wavelengths_nm_[i - 1]) + " nm");
    }
  }
}

double Spectrum::value_at(double wavelength_nm) const {
  if (!covers(wavelength_nm)) {
    throw Error({.file = source_, .field = name_},
                number(wavelength_nm) + " nm is outside the tabulated range " + number(min_nm()) +
                    "–" + number(max_nm()) + " nm");
  }
  return interpolate(wavelengths_nm_, values_, interval_of(wavelengths_nm_, wavelength_nm),
                     wavelength_nm);
}

Spectrum Spectrum::resampled(const std::vector<double>& grid_nm) const {
  std::vector<double> values;
  values.reserve(grid_nm.size());
  for (const double wavelength : grid_nm)
    values.push_back(value_at(wavelength));
  return Spectrum(name_, grid_nm, std::move(values), unit_, source_);
}

Spectrum Spectrum::scaled(double factor, std::string unit) const {
  std::vector<double> values = values_;
  for (double& value : values)
    value *= factor;
  return Spectrum(name_, wavelengths_nm_, std::move(values), std::move(unit), source_);
}

Spectrum Spectrum::renamed(std::string name) const {
  return Spectrum(std::move(name), wavelengths_nm_, values_, unit_, source_);
}

double Spectrum::integral() const {
  return integral(min_nm(), max_nm());
}

double Spectrum::integral(double lo_nm, double hi_nm) const {
  const Spectrum* self = this;
  return integrate_product(std::span<const Spectrum* const>(&self, 1), lo_nm, hi_nm);
}

WavelengthRange common_range(std::span<const Spectrum* const> spectra) {
  if (spectra.empty())
    throw Error("no spectra given for a common wavelength range");
  WavelengthRange range{spectra.front()->min_nm(), spectra.front()->max_nm()};
  for (const Spectrum* s : spectra) {
    range.lo_nm = std::max(range.lo_nm, s->min_nm());
    range.hi_nm = std::min(range.hi_nm, s->max_nm());
  }
  if (!(range.hi_nm > range.lo_nm)) {
    std::string names;
    for (const Spectrum* s : spectra) {
      names += (names.empty() ? "" : ", ") + s->name() + " (" + number(s->min_nm()) + "–" +
               number(s->max_nm()) + " nm)";
    }
    throw Error("spectra do not overlap in wavelength: " + names);
  }
  return range;
}

double integrate_product(std::span<const Spectrum* const> factors, double lo_nm, double hi_nm) {
  if (factors.empty() || factors.size() > kMaxProductFactors) {
    throw Error("integrate_product takes one to " + std::to_string(kMaxProductFactors) +
                " spectra, got " + std::to_string(factors.size()));
  }
  if (!(hi_nm >= lo_nm) || !std::isfinite(lo_nm) || !std::isfinite(hi_nm)) {
    throw Error("integration range " + number(lo_nm) + "–" + number(hi_nm) + " nm is invalid");
  }
  for (const Spectrum* factor : factors) {
    if (!factor->covers(lo_nm) || !factor->covers(hi_nm)) {
      throw Error({.file = factor->source(), .field = factor->name()},
                  "does not cover the integration range " + number(lo_nm) + "–" + number(hi_nm) +
                      " nm (tabulated " + number(factor->min_nm()) + "–" +
                      number(factor->max_nm()) + " nm)");
    }
  }
  // Merged knots inside (lo, hi): between two consecutive ones every factor is linear.
  std::vector<double> knots{lo_nm, hi_nm};
  for (const Spectrum* factor : factors) {
    for (const double w : factor->wavelengths_nm()) {
      if (w > lo_nm && w < hi_nm)
        knots.push_back(w);
    }
  }
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end()), knots.end());

  // Sweep each factor's interval index forward instead of searching at every knot.
  std::vector<std::size_t> cursor(factors.size());
  for (std::size_t f = 0; f < factors.size(); ++f) {
    cursor[f] = interval_of(factors[f]->wavelengths_nm(), lo_nm);
  }
  const auto product_at = [&](double x) {
    double product = 1.0;
    for (std::size_t f = 0; f < factors.size(); ++f) {
      const auto& xs = factors[f]->wavelengths_nm();
      while (cursor[f] + 2 < xs.size() && xs[cursor[f] + 1] < x)
        ++cursor[f];
      product *= interpolate(xs, factors[f]->values(), cursor[f], x);
    }
    return product;
  };

  // n-point Gauss–Legendre is exact for degree 2n − 1; the integrand has degree F.
  const GaussRule& rule = gauss_rule_for_degree(factors.size());
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
    const double half = 0.5 * (knots[k + 1] - knots[k]);
    const double mid = 0.5 * (knots[k + 1] + knots[k]);
    double segment = 0.0;
    for (std::size_t q = 0; q < rule.count; ++q) {
      segment += rule.weights[q] * product_at(mid + half * rule.nodes[q]);
    }
    sum += half * segment;
  }
  return sum;
}

std::vector<double> uniform_grid_nm(double lo_nm, double hi_nm, double step_nm) {
  if (!(step_nm > 0.0) || !(hi_nm > lo_nm) || !std::isfinite(lo_nm) || !std::isfinite(hi_nm)) {
    throw Error("invalid wavelength grid " + number(lo_nm) + "–" + number(hi_nm) + " nm, step " +
                number(step_nm) + " nm");
  }
  std::vector<double> grid;
  // Multiply rather than accumulate so that 1-nm grids stay exact integers.
  const auto count = static_cast<std::size_t>(std::floor((hi_nm - lo_nm) / step_nm + 1e-9));
  for (std::size_t i = 0; i <= count; ++i) {
    grid.push_back(lo_nm + static_cast<double>(i) * step_nm);
  }
  return grid;
}

}  // namespace rv::spectral
