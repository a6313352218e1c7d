#include "rv/skyfill/clear_sky.hpp"

#include <cmath>
#include <string>

#include "rv/atmosphere/air_mass.hpp"
#include "rv/core/error.hpp"
#include "rv/spectral/band_average.hpp"

namespace rv::skyfill {
namespace {

constexpr double kTurbidityMax = 1.5;
constexpr double kAssumedOzoneAtmCm = 0.3;  // mid-latitude column (300 DU), assumed
constexpr double kGoldenRatio = 0.6180339887498949;

std::vector<double> model_diffuse(const atmosphere::Spectrl2Input& in,
                                  const std::vector<spectral::Band>& bands,
                                  const std::vector<double>& band_albedo) {
  if (band_albedo.empty()) {
    const atmosphere::Spectrl2Spectra s = atmosphere::spectrl2(in);
    return band_averages(
        atmosphere::spectrl2_spectrum(s, s.diffuse_horizontal, "diffuse_horizontal"), bands);
  }
  std::vector<double> out(bands.size());
  atmosphere::Spectrl2Input per_band = in;
  for (std::size_t k = 0; k < bands.size(); ++k) {
    per_band.ground_albedo = band_albedo[k];
    const atmosphere::Spectrl2Spectra s = atmosphere::spectrl2(per_band);
    out[k] =
        spectral::band_average(
            atmosphere::spectrl2_spectrum(s, s.diffuse_horizontal, "diffuse_horizontal"), bands[k])
            .value;
  }
  return out;
}

double log_misfit(const std::vector<double>& model, const std::vector<double>& measured) {
  double sum = 0;
  for (std::size_t k = 0; k < model.size(); ++k)
    sum += std::pow(std::log(model[k] / measured[k]), 2);
  return sum;
}

}  // namespace

double standard_pressure_hpa(double elevation_m) {
  if (!std::isfinite(elevation_m) || elevation_m < -500.0 || elevation_m > 11000.0)
    throw Error({.field = "elevation_m",
                 .expected = "-500 ... 11000 m (the troposphere)",
                 .got = std::to_string(elevation_m)},
                "no standard-atmosphere pressure for this elevation");
  return 1013.25 * std::pow(1.0 - 2.25577e-5 * elevation_m, 5.25588);
}

atmosphere::Spectrl2Input spectrl2_input(const MetInputs& met, double apparent_zenith_deg,
                                         int day_of_year, double site_elevation_m,
                                         double turbidity_500nm, nlohmann::json& sources) {
  atmosphere::Spectrl2Input in;
  in.apparent_zenith_deg = apparent_zenith_deg;
  in.incidence_deg = apparent_zenith_deg;
  in.day_of_year = day_of_year;
  in.ground_albedo = met.ground_albedo.value_or(kAssumedGroundAlbedo);
  const auto source = [&](const char* name, double value, const char* from) {
    sources[name] = {{"value", value}, {"source", from}};
  };
  // fill_sky records a measured or assumed albedo's source before calling; keep it.
  if (!sources.contains("ground_albedo"))
    source("ground_albedo", in.ground_albedo, met.ground_albedo ? "met" : "assumed");
  if (met.pressure_hpa) {
    in.pressure_pa = *met.pressure_hpa * 100.0;
    source("pressure_hpa", *met.pressure_hpa, "met");
  } else {
    const double p = standard_pressure_hpa(site_elevation_m);
    in.pressure_pa = p * 100.0;
    source("pressure_hpa", p, "ISO 2533 standard atmosphere at the site elevation");
  }
  if (met.precipitable_water_cm) {
    in.precipitable_water_cm = *met.precipitable_water_cm;
    source("precipitable_water_cm", in.precipitable_water_cm, "met");
  } else if (met.temperature_c && met.relative_humidity_pct) {
    in.precipitable_water_cm = atmosphere::precipitable_water_gueymard94_cm(
        *met.temperature_c, *met.relative_humidity_pct);
    source("precipitable_water_cm", in.precipitable_water_cm,
           "Gueymard (1994) from the met temperature and humidity");
  } else {
    source("precipitable_water_cm", in.precipitable_water_cm, "assumed (SPECTRL2 default)");
  }
  in.ozone_atm_cm = met.ozone_atm_cm.value_or(kAssumedOzoneAtmCm);
  source("ozone_atm_cm", in.ozone_atm_cm, met.ozone_atm_cm ? "met" : "assumed");
  in.aerosol_turbidity_500nm = turbidity_500nm;
  in.angstrom_alpha_below_500nm = met.angstrom_alpha;
  in.angstrom_alpha_from_500nm = met.angstrom_alpha;
  source("angstrom_alpha", met.angstrom_alpha, "met or SPECTRL2 rural default");
  return in;
}

std::vector<double> band_averages(const spectral::Spectrum& spectrum,
                                  const std::vector<spectral::Band>& bands) {
  std::vector<double> out;
  out.reserve(bands.size());
  for (const auto& band : bands)
    out.push_back(spectral::band_average(spectrum, band).value);
  return out;
}

TurbidityEstimate estimate_turbidity_from_diffuse(atmosphere::Spectrl2Input base,
                                                  const std::vector<spectral::Band>& bands,
                                                  const std::vector<double>& measured,
                                                  double diffuse_model_relative_uncertainty,
                                                  const std::vector<double>& band_albedo) {
  if (!(base.apparent_zenith_deg < 90.0))
    throw Error({.field = "apparent_zenith_deg",
                 .expected = "a sun above the horizon",
                 .got = std::to_string(base.apparent_zenith_deg)},
                "cannot estimate the turbidity from the sky");
  if (measured.size() != bands.size() || measured.empty())
    throw Error({.field = "measured_diffuse", .expected = "one value per band"},
                "cannot estimate the turbidity");
  for (std::size_t k = 0; k < measured.size(); ++k)
    if (!(measured[k] > 0.0) || !std::isfinite(measured[k]))
      throw Error({.field = bands[k].name,
                   .expected = "a positive measured diffuse irradiance",
                   .got = std::to_string(measured[k])},
                  "cannot estimate the turbidity from the sky");
  if (!band_albedo.empty() && band_albedo.size() != bands.size())
    throw Error({.field = "band_albedo", .expected = "none, or one value per band"},
                "cannot estimate the turbidity");
  TurbidityEstimate e;
  e.measured_diffuse = measured;
  const auto misfit = [&](double tau) {
    base.aerosol_turbidity_500nm = tau;
    ++e.evaluations;
    const auto d = model_diffuse(base, bands, band_albedo);
    for (const double v : d)
      if (!(v > 0.0))
        return 1e300;
    return log_misfit(d, measured);
  };
  // Grid, then golden section around the best node.
  constexpr int kNodes = 61;
  const double step = kTurbidityMax / (kNodes - 1);
  int best = 0;
  double best_value = misfit(0.0);
  for (int i = 1; i < kNodes; ++i) {
    const double v = misfit(step * i);
    if (v < best_value)
      best_value = v, best = i;
  }
  double lo = step * std::max(best - 1, 0), hi = step * std::min(best + 1, kNodes - 1);
  double a = hi - kGoldenRatio * (hi - lo), b = lo + kGoldenRatio * (hi - lo);
  double fa = misfit(a), fb = misfit(b);
  while (hi - lo > 1e-6) {
    if (fa < fb) {
      hi = b, b = a, fb = fa, a = hi - kGoldenRatio * (hi - lo), fa = misfit(a);
    } else {
      lo = a, a = b, fa = fb, b = lo + kGoldenRatio * (hi - lo), fb = misfit(b);
    }
  }
  e.turbidity_500nm = 0.5 * (lo + hi);
  e.at_bound = e.turbidity_500nm < 1e-3 || e.turbidity_500nm > kTurbidityMax - 1e-3;
  base.aerosol_turbidity_500nm = e.turbidity_500nm;
  e.model_diffuse = model_diffuse(base, bands, band_albedo);
  e.rms_log_residual =
      std::sqrt(log_misfit(e.model_diffuse, measured) / static_cast<double>(measured.size()));
  // Sensitivity d ln D / dτ by a central difference (mean over bands).
  const double h = 0.01;
  base.aerosol_turbidity_500nm = std::max(e.turbidity_500nm - h, 0.0);
  const auto d_lo = model_diffuse(base, bands, band_albedo);
  const double t_lo = base.aerosol_turbidity_500nm;
  base.aerosol_turbidity_500nm = e.turbidity_500nm + h;
  const auto d_hi = model_diffuse(base, bands, band_albedo);
  double slope = 0;
  for (std::size_t k = 0; k < measured.size(); ++k)
    slope += std::log(d_hi[k] / d_lo[k]) / (base.aerosol_turbidity_500nm - t_lo);
  slope /= static_cast<double>(measured.size());
  e.sigma =
      std::abs(slope) > 1e-9 ? diffuse_model_relative_uncertainty / std::abs(slope) : kTurbidityMax;
  if (!std::isfinite(e.turbidity_500nm) || !std::isfinite(e.sigma))
    throw Error("turbidity estimate is not finite");
  return e;
}

}  // namespace rv::skyfill
