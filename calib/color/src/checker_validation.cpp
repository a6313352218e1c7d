#include "rv/calib/checker_validation.hpp"

#include <numbers>

#include "rv/color/delta_e.hpp"
#include "rv/core/error.hpp"
#include "rv/spectral/band_average.hpp"

namespace rv::calib {

std::vector<std::array<double, 3>> render_patches(
    const std::vector<spectral::Spectrum>& reflectances, const spectral::Spectrum& irradiance,
    const spectral::BandSet& camera, BandReflectanceFormula formula) {
  if (camera.bands.size() != 3)
    throw Error({.field = "camera", .expected = "three bands"}, "cannot render the chart");
  std::array<double, 3> e_k{};
  for (std::size_t k = 0; k < 3; ++k)
    e_k[k] = spectral::band_average(irradiance, camera.bands[k]).value;
  const spectral::BandAverageOptions weighted{.illuminant = &irradiance};
  const spectral::BandAverageOptions plain{};
  std::vector<std::array<double, 3>> out;
  for (const auto& rho : reflectances) {
    std::array<double, 3> l{};
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& o = formula == BandReflectanceFormula::illuminant_weighted ? weighted : plain;
      l[k] = spectral::band_average(rho, camera.bands[k], o).value * e_k[k] / std::numbers::pi;
    }
    out.push_back(l);
  }
  return out;
}

ValidationResult compare_rendered(const std::vector<std::array<double, 3>>& rendered,
                                  const std::vector<std::array<double, 3>>& photographed,
                                  const ColourModel& model, const color::XYZ& white,
                                  const std::vector<bool>& compare) {
  if (rendered.size() != photographed.size() || compare.size() != rendered.size()) {
    throw Error({.field = "patches", .expected = "as many rendered as photographed patches"},
                "cannot compare the charts");
  }
  ValidationResult out;
  std::vector<double> de;
  double worst = -1;
  for (std::size_t p = 0; p < rendered.size(); ++p) {
    if (!compare[p])
      continue;
    PatchComparison c{.index = p};
    c.rendered = color::xyz_to_lab(model.apply(rendered[p]), white);
    c.photographed = color::xyz_to_lab(model.apply(photographed[p]), white);
    c.de_ab = color::delta_e_cie76(c.rendered, c.photographed);
    if (c.de_ab > worst) {
      worst = c.de_ab;
      out.worst_patch = p;
    }
    de.push_back(c.de_ab);
    out.patches.push_back(c);
  }
  out.summary = summarise(de);
  return out;
}

}  // namespace rv::calib
