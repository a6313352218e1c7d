#pragma once
// The seed's Figure 5 test: render the 24 patches as diffuse coatings lit by the measured
// illumination and compare them with the photographed chart.
//   rendered band radiance   L_pk = ρ_pk E_k / π                (Lambertian, NBS Mono. 160)
//   weighted (ours)          ρ_pk = ∫ρ_p E r_k dλ / ∫E r_k dλ   (DESIGN.md, physics conventions)
//   unweighted (the seed's)  ρ_pk = ∫ρ_p r_k dλ / ∫r_k dλ
//   band irradiance          E_k  = ∫E r_k dλ / ∫r_k dλ
// With the weighted form L_pk = ∫ρ_p E r_k/π / ∫r_k exactly: the band radiance of the lit
// patch. Both renders and the photograph go through the same colour model (camera → XYZ,
// from the photographed chart's calibration) and are compared as ΔE*ab relative to the
// illuminant's white; the colour model's own error therefore cancels to first order and what
// remains is the rendering formula, the illumination and the camera's band definition.
#include <array>
#include <vector>

#include "rv/calib/colour_fit.hpp"
#include "rv/spectral/band.hpp"
#include "rv/spectral/spectrum.hpp"

namespace rv::calib {

enum class BandReflectanceFormula { illuminant_weighted, unweighted };

// Rendered band radiance of each patch (the irradiance's unit / sr).
std::vector<std::array<double, 3>> render_patches(
    const std::vector<spectral::Spectrum>& reflectances, const spectral::Spectrum& irradiance,
    const spectral::BandSet& camera, BandReflectanceFormula formula);

struct PatchComparison {
  std::size_t index = 0;
  color::Lab rendered{}, photographed{};
  double de_ab = 0;
};
struct ValidationResult {
  std::vector<PatchComparison> patches;
  ErrorSummary summary;  // ΔE*ab over the compared patches
  std::size_t worst_patch = 0;
};

// Compares patch by patch where `compare[p]` is set (usable photographed patches).
ValidationResult compare_rendered(const std::vector<std::array<double, 3>>& rendered,
                                  const std::vector<std::array<double, 3>>& photographed,
                                  const ColourModel& model, const color::XYZ& white,
                                  const std::vector<bool>& compare);

}  // namespace rv::calib
