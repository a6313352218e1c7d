// Planck radiance (spectral, band, response-weighted) in log form, and the brightness
// temperature of a band. The band integrals are the exact series of planck_integral.cpp.
#include "rv/thermal/planck.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "rv/core/error.hpp"

namespace rv::thermal {
namespace {

constexpr double kNmToM = 1e-9;

void require_temperature(double temperature_k) {
  if (std::isfinite(temperature_k) && temperature_k >= kMinTemperature_K &&
      temperature_k <= kMaxTemperature_K)
    return;
  throw Error(
      ErrorContext{.field = "temperature_k",
                   .expected = fmt::format("{} ... {} K", kMinTemperature_K, kMaxTemperature_K),
                   .got = fmt::format("{}", temperature_k)},
      "temperature out of range");
}

void require_band(const WavelengthBand& band) {
  if (!std::isnan(band.lower_nm) && !std::isnan(band.upper_nm) && band.lower_nm >= 0.0 &&
      band.lower_nm < band.upper_nm && std::isfinite(band.lower_nm))
    return;
  throw Error(ErrorContext{.field = "band",
                           .expected = "0 <= lower < upper <= inf nm",
                           .got = fmt::format("{} ... {} nm", band.lower_nm, band.upper_nm)},
              "bad wavelength band");
}

// x = c2 / (λ T); λ = 0 → ∞ and λ = ∞ → 0.
double reduced_frequency(double wavelength_nm, double temperature_k) {
  if (wavelength_nm == 0.0)
    return kInfinity;
  if (std::isinf(wavelength_nm))
    return 0.0;
  return kSecondRadiationConstant_m_K / (wavelength_nm * kNmToM * temperature_k);
}

// x(λ_short) − x(λ_long) = c2 (λ_long − λ_short) / (λ_short λ_long T), without the
// cancellation of subtracting the two rounded x (narrow bands).
double reduced_width(double short_nm, double long_nm, double temperature_k) {
  if (short_nm == 0.0)
    return kInfinity;
  if (std::isinf(long_nm))
    return reduced_frequency(short_nm, temperature_k);
  return kSecondRadiationConstant_m_K * ((long_nm - short_nm) * kNmToM) /
         ((short_nm * kNmToM) * (long_nm * kNmToM) * temperature_k);
}

// ln(2 k⁴ / (h³ c²)), the factor of T⁴ ∫x³/(e^x−1)dx, W m⁻² sr⁻¹ K⁻⁴; and
// ln(2 k³ / (h² c)), the factor of T³ ∫x²/(e^x−1)dx in ∫λB dλ, W m⁻¹ sr⁻¹ K⁻³.
double log_band_prefactor() {
  return std::log(2.0) + 4.0 * std::log(kBoltzmann_J_K) - 3.0 * std::log(kPlanck_J_s) -
         2.0 * std::log(kSpeedOfLight_m_s);
}
double log_first_moment_prefactor() {
  return std::log(2.0) + 3.0 * std::log(kBoltzmann_J_K) - 2.0 * std::log(kPlanck_J_s) -
         std::log(kSpeedOfLight_m_s);
}

// ln(e^p − e^q) for p > q, and ln(e^p + e^q).
double log_difference(double p, double q) {
  return p + std::log(-std::expm1(q - p));
}
double log_sum(double p, double q) {
  if (std::isinf(p) && p < 0.0)
    return q;
  if (std::isinf(q) && q < 0.0)
    return p;
  if (p < q)
    std::swap(p, q);
  return p + std::log1p(std::exp(q - p));
}

// ln(x g(x)) = ln(x⁴ / (e^x − 1)), the boundary term of d ln L / d ln T; −∞ at x = 0, ∞.
double log_boundary_term(double x) {
  if (x == 0.0 || std::isinf(x))
    return -kInfinity;
  const double log_expm1 = x > 1.0 ? x + std::log1p(-std::exp(-x)) : std::log(std::expm1(x));
  return 4.0 * std::log(x) - log_expm1;
}

double finite_or_throw(double value, const char* what) {
  if (std::isfinite(value))
    return value;
  throw Error(
      ErrorContext{.field = what, .expected = "a finite value", .got = fmt::format("{}", value)},
      "Planck radiance is not representable");
}

}  // namespace

double log_planck_spectral_radiance(double wavelength_nm, double temperature_k) {
  require_temperature(temperature_k);
  if (!std::isfinite(wavelength_nm) || wavelength_nm <= 0.0)
    throw Error(ErrorContext{.field = "wavelength_nm",
                             .expected = "a positive finite wavelength",
                             .got = fmt::format("{}", wavelength_nm)},
                "bad wavelength");
  const double lambda_m = wavelength_nm * kNmToM;
  const double x = reduced_frequency(wavelength_nm, temperature_k);
  const double log_expm1 = x > 1.0 ? x + std::log1p(-std::exp(-x)) : std::log(std::expm1(x));
  // B_λ = 2hc² λ⁻⁵ / (e^x − 1) per metre of wavelength; × 1e-9 per nm.
  return std::log(2.0 * kPlanck_J_s * kSpeedOfLight_m_s * kSpeedOfLight_m_s) -
         5.0 * std::log(lambda_m) - log_expm1 + std::log(kNmToM);
}

double planck_spectral_radiance_w_m2_sr_nm(double wavelength_nm, double temperature_k) {
  return std::exp(log_planck_spectral_radiance(wavelength_nm, temperature_k));
}

double log_band_radiance(const WavelengthBand& band, double temperature_k) {
  require_temperature(temperature_k);
  require_band(band);
  // x decreases with λ: the upper wavelength gives the lower limit of the x integral.
  const double x_low = reduced_frequency(band.upper_nm, temperature_k);
  const double x_high = reduced_frequency(band.lower_nm, temperature_k);
  const double width = reduced_width(band.lower_nm, band.upper_nm, temperature_k);
  return finite_or_throw(log_band_prefactor() + 4.0 * std::log(temperature_k) +
                             log_planck_integral(x_low, x_high, width, 3),
                         "band_radiance");
}

double band_radiance_w_m2_sr(const WavelengthBand& band, double temperature_k) {
  return std::exp(log_band_radiance(band, temperature_k));
}

double log_response_weighted_radiance(const spectral::Spectrum& response, double temperature_k) {
  require_temperature(temperature_k);
  const auto& wl = response.wavelengths_nm();
  const auto& r = response.values();
  double total = -kInfinity;
  for (std::size_t i = 0; i + 1 < wl.size(); ++i) {
    if (r[i] < 0.0 || r[i + 1] < 0.0)
      throw Error(ErrorContext{.file = response.source(),
                               .field = response.name(),
                               .expected = "a non-negative response",
                               .got = fmt::format("{} at {} nm", std::min(r[i], r[i + 1]),
                                                  r[i] < 0.0 ? wl[i] : wl[i + 1])},
                  "negative spectral response");
    if (r[i] == 0.0 && r[i + 1] == 0.0)
      continue;
    const double lo_m = wl[i] * kNmToM, hi_m = wl[i + 1] * kNmToM;
    const double x_low = reduced_frequency(wl[i + 1], temperature_k);
    const double x_high = reduced_frequency(wl[i], temperature_k);
    // M0 = ∫B dλ, M1 = ∫λB dλ over the interval (W m⁻² sr⁻¹ and W m⁻¹ sr⁻¹).
    const double width = reduced_width(wl[i], wl[i + 1], temperature_k);
    const double log_m0 = log_band_prefactor() + 4.0 * std::log(temperature_k) +
                          log_planck_integral(x_low, x_high, width, 3);
    const double log_m1 = log_first_moment_prefactor() + 3.0 * std::log(temperature_k) +
                          log_planck_integral(x_low, x_high, width, 2);
    // r = [r_i (λ_{i+1} − λ) + r_{i+1} (λ − λ_i)] / Δλ, both weights ≥ 0 on the interval:
    // ∫ r B dλ = [r_i (λ_{i+1} M0 − M1) + r_{i+1} (M1 − λ_i M0)] / Δλ.
    const double log_dl = std::log(hi_m - lo_m);
    if (r[i] > 0.0)
      total =
          log_sum(total, std::log(r[i]) + log_difference(std::log(hi_m) + log_m0, log_m1) - log_dl);
    if (r[i + 1] > 0.0)
      total = log_sum(
          total, std::log(r[i + 1]) + log_difference(log_m1, std::log(lo_m) + log_m0) - log_dl);
  }
  return finite_or_throw(total, "response_weighted_radiance");
}

double response_weighted_radiance_w_m2_sr(const spectral::Spectrum& response,
                                          double temperature_k) {
  return std::exp(log_response_weighted_radiance(response, temperature_k));
}

double brightness_temperature_k(const WavelengthBand& band, double radiance_w_m2_sr) {
  if (!std::isfinite(radiance_w_m2_sr) || radiance_w_m2_sr <= 0.0)
    throw Error(ErrorContext{.field = "radiance_w_m2_sr",
                             .expected = "a positive finite band radiance",
                             .got = fmt::format("{}", radiance_w_m2_sr)},
                "no brightness temperature");
  return brightness_temperature_from_log_k(band, std::log(radiance_w_m2_sr));
}

double brightness_temperature_from_log_k(const WavelengthBand& band, double log_radiance) {
  require_band(band);
  if (!std::isfinite(log_radiance))
    throw Error(ErrorContext{.field = "log_radiance",
                             .expected = "a finite number",
                             .got = fmt::format("{}", log_radiance)},
                "no brightness temperature");
  // f(u) = ln L(e^u) − ln R is increasing in u = ln T; keep a bracket [lo, hi] with
  // f(lo) < 0 < f(hi) and take Newton steps inside it, bisecting when a step leaves it.
  double lo = std::log(kMinTemperature_K), hi = std::log(kMaxTemperature_K);
  const auto f = [&](double u) { return log_band_radiance(band, std::exp(u)) - log_radiance; };
  const double f_lo = f(lo), f_hi = f(hi);
  if (f_lo > 0.0 || f_hi < 0.0)
    throw Error(ErrorContext{.field = "radiance_w_m2_sr",
                             .expected = fmt::format("ln L between {} and {} (T in {} ... {} K)",
                                                     f_lo + log_radiance, f_hi + log_radiance,
                                                     kMinTemperature_K, kMaxTemperature_K),
                             .got = fmt::format("ln L = {}", log_radiance)},
                "band radiance outside the temperature range");
  // Start where the Wien limit of the band centre would put it: ln T ≈ ln 300.
  double u = std::log(300.0);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double temperature_k = std::exp(u);
    const double log_l = log_band_radiance(band, temperature_k);
    const double value = log_l - log_radiance;
    if (value == 0.0)
      return temperature_k;
    if (value < 0.0)
      lo = u;
    else
      hi = u;
    // d ln L / d ln T = 4 + (x_low g(x_low) − x_high g(x_high)) / I, g = x³/(e^x−1), with
    // I = L / (prefactor T⁴) (Leibniz rule on the limits x = c2/(λT), dx/d ln T = −x).
    const double log_i = log_l - log_band_prefactor() - 4.0 * u;
    const double x_low = reduced_frequency(band.upper_nm, temperature_k);
    const double x_high = reduced_frequency(band.lower_nm, temperature_k);
    const double slope = 4.0 + std::exp(log_boundary_term(x_low) - log_i) -
                         std::exp(log_boundary_term(x_high) - log_i);
    double next = u - value / slope;
    if (!(next > lo && next < hi) || !std::isfinite(next))
      next = 0.5 * (lo + hi);
    if (std::abs(next - u) <= 1e-15 * std::max(1.0, std::abs(u)) || hi - lo <= 1e-15)
      return std::exp(next);
    u = next;
  }
  throw Error(ErrorContext{.field = "radiance_w_m2_sr",
                           .expected = "convergence",
                           .got = fmt::format("ln L = {}", log_radiance)},
              "brightness temperature did not converge in 200 iterations");
}

}  // namespace rv::thermal
