#pragma once
// The homogeneous-path model of the atmosphere between the observer and an object
// (Koschmieder 1924, "Theorie der horizontalen Sichtweite", Beitr. Phys. freien Atmos. 12;
// Middleton 1952, "Vision through the Atmosphere", §4): along a path of length s with
// extinction β and horizon radiance L_h (both per band),
//   L(s) = L₀ e^{−βs} + L_h (1 − e^{−βs}),                                   (M4.1)
// L₀ being the object's radiance at zero range. It is kept per band in the form the
// aerial-perspective fit measures — the transmittance τ_ref and path radiance P_ref over a
// reference path s_ref, with their covariance — because that form stays defined when
// τ_ref → 1 (no measurable extinction), where L_h = P_ref / (1 − τ_ref) does not. With
// r = s / s_ref and q = ln τ_ref,
//   e^{−βs} = e^{rq},   L_h (1 − e^{−βs}) = P_ref · expm1(rq) / expm1(q),     (M4.1')
// which is (M4.1) with β = −q / s_ref and L_h = P_ref / (1 − τ_ref), and tends to P_ref · r
// as q → 0.
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace rv::composite {

inline constexpr double kKoschmiederContrast = 3.912;  // −ln 0.02, the 2 % contrast threshold

struct BandPathModel {
  std::string band;
  // The parameters, over the reference path.
  double reference_path_m = 0.0;  // s_ref > 0
  double transmittance = 1.0;     // τ_ref > 0
  double path_radiance = 0.0;     // P_ref, W m⁻² sr⁻¹ nm⁻¹
  double variance_transmittance = 0.0;
  double variance_path_radiance = 0.0;
  double covariance = 0.0;  // cov(τ_ref, P_ref)
  // Derived (make_band_path_model fills them in): β = −ln τ_ref / s_ref and
  // σ_β = σ_τ / (τ_ref s_ref) to first order.
  double extinction_per_m = 0.0;
  double sigma_extinction_per_m = 0.0;
  // L_h = P_ref / (1 − τ_ref) with first-order propagation, only when the extinction is
  // resolved: 1 − τ_ref > 2 σ_τ. Otherwise τ ≥ 1 within its error, β is consistent with 0,
  // L_h is undetermined (both left 0) and apply() still works through (M4.1').
  bool extinction_resolved = false;
  double horizon_radiance = 0.0;
  double sigma_horizon_radiance = 0.0;
};

// Checks the parameters (finite, s_ref > 0, τ_ref > 0, variances ≥ 0, |ρ| ≤ 1; rv::Error
// naming the band) and derives β, L_h and their uncertainties.
BandPathModel make_band_path_model(std::string band, double reference_path_m, double transmittance,
                                   double path_radiance, double variance_transmittance,
                                   double variance_path_radiance, double covariance);

struct ApparentRadiance {
  double radiance = 0.0;  // W m⁻² sr⁻¹ nm⁻¹
  double sigma = 0.0;     // standard uncertainty, model and L₀ together
};

class PathModel {
 public:
  PathModel() = default;
  // `source` says where the model came from ("aerial-perspective fit", "Koschmieder").
  // rv::Error when a band is named twice or a band model is invalid.
  PathModel(std::string source, std::vector<BandPathModel> bands);

  const std::string& source() const noexcept { return source_; }
  const std::vector<BandPathModel>& bands() const noexcept { return bands_; }
  // rv::Error naming the band and the available ones when it is not modelled.
  const BandPathModel& band(std::string_view name) const;

  // The apparent radiance at range_m of an object whose radiance at zero range is
  // radiance_zero_range ± sigma_zero_range, by (M4.1'); the uncertainty propagates σ_L₀ and
  // the parameters' covariance to first order. rv::Error for a non-finite input or a
  // negative range or sigma.
  ApparentRadiance apply(double radiance_zero_range, std::string_view band, double range_m,
                         double sigma_zero_range = 0.0) const;
  // Transmittance e^{−βs} of the band over range_m.
  double transmittance(std::string_view band, double range_m) const;
  // τ(s) and P(s) over range_m with their covariance, J Σ Jᵀ from the parameters' (issue 21:
  // the composite's error budget carries them to the contrast).
  struct AtRange {
    double transmittance = 1, path_radiance = 0;
    double variance_transmittance = 0, variance_path_radiance = 0, covariance = 0;
  };
  AtRange at_range(std::string_view band, double range_m) const;

  nlohmann::json to_json() const;

 private:
  std::string source_;
  std::vector<BandPathModel> bands_;
};

struct KoschmiederBand {
  std::string band;
  double horizon_radiance = 0.0;  // L_h, W m⁻² sr⁻¹ nm⁻¹ (e.g. the sky map at the horizon)
  double sigma_horizon_radiance = 0.0;  // its standard uncertainty
};

// The Koschmieder form from a meteorological visibility V (2 % contrast threshold):
// β = 3.912 / V for every band (the visual-range form, spectrally flat), L_h per band from
// the caller. The reference path is V itself (τ_ref = e^{−3.912}), and σ_V propagates into
// τ_ref and P_ref = L_h (1 − τ_ref). rv::Error for V not finite and > 0, σ_V < 0, no band
// or a non-finite or negative horizon radiance.
PathModel koschmieder_path_model(double visibility_m, double sigma_visibility_m,
                                 const std::vector<KoschmiederBand>& bands);

}  // namespace rv::composite
