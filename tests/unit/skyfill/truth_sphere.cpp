#include "truth_sphere.hpp"

#include <cmath>
#include <numbers>

#include "rv/spectral/band_average.hpp"
#include "rv/spectral/spectral_library.hpp"
#include "rv/sphere/sphere_map.hpp"

namespace rv::skyfill::test {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

Vec3 sun_vector(const TruthScene& s) {
  const double e = s.sun_elevation_deg * kDeg, a = s.sun_azimuth_deg * kDeg;
  return {std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e)};
}
}  // namespace

sim::WorldConfig truth_world_config(const TruthScene& scene) {
  sim::WorldConfig c;
  c.sun_direction_enu = sun_vector(scene);
  c.earth_sun_distance_au = scene.earth_sun_distance_au;
  c.cie_sky_type = 12;  // CIE standard clear sky, low turbidity
  c.sky_scale = scene.sky_scale;
  c.uniform_ground_reflectance = spectral::Spectrum("grey", {300.0, 1200.0}, {0.2, 0.2});
  return c;
}

std::vector<double> Truth::sun_region_flux(const std::vector<std::size_t>& pixels) const {
  const sphere::LatLongGrid grid(map.width(), map.height());
  std::vector<double> out(map.band_count(), 0.0);
  for (const std::size_t p : pixels)
    for (std::size_t b = 0; b < map.band_count(); ++b)
      out[b] += static_cast<double>(map.plane(b)[p]) * grid.solid_angle_sr(p / map.width());
  return out;
}

Truth make_truth(const TruthScene& scene) {
  Truth t{sim::World(truth_world_config(scene)), spectral::load_band_set("nikon-d70"), {}, {}, {}};
  const sim::World& world = t.world;
  const sphere::LatLongGrid grid = sphere::LatLongGrid::with_height(scene.height);
  std::vector<image::BandInfo> infos;
  for (const auto& b : t.bands.bands)
    infos.push_back({b.name, std::string(image::kSpectralRadianceUnit), b.centre_nm()});
  t.map = sphere::make_sphere_map(grid, infos);
  const std::size_t nc = world.component_count(), nb = t.bands.bands.size();
  std::vector<double> component_band(nc * nb);
  for (std::size_t i = 0; i < nc; ++i)
    for (std::size_t b = 0; b < nb; ++b)
      component_band[i * nb + b] =
          spectral::band_average(world.component_spectra()[i], t.bands.bands[b]).value;
  for (std::size_t b = 0; b < nb; ++b) {
    t.ghi.push_back(
        spectral::band_average(world.global_horizontal_irradiance(), t.bands.bands[b]).value);
    t.direct_normal.push_back(
        spectral::band_average(world.direct_normal_irradiance(), t.bands.bands[b]).value);
  }
  const Vec3 sun = normalized(world.sun_direction_enu());
  const double da = 2 * std::numbers::pi / static_cast<double>(grid.width());
  std::vector<float> weights(nc);
  for (std::size_t y = 0; y < grid.height(); ++y) {
    const double st = std::sin(grid.elevation_top_rad(y)),
                 sb = std::sin(grid.elevation_bottom_rad(y));
    for (std::size_t x = 0; x < grid.width(); ++x) {
      const auto c = grid.direction(x, y);
      const double chi =
          std::atan2(norm(cross({c[0], c[1], c[2]}, sun)), dot({c[0], c[1], c[2]}, sun));
      const int s = chi < 2.5 * kDeg ? 64 : 3;
      std::vector<double> sum(nb, 0.0);
      for (int j = 0; j < s; ++j) {
        const double sin_e = sb + (j + 0.5) / s * (st - sb);
        const double cos_e = std::sqrt(std::max(0.0, 1 - sin_e * sin_e));
        for (int i = 0; i < s; ++i) {
          const double a = (static_cast<double>(x) + (i + 0.5) / s) * da;
          world.weights({0, 0, 0}, {cos_e * std::sin(a), cos_e * std::cos(a), sin_e}, weights);
          for (std::size_t k = 0; k < nc; ++k) {
            if (weights[k] == 0.0F)
              continue;
            for (std::size_t b = 0; b < nb; ++b)
              sum[b] += static_cast<double>(weights[k]) * component_band[k * nb + b];
          }
        }
      }
      const std::size_t p = t.map.index(x, y);
      for (std::size_t b = 0; b < nb; ++b)
        t.map.plane(b)[p] = static_cast<float>(sum[b] / (s * s));
      sphere::set_pixel(t.map, p, sphere::Provenance::measured);
    }
  }
  return t;
}

std::vector<std::size_t> saturate_around_sun(image::RadianceImage& map, const Truth& truth,
                                             double radius_deg, float clip) {
  const sphere::LatLongGrid grid(map.width(), map.height());
  const Vec3 sun = normalized(truth.world.sun_direction_enu());
  std::vector<std::size_t> out;
  for (std::size_t p = 0; p < grid.pixel_count(); ++p) {
    const auto c = grid.direction(p % map.width(), p / map.width());
    const double chi =
        std::atan2(norm(cross({c[0], c[1], c[2]}, sun)), dot({c[0], c[1], c[2]}, sun));
    if (chi >= radius_deg * kDeg)
      continue;
    for (std::size_t b = 0; b < map.band_count(); ++b)
      map.plane(b)[p] = clip;
    map.saturated_mask()[p] = 1;
    sphere::set_pixel(map, p, sphere::Provenance::invalid);
    out.push_back(p);
  }
  return out;
}

std::vector<std::size_t> blank_cap(image::RadianceImage& map, double elevation_deg) {
  const sphere::LatLongGrid grid(map.width(), map.height());
  std::vector<std::size_t> out;
  for (std::size_t p = 0; p < grid.pixel_count(); ++p) {
    const double e = grid.elevation_rad(p / map.width()) / kDeg;
    if (elevation_deg > 0 ? e <= elevation_deg : e >= elevation_deg)
      continue;
    for (std::size_t b = 0; b < map.band_count(); ++b)
      map.plane(b)[p] = 0.0F;
    sphere::set_pixel(map, p, sphere::Provenance::invalid);
    out.push_back(p);
  }
  return out;
}

}  // namespace rv::skyfill::test
