#include "rv/calib/checker_prediction.hpp"

#include "rv/core/error.hpp"
#include "rv/spectral/band_average.hpp"
#include "rv/spectral/tristimulus.hpp"

namespace rv::calib {

color::Lab lab_of(const color::XYZ& xyz, const color::XYZ& white) {
  return color::xyz_to_lab(xyz, white);
}

CheckerReference predict_checker(const std::vector<spectral::Spectrum>& reflectances,
                                 const spectral::Spectrum& illuminant,
                                 const spectral::BandSet& camera) {
  if (reflectances.size() != 24 || camera.bands.size() != 3) {
    throw Error({.field = "reflectances / camera",
                 .expected = "24 patch reflectances and three camera bands",
                 .got = std::to_string(reflectances.size()) + " and " +
                        std::to_string(camera.bands.size())},
                "cannot predict the ColorChecker");
  }
  const auto observer = spectral::cie1931_observer();
  CheckerReference ref;
  // One white for every patch: the common range of all reflectances, E and the observer,
  // so every Lab uses the same normalisation (tristimulus.hpp).
  std::vector<const spectral::Spectrum*> all{&illuminant, &observer.y_bar};
  for (const auto& r : reflectances)
    all.push_back(&r);
  const auto range = spectral::common_range(all);
  const auto w = spectral::white_point_xyz(illuminant, observer, range.lo_nm, range.hi_nm);
  ref.white = {w[0], w[1], w[2]};
  const spectral::BandAverageOptions weighting{.illuminant = &illuminant};
  for (std::size_t k = 0; k < 3; ++k) {
    ref.band_illuminant[k] = spectral::band_average(illuminant, camera.bands[k]).value;
  }
  for (const auto& rho : reflectances) {
    ref.names.push_back(rho.name());
    std::array<double, 3> c{};
    for (std::size_t k = 0; k < 3; ++k) {
      c[k] = spectral::band_average(rho, camera.bands[k], weighting).value;
    }
    ref.camera.push_back(c);
    const auto xyz = spectral::tristimulus_xyz(rho, illuminant, observer);
    ref.xyz.push_back({xyz[0], xyz[1], xyz[2]});
    ref.lab.push_back(lab_of(ref.xyz.back(), ref.white));
  }
  return ref;
}

}  // namespace rv::calib
