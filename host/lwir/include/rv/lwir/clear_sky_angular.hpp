#pragma once
// The clear sky's LWIR radiance against zenith angle θ, for filling the zenith a tripod
// imager cannot reach: an isothermal grey atmosphere seen along the slant path of a
// plane-parallel layer, L(θ) = L₀ (1 − (1 − ε_z)^{1/cos θ}) — Beer–Lambert with the
// optical depth growing as 1/cos θ (the form of Berdahl & Fromberg 1982, "The thermal
// radiance of clear skies", Solar Energy 29(4), with their exponent b = 1). L₀ is the band
// radiance of a blackbody at the effective air temperature, ε_z the zenith emissivity.
// Fitted by Gauss–Newton in (L₀, ε_z) with ε_z kept in (0, 1).
#include <optional>
#include <vector>

namespace rv::lwir {

struct ClearSkySample {
  double zenith_rad = 0;  // < π/2
  double radiance = 0;
  double weight = 1;  // solid angle, or 1
};

struct ClearSkyFit {
  double l0 = 0, l0_sigma = 0;
  double zenith_emissivity = 0, zenith_emissivity_sigma = 0;
  double rms_residual = 0;  // weighted, band unit
  std::size_t samples = 0;
  double radiance_at(double zenith_rad) const noexcept;
};

// rv::Error when fewer than 8 samples, all at one zenith angle (within 2°), or the fit
// does not converge to 0 < ε_z < 1 and L₀ > 0 (a sky that gets brighter towards the zenith is
// not a clear sky).
ClearSkyFit fit_clear_sky(const std::vector<ClearSkySample>& samples);

}  // namespace rv::lwir
