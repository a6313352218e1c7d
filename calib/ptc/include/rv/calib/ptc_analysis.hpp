#pragma once
// The EMVA 1288 photon-transfer analysis of one channel (Release 3.1, 2016; the equations and
// fit ranges are in docs/reference/photon-transfer.md):
//   saturation point  the step where the temporal variance σ²_y peaks (§6.6)
//   K       slope of σ²_y − σ²_y.dark against μ_y − μ_y.dark through the origin, from the
//           first step to 70 % of the saturation signal μ_y.sat − μ_y.dark (§6.6, eq. of §2.2)
//   σ_y.dark  temporal dark noise, DN: the intercept at t = 0 of σ²_y.dark against exposure
//           time when three or more dark exposure times exist, else the dark pair at the
//           shortest time; below 0.24 DN² it is replaced by 0.24 DN² (quantisation-limited)
//   σ_d     = √(σ²_y.dark − 1/12 DN²) / K, electrons (quantisation noise 1/12 DN², §2.2)
//   R       slope of μ_y − μ_y.dark against μ_p through the origin, same range (§6.7)
//   η       = R / K (quantum efficiency)
//   μ_e.sat = η μ_p.sat with photon counts, else (μ_y.sat − μ_y.dark) / K (§2.4)
//   LE      linearity error from 5 % to 95 % of the saturation signal: a line fitted to
//           μ_y − μ_y.dark against μ_p (or the exposure time at constant irradiance)
//           minimising the relative deviations, LE_min/max = min/max 100 (y − fit) / fit (§6.8)
//   DSNU, PRNU  from the spatial variance of averaged frames (§8.2–8.3)
// A parameter that the data cannot identify is absent (std::nullopt) with the reason, never
// a number.
#include <optional>
#include <string>
#include <vector>

#include "rv/calib/linear_fit.hpp"
#include "rv/calib/ptc_series.hpp"

namespace rv::calib {

struct PtcEstimate {
  std::optional<double> value{};
  // Standard uncertainty (1σ); absent when it is not estimated (a value read off one step,
  // such as the saturation signal, or a dark pair without its pixel count), never 0.
  std::optional<double> sigma{};
  std::string note{};  // why `value` is absent, or how it was obtained
};

struct PtcOptions {
  double gain_fit_max_fraction = 0.70;   // of μ_y.sat − μ_y.dark (§6.6)
  double linearity_min_fraction = 0.05;  // (§6.8)
  double linearity_max_fraction = 0.95;
  double quantisation_floor_dn2 = 0.24;  // σ²_y.dark floor (§6.6)
  std::size_t min_fit_points = 3;        // fewer: the fit's parameters are unidentifiable
  // Without photon counts, whether the exposure time measures the irradiation (a series at
  // one source level, EMVA 1288 §6.3 "variation of exposure time"). If not, the steps are
  // ordered by their mean signal and the linearity error is unidentifiable.
  bool exposure_time_is_irradiation = true;
  // rv::Error naming the first bad field.
  void validate() const;
};

struct ChannelPtcResult {
  std::string channel{};
  std::vector<PtcPoint> points{};  // sorted by irradiation
  // "photons_per_pixel", "exposure_s" (constant irradiance assumed) or "" (none: all points
  // share one exposure time and no photon counts were given).
  std::string irradiation_measure{};
  std::optional<std::size_t> saturation_index{};
  std::string saturation_note{};
  std::vector<std::size_t> gain_fit_points{};       // indices into points
  std::vector<std::size_t> linearity_fit_points{};  // indices into points

  PtcEstimate system_gain_dn_per_e{};
  PtcEstimate temporal_dark_noise_dn{};       // σ_y.dark
  PtcEstimate temporal_dark_noise_e{};        // σ_d
  PtcEstimate saturation_signal_dn{};         // μ_y.sat − μ_y.dark
  PtcEstimate saturation_capacity_e{};        // μ_e.sat
  PtcEstimate saturation_capacity_photons{};  // μ_p.sat
  PtcEstimate responsivity_dn_per_photon{};   // R
  PtcEstimate quantum_efficiency{};           // η, fraction (not %)
  PtcEstimate linearity_error_min_pct{};
  PtcEstimate linearity_error_max_pct{};
  PtcEstimate dsnu_e{};
  PtcEstimate prnu_pct{};

  std::optional<LinearFitResult> gain_fit{}, dark_fit{}, responsivity_fit{}, linearity_fit{};
  std::vector<std::optional<double>> linearity_deviation_pct{};  // per point, in the range
  std::vector<std::string> warnings{};
};

// rv::Error if a point holds a non-finite, negative or out-of-range value (beyond a 32-bit
// sensor's DN range, so that every square in the fits stays finite), or the options are
// invalid; an empty series gives a result with every parameter unidentifiable. Data that
// cannot identify K (too few steps, signals that do not vary, every step saturated) leave it
// absent with the reason, as does a quantum efficiency above 1.
ChannelPtcResult analyse_ptc_channel(const PtcChannelSeries& series,
                                     const PtcOptions& options = {});

// DSNU_1288 = s_y.dark / K (e) and PRNU_1288 = √(s²_y − s²_y.dark) / (μ_y − μ_y.dark) (%),
// with s²_y = s²_y.measured − σ²_y.stack / L for the bright and the dark stack (§8.2–8.3).
// A spatial variance not above its temporal part leaves the parameter absent with the reason.
void add_nonuniformity(ChannelPtcResult& result, const SpatialChannelStats& bright,
                       const SpatialChannelStats& dark);

}  // namespace rv::calib
