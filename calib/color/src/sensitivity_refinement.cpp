#include "rv/calib/sensitivity_refinement.hpp"

#include <cmath>
#include <numbers>

#include <ceres/ceres.h>

#include "rv/core/error.hpp"

namespace rv::calib {
namespace {

constexpr int kParams = 5;  // per band: log a, δ, b1, b2, b3

double legendre(int j, double x) {
  switch (j) {
    case 1:
      return x;
    case 2:
      return 0.5 * (3 * x * x - 1);
    default:
      return 0.5 * (5 * x * x * x - 3 * x);
  }
}

struct Grid {
  std::vector<double> nm, weight;  // trapezoid weights
};

Grid grid_of(const spectral::Spectrum& e) {
  Grid g{.nm = e.wavelengths_nm(), .weight = std::vector<double>(e.size(), 0.0)};
  for (std::size_t i = 0; i + 1 < e.size(); ++i) {
    const double h = g.nm[i + 1] - g.nm[i];
    g.weight[i] += 0.5 * h;
    g.weight[i + 1] += 0.5 * h;
  }
  return g;
}

// ∫ρ E r'_k dλ / (π ∫r_k dλ) with the parameters p = (log a, δ, b1..b3).
double integral(const double* p, const spectral::Spectrum& r, double r_area, const Grid& g,
                const std::vector<double>& rho_e) {
  double sum = 0;
  for (std::size_t i = 0; i < g.nm.size(); ++i) {
    const double shifted = g.nm[i] - p[1];
    if (!r.covers(shifted))
      continue;
    const double x = (g.nm[i] - 580.0) / 200.0;
    const double pert =
        std::exp(p[2] * legendre(1, x) + p[3] * legendre(2, x) + p[4] * legendre(3, x));
    sum += g.weight[i] * rho_e[i] * r.value_at(shifted) * pert;
  }
  return std::exp(p[0]) * sum / (std::numbers::pi * r_area);
}

struct DataResidual {
  const spectral::Spectrum* r;
  double r_area;
  const Grid* g;
  std::vector<double> rho_e;
  double measured, sigma;
  bool operator()(const double* p, double* out) const {
    out[0] = (integral(p, *r, r_area, *g, rho_e) - measured) / sigma;
    return std::isfinite(out[0]);
  }
};

struct Prior {
  template <typename T>
  bool operator()(const T* p, T* out) const {
    out[0] = p[1] / T(10.0);
    for (int j = 0; j < 3; ++j)
      out[1 + j] = p[2 + j] / T(0.3);
    return true;
  }
};

std::vector<double> rho_e_of(const spectral::Spectrum& rho, const spectral::Spectrum& e) {
  std::vector<double> v;
  for (std::size_t i = 0; i < e.size(); ++i) {
    const double w = e.wavelengths_nm()[i];
    v.push_back(rho.covers(w) ? rho.value_at(w) * e.values()[i] : 0.0);
  }
  return v;
}

}  // namespace

std::array<double, 3> SensitivityRefinement::predict(const spectral::Spectrum& reflectance) const {
  const Grid g = grid_of(irradiance);
  const auto rho_e = rho_e_of(reflectance, irradiance);
  std::array<double, 3> out{};
  for (std::size_t k = 0; k < 3; ++k) {
    const std::array<double, kParams> p{std::log(scale[k]), shift_nm[k], perturbation[k][0],
                                        perturbation[k][1], perturbation[k][2]};
    out[k] =
        integral(p.data(), bands.bands[k].response, bands.bands[k].response.integral(), g, rho_e);
  }
  return out;
}

std::vector<spectral::Spectrum> SensitivityRefinement::refined_responses() const {
  std::vector<spectral::Spectrum> out;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& r = bands.bands.at(k).response;
    std::vector<double> values;
    for (const double nm : r.wavelengths_nm()) {
      const double shifted = nm - shift_nm[k];
      if (!r.covers(shifted)) {
        values.push_back(0.0);
        continue;
      }
      const double x = (nm - 580.0) / 200.0;
      double exponent = 0.0;
      for (int j = 1; j <= 3; ++j)
        exponent += perturbation[k][static_cast<std::size_t>(j - 1)] * legendre(j, x);
      values.push_back(r.value_at(shifted) * std::exp(exponent));
    }
    out.emplace_back(bands.bands[k].name, r.wavelengths_nm(), std::move(values), r.unit(),
                     "refined on the ColorChecker from " + bands.name);
  }
  return out;
}

