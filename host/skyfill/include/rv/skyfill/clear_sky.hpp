#pragma once
// The clear-sky model behind the sun fill: SPECTRL2 (rv_atmosphere, Bird & Riordan 1986)
// driven by the met data, with every input's source recorded, and the aerosol turbidity
// estimated from the measured sky where the met data do not give it.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/atmosphere/spectrl2.hpp"
#include "rv/spectral/band.hpp"
#include "rv/spectral/spectrum.hpp"

namespace rv::skyfill {

// What the met station (and a sun photometer or radiometers, where present) logged.
// Empty fields fall back as documented in docs/reference/sky-fill.md.
struct MetInputs {
  std::optional<double> pressure_hpa{};   // station pressure; else standard atmosphere
  std::optional<double> temperature_c{};  // with humidity: precipitable water
  std::optional<double> relative_humidity_pct{};
  std::optional<double> precipitable_water_cm{};    // overrides temperature + humidity
  std::optional<double> ozone_atm_cm{};             // else 0.3 atm-cm (assumed, reported)
  std::optional<double> aerosol_turbidity_500nm{};  // τ_a(500 nm); else estimated from the sky
  double angstrom_alpha = 1.14;                     // SPECTRL2's rural aerosol
  // The ground's broadband albedo for SPECTRL2's ground–sky reflection (eq. 3-7); empty:
  // measured from the sphere's own ground (fill_sky), else 0.2 (assumed, reported).
  std::optional<double> ground_albedo{};
  std::optional<double> pyranometer_ghi_w_m2{};    // broadband global horizontal, for closure
  std::optional<double> pyrheliometer_dni_w_m2{};  // broadband direct normal: scales the beam
};

// ISO 2533 standard atmosphere pressure at a height (troposphere):
// p = 1013.25 (1 − 2.25577e-5 h)^5.25588 hPa, h in m, valid −500 … 11,000 m.
double standard_pressure_hpa(double elevation_m);

// SPECTRL2 inputs from the met data; `sources` gets, per input, its value and where it came
// from ("met", "gueymard94 from temperature and humidity", "standard atmosphere", "assumed").
// The turbidity is taken from `turbidity_500nm` (the caller resolves met vs estimated).
atmosphere::Spectrl2Input spectrl2_input(const MetInputs& met, double apparent_zenith_deg,
                                         int day_of_year, double site_elevation_m,
                                         double turbidity_500nm, nlohmann::json& sources);

// Band averages ∫ E r_k / ∫ r_k of one spectrum over the bands.
std::vector<double> band_averages(const spectral::Spectrum& spectrum,
                                  const std::vector<spectral::Band>& bands);

struct TurbidityEstimate {
  double turbidity_500nm = 0;
  double sigma = 0;             // from the assumed diffuse-model uncertainty (see the doc)
  double rms_log_residual = 0;  // between model and measured band diffuse irradiance
  bool at_bound = false;        // the best value is a search bound: the sky does not fit
  std::vector<double> measured_diffuse{};  // per band, W m⁻² nm⁻¹
  std::vector<double> model_diffuse{};     // at the estimate
  int evaluations = 0;
};

// τ_a(500) in [0, 1.5] minimising Σ_k ln²(D_model,k(τ) / D_measured,k): the model's diffuse
// horizontal band irradiance (SPECTRL2 eq. 3-1) matched to the measured sky's
// (∫ L sin e dΩ over the sky without the direct beam). A grid of 61 values, then golden
// section. σ_τ = u_D / |d ln D / dτ| with u_D = diffuse_model_relative_uncertainty.
// rv::Error when the sun is at or below the horizon or a measured value is not positive.
// `band_albedo` (empty, or one per band): each band's model diffuse is evaluated with its own
// ground albedo (the sphere's measured ground), else with base.ground_albedo.
TurbidityEstimate estimate_turbidity_from_diffuse(atmosphere::Spectrl2Input base,
                                                  const std::vector<spectral::Band>& bands,
                                                  const std::vector<double>& measured_diffuse,
                                                  double diffuse_model_relative_uncertainty,
                                                  const std::vector<double>& band_albedo = {});

// Assumed when neither the met data nor the sphere give the ground albedo.
inline constexpr double kAssumedGroundAlbedo = 0.2;

}  // namespace rv::skyfill
