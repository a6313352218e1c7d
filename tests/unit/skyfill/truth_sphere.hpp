#pragma once
// Truth sphere maps for the sky-fill tests, from the virtual rig's world (rv_sim_world: CIE
// sky, Neckel limb darkening, ASTM G173 sun, its own transmittance — none of them the fill's
// models). Band radiance per direction L_k = Σ_i w_i(d) ∫Φ_i r_k / ∫r_k, averaged over
// equal-solid-angle sub-pixels (64 × 64 where the sun's disk may fall, 3 × 3 elsewhere).
#include <cstddef>
#include <vector>

#include "rv/image/radiance_image.hpp"
#include "rv/sim/world.hpp"
#include "rv/spectral/band.hpp"

namespace rv::skyfill::test {

struct TruthScene {
  double sun_elevation_deg = 45;
  double sun_azimuth_deg = 180;
  double earth_sun_distance_au = 1.0;
  std::size_t height = 256;
  sim::SkyScale sky_scale = sim::SkyScale::ies_daylight;
};

struct Truth {
  sim::World world;
  spectral::BandSet bands;
  image::RadianceImage map;           // every pixel measured, uncertainty 0
  std::vector<double> ghi;            // per band, from the world's analytic irradiance
  std::vector<double> direct_normal;  // per band
  std::vector<double> sun_region_flux(const std::vector<std::size_t>& pixels) const;
};

sim::WorldConfig truth_world_config(const TruthScene& scene);
Truth make_truth(const TruthScene& scene);

// Marks pixels whose centre is within `radius_deg` of the sun (both sides of the horizon) as
// saturated (mask.saturated = 1, provenance invalid, value clipped to `clip`), as the lead's
// unwarp delivers them. Returns the pixels marked.
std::vector<std::size_t> saturate_around_sun(image::RadianceImage& map, const Truth& truth,
                                             double radius_deg, float clip);
// Marks pixels above `elevation_deg` (a zenith cap) or below it (a nadir cap, negative
// elevation) invalid; returns them.
std::vector<std::size_t> blank_cap(image::RadianceImage& map, double elevation_deg);

}  // namespace rv::skyfill::test