SensitivityRefinement refine_sensitivities(const std::vector<spectral::Spectrum>& reflectances,
                                           const spectral::Spectrum& irradiance,
                                           const spectral::BandSet& camera,
                                           const std::vector<std::array<double, 3>>& measured,
                                           const std::vector<bool>& used) {
  std::size_t n_used = 0;
  for (std::size_t p = 0; p < used.size(); ++p)
    n_used += used[p] ? 1U : 0U;
  if (n_used < 8 || camera.bands.size() != 3 || reflectances.size() != measured.size()) {
    throw Error({.field = "patches", .expected = "at least 8 usable patches and three bands"},
                "cannot refine the camera sensitivities");
  }
  const Grid g = grid_of(irradiance);
  std::array<double, 3> white{};
  for (std::size_t p = 0; p < measured.size(); ++p) {
    for (std::size_t k = 0; k < 3; ++k)
      white[k] = std::max(white[k], measured[p][k]);
  }
  std::array<std::array<double, kParams>, 3> params{};
  ceres::Problem problem;
  std::vector<std::vector<double>> rho_e;
  for (const auto& rho : reflectances)
    rho_e.push_back(rho_e_of(rho, irradiance));
  double before = 0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& r = camera.bands[k].response;
    const double area = r.integral();
    // Start: the scale that matches the brightest used patch with the catalogue curve.
    double num = 0, den = 0;
    for (std::size_t p = 0; p < measured.size(); ++p) {
      if (!used[p])
        continue;
      const std::array<double, kParams> zero{0, 0, 0, 0, 0};
      const double pred = integral(zero.data(), r, area, g, rho_e[p]);
      num += pred * measured[p][k];
      den += pred * pred;
    }
    if (!(den > 0) || !(num > 0))
      throw Error("cannot refine the camera sensitivities: no signal");
    params[k] = {std::log(num / den), 0, 0, 0, 0};
    for (std::size_t p = 0; p < measured.size(); ++p) {
      if (!used[p])
        continue;
      const double sigma = 0.005 * std::abs(measured[p][k]) + 0.001 * white[k];
      const double rel = (integral(params[k].data(), r, area, g, rho_e[p]) - measured[p][k]) /
                         (measured[p][k] + 0.01 * white[k]);
      before += rel * rel;
      ++count;
      problem.AddResidualBlock(
          new ceres::NumericDiffCostFunction<DataResidual, ceres::CENTRAL, 1, kParams>(
              new DataResidual{&r, area, &g, rho_e[p], measured[p][k], sigma}),
          nullptr, params[k].data());
    }
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Prior, 4, kParams>(new Prior{}),
                             nullptr, params[k].data());
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 100;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  SensitivityRefinement out;
  out.bands = camera;
  out.irradiance = irradiance;
  out.iterations = static_cast<int>(summary.iterations.size());
  double after = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    out.scale[k] = std::exp(params[k][0]);
    out.shift_nm[k] = params[k][1];
    out.perturbation[k] = {params[k][2], params[k][3], params[k][4]};
    for (std::size_t p = 0; p < measured.size(); ++p) {
      if (!used[p])
        continue;
      const double rel = (integral(params[k].data(), camera.bands[k].response,
                                   camera.bands[k].response.integral(), g, rho_e[p]) -
                          measured[p][k]) /
                         (measured[p][k] + 0.01 * white[k]);
      after += rel * rel;
    }
  }
  out.rms_rel_before = std::sqrt(before / static_cast<double>(count));
  out.rms_rel_after = std::sqrt(after / static_cast<double>(count));
  for (const double v : {out.rms_rel_before, out.rms_rel_after}) {
    if (!std::isfinite(v))
      throw Error("sensitivity refinement: non-finite residual");
  }
  return out;
}

}  // namespace rv::calib
