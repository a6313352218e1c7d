#include "rv/sim/sensor_params.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "rv/core/error.hpp"

namespace rv::sim {
namespace {

std::string number(double value) {
  if (std::isnan(value))
    return "nan";
  if (std::isinf(value))
    return value > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  return buffer;
}

[[noreturn]] void fail(const std::string& field, const std::string& expected, double got) {
  throw Error({.field = field, .expected = expected, .got = number(got)},
              "invalid sensor parameter");
}

// Requires lo < value < hi (open) or lo ≤ value ≤ hi (closed), and a finite value.
void check_range(const std::string& field, double value, double lo, double hi, bool open_lo,
                 bool open_hi) {
  const bool ok = std::isfinite(value) && (open_lo ? value > lo : value >= lo) &&
                  (open_hi ? value < hi : value <= hi);
  if (!ok) {
    fail(field,
         std::string("a finite number in ") + (open_lo ? "(" : "[") + number(lo) + ", " +
             number(hi) + (open_hi ? ")" : "]"),
         value);
  }
}

void check_spectrum(const std::string& field, const spectral::Spectrum& spectrum, double lo,
                    double hi) {
  for (std::size_t i = 0; i < spectrum.size(); ++i) {
    const double value = spectrum.values()[i];
    if (!(value >= lo && value <= hi)) {
      fail(field + " at " + number(spectrum.wavelengths_nm()[i]) + " nm",
           "values in [" + number(lo) + ", " + number(hi) + "]", value);
    }
  }
}

}  // namespace

double white_level_dn(const SensorParams& params) {
  // The raw file's white level is where the camera saturates: the ADC's top, or — when the
  // full well fills first — the full well's level less three read-noise σ, so that every
  // photosite clipped at the full well reads at or above it (raw converters, and our
  // calibrations, treat DN ≥ white as saturated; cameras record such a level, e.g. DNG
  // WhiteLevel below 2^bits − 1).
  const double adc_top = std::ldexp(1.0, params.adc_bits) - 1.0;
  if (!(params.gain_e_per_dn > 0.0) || !std::isfinite(params.full_well_e))
    return adc_top;
  const double full_well_dn =
      std::floor(params.black_level_dn +
                 (params.full_well_e - 3.0 * params.read_noise_e) / params.gain_e_per_dn);
  return std::min(adc_top, full_well_dn);
}

void SensorParams::validate() const {
  if (sensitivities.size() != 3) {
    throw Error({.field = "sensitivities",
                 .expected = "three spectra (r, g, b)",
                 .got = std::to_string(sensitivities.size())},
                "invalid sensor parameter");
  }
  double peak = 0.0;
  for (std::size_t c = 0; c < sensitivities.size(); ++c) {
    const std::string field = "sensitivities[" + std::to_string(c) + "]";
    check_spectrum(field, sensitivities[c], 0.0, HUGE_VAL);
    const auto& values = sensitivities[c].values();
    const double channel_peak = *std::max_element(values.begin(), values.end());
    if (!(channel_peak > 0.0))
      fail(field, "a positive maximum", channel_peak);
    peak = std::max(peak, channel_peak);
  }
  check_range("peak_quantum_efficiency", peak_quantum_efficiency, 0.0, 1.0, true, false);
  check_range("full_well_e", full_well_e, 0.0, 1.0e9, true, false);
  check_range("read_noise_e", read_noise_e, 0.0, 1.0e6, false, false);
  check_range("dark_current_e_per_s", dark_current_e_per_s, 0.0, 1.0e9, false, false);
  check_range("dark_reference_temperature_c", dark_reference_temperature_c, -273.15, 200.0, true,
              false);
  check_range("dark_doubling_temperature_k", dark_doubling_temperature_k, 0.0, 1.0e3, true, false);
  // Above ~0.2 a Gaussian gain factor 1 + σz is negative too often to be a sensor.
  check_range("prnu_sigma", prnu_sigma, 0.0, 0.2, false, false);
  check_range("dsnu_sigma_rel", dsnu_sigma_rel, 0.0, 10.0, false, false);
  if (serial.empty()) {
    throw Error({.field = "serial", .expected = "a non-empty serial", .got = "''"},
                "invalid sensor parameter");
  }
  if (adc_bits < 8 || adc_bits > 16) {
    fail("adc_bits", "an integer in [8, 16] (DN are stored as uint16)", adc_bits);
  }
  const double white = white_level_dn(*this);
  check_range("black_level_dn", black_level_dn, 0.0, white, false, true);
  check_range("gain_e_per_dn", gain_e_per_dn, 0.0, 1.0e9, true, false);
  check_range("pixel_pitch_m", pixel_pitch_m, 0.0, 1.0e-3, true, false);
  // N = 1/(2 NA′) ≥ 0.5 since NA′ = sin θ′ ≤ 1 in air.
  check_range("f_number", f_number, 0.5, 1.0e3, false, false);
  check_spectrum("lens_transmittance", lens_transmittance, 0.0, 1.0);

  check_range("vignetting.exit_pupil_distance_m", vignetting.exit_pupil_distance_m, 0.0, 1.0e3,
              true, false);
  check_range("vignetting.k2", vignetting.k2, -10.0, 10.0, false, false);
  check_range("vignetting.k4", vignetting.k4, -10.0, 10.0, false, false);
  check_range("vignetting.centre_offset_x_px", vignetting.centre_offset_x_px, -1.0e5, 1.0e5, false,
              false);
  check_range("vignetting.centre_offset_y_px", vignetting.centre_offset_y_px, -1.0e5, 1.0e5, false,
              false);
  // The extra fall-off 1 + k2 u + k4 u², u = ρ² in [0, 1], must stay in (0, 1 + |k2| + |k4|]:
  // its minimum lies at u = 0, u = 1 or the vertex u = −k2 / (2 k4).
  {
    const auto poly = [&](double u) { return 1.0 + vignetting.k2 * u + vignetting.k4 * u * u; };
    double minimum = std::min(poly(0.0), poly(1.0));
    if (vignetting.k4 != 0.0) {
      const double vertex = -vignetting.k2 / (2.0 * vignetting.k4);
      if (vertex > 0.0 && vertex < 1.0)
        minimum = std::min(minimum, poly(vertex));
    }
    if (!(minimum > 0.0)) {
      fail("vignetting.k2", "1 + k2 ρ² + k4 ρ⁴ > 0 for ρ in [0, 1] (with k4)", vignetting.k2);
    }
  }

  // |e| ≤ 4 sigma_rel < 1 keeps actual exposures positive.
  check_range("exposure_error.sigma_rel", exposure_error.sigma_rel, 0.0, 0.2, false, false);
  for (std::size_t i = 0; i < exposure_error.table.size(); ++i) {
    const std::string field = "exposure_error.table[" + std::to_string(i) + "]";
    check_range(field + ".nominal_s", exposure_error.table[i].nominal_s, 0.0, 1.0e5, true, false);
    check_range(field + ".error_rel", exposure_error.table[i].error_rel, -1.0, 1.0, true, false);
  }
}

}  // namespace rv::sim
