#include "rv/skyfill/aureole.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"

namespace rv::skyfill {
namespace {}

AureoleFit::AureoleFit(const std::vector<AureoleSample>& samples, double disk_radius_rad,
                       std::size_t min_samples)
    : count_(samples.size()), disk_radius_rad_(disk_radius_rad) {
  if (samples.size() < std::max<std::size_t>(min_samples, 3))
    throw Error({.field = "aureole ring",
                 .expected = "at least " + std::to_string(std::max<std::size_t>(min_samples, 3)) +
                             " unsaturated measured pixels",
                 .got = std::to_string(samples.size())},
                "too few pixels around the saturated region to fit the aureole");
  const std::size_t bands = samples.front().radiance.size();
  const auto n = static_cast<double>(samples.size());
  std::vector<double> x(samples.size());
  min_angle_rad_ = samples.front().scattering_angle_rad;
  max_angle_rad_ = min_angle_rad_;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double chi = samples[i].scattering_angle_rad;
    if (!(chi > 0.0) || !std::isfinite(chi) || samples[i].radiance.size() != bands)
      throw Error({.field = "aureole ring", .expected = "positive angles, one radiance per band"},
                  "bad aureole sample");
    x[i] = std::log(chi / kRadiansPerDegree);
    x_mean_ += x[i] / n;
    min_angle_rad_ = std::min(min_angle_rad_, chi);
    max_angle_rad_ = std::max(max_angle_rad_, chi);
  }
  for (const double xi : x)
    sxx_ += (xi - x_mean_) * (xi - x_mean_);
  if (!(sxx_ > 1e-12))
    throw Error({.field = "aureole ring", .expected = "pixels at more than one scattering angle"},
                "the aureole's slope is undetermined");
  for (std::size_t b = 0; b < bands; ++b) {
    std::vector<double> y(samples.size());
    double y_mean = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double v = samples[i].radiance[b];
      if (!(v > 0.0) || !std::isfinite(v))
        throw Error(
            {.field = "aureole ring", .expected = "positive radiance", .got = std::to_string(v)},
            "cannot fit the aureole to a non-positive radiance");
      y[i] = std::log(v);
      y_mean += y[i] / n;
    }
    double sxy = 0;
    for (std::size_t i = 0; i < samples.size(); ++i)
      sxy += (x[i] - x_mean_) * (y[i] - y_mean);
    AureoleBandFit fit;
    const double slope = sxy / sxx_;
    fit.exponent = -slope;
    const double intercept = y_mean - slope * x_mean_;
    fit.amplitude = std::exp(intercept);
    double ss = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double r = y[i] - (intercept + slope * x[i]);
      ss += r * r;
      fit.max_abs_log = std::max(fit.max_abs_log, std::abs(r));
    }
    fit.rms_log = std::sqrt(ss / std::max(n - 2.0, 1.0));
    if (!std::isfinite(fit.amplitude) || !std::isfinite(fit.exponent))
      throw Error("the aureole fit is not finite");
    fits_.push_back(fit);
  }
}

double AureoleFit::radiance(std::size_t band, double chi) const {
  const auto& f = fits_.at(band);
  return f.amplitude * std::pow(std::max(chi, disk_radius_rad_) / kRadiansPerDegree, -f.exponent);
}

double AureoleFit::relative_sigma(std::size_t band, double chi) const {
  const auto& f = fits_.at(band);
  const double x = std::log(std::max(chi, disk_radius_rad_) / kRadiansPerDegree);
  const double prediction =
      f.rms_log * f.rms_log *
      (1.0 / static_cast<double>(count_) + (x - x_mean_) * (x - x_mean_) / sxx_);
  return std::sqrt(f.rms_log * f.rms_log + prediction);
}

}  // namespace rv::skyfill
