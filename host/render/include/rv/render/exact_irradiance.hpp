#pragma once
// The irradiance of a facet from the whole map, exactly: E(n) = Σ_p L_p Π_p(n) over every
// map pixel, Π_p the exact projected solid angle (projected_solid_angle.hpp). Fast enough to
// evaluate for thousands of normals: the map is cut into blocks of k × k pixels; a block the
// facet's horizon does not cross contributes n · M_b with its precomputed moment
// M_b = Σ_{p in b} L_p ∫∫_p d cos e de da (Π is linear in n there), and only the blocks the
// horizon crosses are summed pixel by pixel (the pixels it cuts with an 8-point rule in
// elevation: E to ~3e-7 relative on a 64-row map, the error falling as the cube of the pixel
// size, ~1e-10 on a bundle's 1024 rows; tests/unit/render/control_variate_test.cpp). Used as the
// control variate of Lambertian coatings (direct_lighting.hpp) and by the tests as an independent
// irradiance.
#include <cstddef>
#include <span>
#include <vector>

#include "rv/core/vec3.hpp"
#include "rv/render/environment_light.hpp"
#include "rv/render/projected_solid_angle.hpp"

namespace rv::render {

class ExactIrradiance {
 public:
  // The map must outlive this object.
  explicit ExactIrradiance(const EnvironmentLight& field);
  std::size_t band_count() const noexcept { return bands_; }
  // E(n) per band, W m⁻² (per nm for band-averaged spectral radiance), n unit.
  void irradiance(const Vec3& n, std::span<double> out) const;

 private:
  const EnvironmentLight* field_;
  std::size_t bands_ = 0, block_ = 1;
  ProjectedSolidAngles fine_, blocks_;
  std::vector<Vec3> moments_;  // per block and band: moments_[block * bands + band]
};

}  // namespace rv::render
