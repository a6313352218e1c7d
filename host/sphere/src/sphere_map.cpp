#include "rv/sphere/sphere_map.hpp"

#include <cmath>
#include <numbers>

#include "rv/core/error.hpp"

namespace rv::sphere {

std::string_view provenance_name(Provenance p) noexcept {
  switch (p) {
    case Provenance::invalid:
      return "invalid";
    case Provenance::measured:
      return "measured";
    case Provenance::sun_model:
      return "sun_model";
    case Provenance::filled:
      return "filled";
  }
  return "invalid";
}

image::RadianceImage make_sphere_map(const LatLongGrid& grid, std::vector<image::BandInfo> bands) {
  image::RadianceImage map(grid.width(), grid.height(), std::move(bands));
  map.set_extra_plane(std::string(kProvenancePlane));
  for (const auto& b : map.bands())
    map.set_extra_plane(std::string(kUncertaintyPrefix) + b.name);
  map.invalid_mask().assign(grid.pixel_count(), 1);
  map.metadata()["sphere"] = {
      {"schema", kSphereSchema},
      {"layout", "latitude-longitude"},
      {"frame", "ENU: x east, y north, z up"},
      {"azimuth", "column: from true north, clockwise seen from above"},
      {"elevation", "row: +90 deg (zenith) at the top to -90 deg (nadir) at the bottom"},
      {"width", grid.width()},
      {"height", grid.height()}};
  return map;
}

LatLongGrid check_sphere_map(const image::RadianceImage& map, std::string_view name) {
  const std::string file(name);
  map.check_layout();
  if (map.width() != 2 * map.height())
    throw Error({.file = file,
                 .field = "width x height",
                 .expected = "width = 2 x height",
                 .got = std::to_string(map.width()) + " x " + std::to_string(map.height())},
                "not a latitude-longitude sphere map");
  const LatLongGrid grid(map.width(), map.height());
  const auto& meta = map.metadata();
  if (!meta.contains("sphere") || !meta["sphere"].is_object() ||
      meta["sphere"].value("schema", "") != kSphereSchema)
    throw Error({.file = file,
                 .field = "renderview.metadata.sphere.schema",
                 .expected = std::string(kSphereSchema)},
                "not a sphere map");
  if (!map.has_extra_plane(kProvenancePlane))
    throw Error(
        {.file = file, .field = std::string(kProvenancePlane), .expected = "a provenance plane"},
        "not a sphere map");
  const auto& prov = map.extra_plane(kProvenancePlane);
  for (const auto& b : map.bands())
    if (!map.has_extra_plane(std::string(kUncertaintyPrefix) + b.name))
      throw Error({.file = file,
                   .field = std::string(kUncertaintyPrefix) + b.name,
                   .expected = "an uncertainty plane per band"},
                  "sphere map without uncertainties");
  for (std::size_t i = 0; i < prov.size(); ++i) {
    const float p = prov[i];
    const auto where = [&] {
      return "(" + std::to_string(i % map.width()) + ", " + std::to_string(i / map.width()) + ")";
    };
    if (!(p == 0.0F || p == 1.0F || p == 2.0F || p == 3.0F))
      throw Error({.file = file,
                   .field = std::string(kProvenancePlane),
                   .expected = "0, 1, 2 or 3",
                   .got = std::to_string(p)},
                  "bad provenance code at " + where());
    const bool invalid = p == 0.0F;
    if (invalid != (map.invalid_mask()[i] != 0))
      throw Error({.file = file,
                   .field = "mask.invalid",
                   .expected = "set exactly where provenance is invalid (0)"},
                  "mask and provenance disagree at " + where());
    if (invalid)
      continue;
    for (std::size_t b = 0; b < map.band_count(); ++b) {
      const float v = map.plane(b)[i];
      const float u = map.extra_plane(std::string(kUncertaintyPrefix) + map.bands()[b].name)[i];
      if (!std::isfinite(v) || !std::isfinite(u) || u < 0.0F)
        throw Error({.file = file,
                     .field = map.bands()[b].name,
                     .expected = "finite radiance, finite uncertainty >= 0"},
                    "bad value at " + where());
    }
  }
  return grid;
}

Provenance provenance_at(const image::RadianceImage& map, std::size_t pixel) {
  return static_cast<Provenance>(
      static_cast<std::uint8_t>(map.extra_plane(kProvenancePlane).at(pixel)));
}

void set_pixel(image::RadianceImage& map, std::size_t pixel, Provenance p) {
  map.extra_plane(kProvenancePlane).at(pixel) = static_cast<float>(static_cast<std::uint8_t>(p));
  map.invalid_mask().at(pixel) = p == Provenance::invalid ? 1 : 0;
}

SphereStatistics sphere_statistics(const image::RadianceImage& map) {
  const LatLongGrid grid = check_sphere_map(map, "sphere map");
  SphereStatistics s;
  s.horizontal_irradiance.assign(map.band_count(), 0.0);
  s.horizontal_irradiance_sigma.assign(map.band_count(), 0.0);
  std::vector<const std::vector<float>*> sigma;
  for (const auto& b : map.bands())
    sigma.push_back(&map.extra_plane(std::string(kUncertaintyPrefix) + b.name));
  std::vector<double> variance(map.band_count(), 0.0);
  for (std::size_t y = 0; y < grid.height(); ++y) {
    const double omega = grid.solid_angle_sr(y),
                 projected = grid.horizontal_projected_solid_angle_sr(y);
    for (std::size_t x = 0; x < grid.width(); ++x) {
      const std::size_t i = map.index(x, y);
      const Provenance p = provenance_at(map, i);
      s.solid_angle_sr[static_cast<std::size_t>(p)] += omega;
      if (projected == 0.0)
        continue;
      if (p == Provenance::invalid) {
        s.upper_invalid_projected_sr += projected;
        continue;
      }
      for (std::size_t b = 0; b < map.band_count(); ++b) {
        s.horizontal_irradiance[b] += static_cast<double>(map.plane(b)[i]) * projected;
        variance[b] += std::pow(static_cast<double>((*sigma[b])[i]) * projected, 2);
      }
    }
  }
  for (std::size_t b = 0; b < map.band_count(); ++b)
    s.horizontal_irradiance_sigma[b] = std::sqrt(variance[b]);
  return s;
}

}  // namespace rv::sphere
