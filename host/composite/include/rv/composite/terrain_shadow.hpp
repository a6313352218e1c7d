#pragma once
// The vehicle's shadow on the terrain (issue 11), physically: the ground's irradiance with the
// vehicle in place over the irradiance without it, per band,
//   r(x) = 1 − [∫ L(ω) cosθ (1 − V(x, ω)) dω + E_sun cosθs (1 − v_sun(x))] / (E_sky + E_sun cosθs),
// from the bundle's field (the map with the disk taken out, and the analytic sun disk — the
// same light the vehicle is rendered with). The terrain is Lambertian, so its radiance, and
// the photograph's terrain, scale by r. The blocked sky is estimated with the same fixed set
// of directions, importance-sampled from the map, at every ground point (so the ratio field
// is smooth; its error is that of one estimate, reported), the sun through a fixed set of
// points on its disk (the penumbra); E_sky is exact (ExactIrradiance).
//
// Empirically (the seed): the ratio of a user-marked shadowed patch of terrain to a lit one,
// the path radiance taken off both first when the atmosphere is known.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/core/vec3.hpp"
#include "rv/geometry/ray_scene.hpp"
#include "rv/render/environment_light.hpp"
#include "rv/render/pinhole_camera.hpp"

namespace rv::composite {

class TerrainShadow {
 public:
  // `sky` and `occluder` must outlive this object; `sun` in the sky's bands.
  TerrainShadow(const geometry::RayScene& occluder, const render::EnvironmentLight& sky,
                const std::optional<render::SunDisk>& sun, std::size_t sky_samples,
                std::size_t sun_samples);
  std::size_t band_count() const noexcept { return unshadowed_.size(); }
  // Irradiance on the open terrain per band (W m⁻² nm⁻¹): sky (exact) + sun.
  const std::vector<double>& unshadowed_irradiance() const noexcept { return unshadowed_; }
  const std::vector<double>& sun_irradiance() const noexcept { return sun_; }
  // r per band at a terrain point (upward normal), and the visible fraction of the sun disk.
  void ratio(const Vec3& point_m, std::span<double> out, double& sun_visible) const;
  // The ratio's standard error per band for a fully sky-blocked point: the estimate's own
  // spread (√(Σ w²) / E), a bound on what the fixed sample set can be off by.
  std::vector<double> sky_estimate_sigma() const;

 private:
  const geometry::RayScene* occluder_;
  struct Direction {
    Vec3 d{};
    std::vector<double> weight{};  // per band: L cosθ / (pdf K) — the sample's share of E_sky
  };
  std::vector<Direction> sky_;
  std::vector<Vec3> sun_points_;
  std::vector<double> unshadowed_, sun_;
};

// The ratio over a window of a camera's image, each pixel's the mean over `rows_per_pixel`
// rays spread evenly down the pixel: far off, one pixel's footprint on the terrain runs
// metres in range (R² / (h f)), more than a shadow's width, so its centre alone would alias
// the shadow away or into a stripe. Each ray meets the terrain plane z = terrain_z_m (rays
// above the horizon count 1). Planes per band, row-major over the window, plus the
// sun-visible fraction. Threads over rows.
struct ShadowField {
  std::size_t x0 = 0, y0 = 0, width = 0, height = 0;
  std::vector<std::vector<float>> ratio{};  // per band
  std::vector<float> sun_visible{};
  // The darkest ratio per band over the window and the mean over the points that see none of
  // the sun (the umbra), for the report.
  std::vector<double> minimum{}, umbra_mean{};
  std::size_t umbra_points = 0;
};
ShadowField shadow_field(const TerrainShadow& shadow, const render::PinholeCamera& camera,
                         double terrain_z_m, std::size_t x0, std::size_t y0, std::size_t width,
                         std::size_t height, unsigned threads, std::size_t rows_per_pixel = 1);

}  // namespace rv::composite
