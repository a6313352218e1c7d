#include "rv/spectral/band_average.hpp"

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "rv/core/error.hpp"

namespace rv::spectral {

BandAverage band_average(const Spectrum& spectrum, const Band& band,
                         const BandAverageOptions& options) {
  std::vector<const Spectrum*> weights{&band.response};
  if (options.illuminant != nullptr)
    weights.push_back(options.illuminant);
  std::vector<const Spectrum*> all = weights;
  all.push_back(&spectrum);
  const WavelengthRange range = common_range(all);

  const double band_area = band.response.integral();
  const double covered_area = band.response.integral(range.lo_nm, range.hi_nm);
  const double uncovered = std::max(0.0, 1.0 - covered_area / band_area);
  if (uncovered > options.max_uncovered_fraction) {
    throw Error({.field = spectrum.name(),
                 .expected = "data covering the band (at most " +
                             std::to_string(100.0 * options.max_uncovered_fraction) +
                             " % of its response outside)",
                 .got = std::to_string(100.0 * uncovered) + " % outside the common range " +
                        std::to_string(range.lo_nm) + "–" + std::to_string(range.hi_nm) + " nm"},
                "spectrum does not cover band '" + band.name + "'");
  }
  const double weight = integrate_product(weights, range.lo_nm, range.hi_nm);
  if (!(weight > 0.0) || !std::isfinite(weight)) {
    throw Error({.field = band.name, .expected = "a positive weight ∫E r dλ"},
                "band has no weight over " + std::to_string(range.lo_nm) + "–" +
                    std::to_string(range.hi_nm) + " nm (illuminant zero there?)");
  }
  const double numerator = integrate_product(all, range.lo_nm, range.hi_nm);
  return BandAverage{numerator / weight, weight, uncovered, range};
}

double band_average_sampled(const Spectrum& spectrum, const Band& band,
                            const BandAverageOptions& options, double step_nm) {
  std::vector<const Spectrum*> all{&band.response, &spectrum};
  if (options.illuminant != nullptr)
    all.push_back(options.illuminant);
  const WavelengthRange range = common_range(all);
  auto grid = uniform_grid_nm(range.lo_nm, range.hi_nm, step_nm);
  if (grid.back() < range.hi_nm)
    grid.push_back(range.hi_nm);  // close the range
  double numerator = 0.0;
  double weight = 0.0;
  for (std::size_t i = 0; i + 1 < grid.size(); ++i) {
    const auto sample = [&](double x, double& w) {
      w = band.response.value_at(x) *
          (options.illuminant != nullptr ? options.illuminant->value_at(x) : 1.0);
      return w * spectrum.value_at(x);
    };
    double wa = 0.0;
    double wb = 0.0;
    const double fa = sample(grid[i], wa);
    const double fb = sample(grid[i + 1], wb);
    const double h = grid[i + 1] - grid[i];
    numerator += 0.5 * h * (fa + fb);
    weight += 0.5 * h * (wa + wb);
  }
  if (!(weight > 0.0)) {
    throw Error({.field = band.name, .expected = "a positive weight"}, "band has no weight");
  }
  return numerator / weight;
}

}  // namespace rv::spectral
