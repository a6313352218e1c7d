#include "rv/sim/ground_materials.hpp"

namespace rv::sim {

const std::vector<spectral::Spectrum>& builtin_ground_materials() {
  // Synthetic, plausible (see the header); values are reflectance factors in [0, 1].
  static const std::vector<spectral::Spectrum> materials{
      spectral::Spectrum(
          "dry_soil", {300, 350, 400, 450, 500, 550, 600, 650, 700, 750, 800, 900, 1000, 1100},
          {0.05, 0.07, 0.09, 0.12, 0.15, 0.19, 0.23, 0.26, 0.28, 0.30, 0.31, 0.33, 0.35, 0.36}, "1",
          "built-in (synthetic, plausible)"),
      spectral::Spectrum("grass", {300, 400, 450, 500, 520, 540, 550, 560, 580,  600, 640,
                                   670, 690, 700, 720, 740, 760, 800, 900, 1000, 1100},
                         {0.03,  0.04, 0.045, 0.06, 0.09, 0.12, 0.125, 0.12, 0.10, 0.08, 0.06,
                          0.045, 0.06, 0.10,  0.25, 0.40, 0.46, 0.48,  0.49, 0.47, 0.45},
                         "1", "built-in (synthetic, plausible)"),
      spectral::Spectrum("gravel", {300, 400, 500, 600, 700, 800, 900, 1000, 1100},
                         {0.14, 0.19, 0.23, 0.26, 0.28, 0.29, 0.30, 0.30, 0.30}, "1",
                         "built-in (synthetic, plausible)")};
  return materials;
}

}  // namespace rv::sim
