#include "rv/spectral/tristimulus.hpp"

#include <vector>

#include "rv/spectral/spectral_library.hpp"

namespace rv::spectral {

ColourMatchingFunctions cie1931_observer() {
  auto cmf = load_spectra("cie1931-xyz");
  return ColourMatchingFunctions{std::move(cmf.at(0)), std::move(cmf.at(1)), std::move(cmf.at(2))};
}

std::array<double, 3> tristimulus_xyz(const Spectrum& reflectance, const Spectrum& illuminant,
                                      const ColourMatchingFunctions& observer) {
  const std::vector<const Spectrum*> all{&reflectance, &illuminant, &observer.x_bar,
                                         &observer.y_bar, &observer.z_bar};
  const WavelengthRange range = common_range(all);
  const std::vector<const Spectrum*> normaliser{&illuminant, &observer.y_bar};
  const double k = 1.0 / integrate_product(normaliser, range.lo_nm, range.hi_nm);
  std::array<double, 3> xyz{};
  const std::array<const Spectrum*, 3> bars{&observer.x_bar, &observer.y_bar, &observer.z_bar};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::vector<const Spectrum*> factors{&reflectance, &illuminant, bars[i]};
    xyz[i] = k * integrate_product(factors, range.lo_nm, range.hi_nm);
  }
  return xyz;
}

std::array<double, 3> white_point_xyz(const Spectrum& illuminant,
                                      const ColourMatchingFunctions& observer, double lo_nm,
                                      double hi_nm) {
  const Spectrum perfect_white("perfect_white", {lo_nm, hi_nm}, {1.0, 1.0}, "1", "built-in");
  return tristimulus_xyz(perfect_white, illuminant, observer);
}

}  // namespace rv::spectral
