#include "rv/composite/compositor.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rv/core/error.hpp"

namespace rv::composite {

CompositeImage composite_layers(const CompositeLayers& L) {
  if (L.background == nullptr)
    throw Error("composite: no background");
  const image::RadianceImage& bg = *L.background;
  const std::size_t w = bg.width(), h = bg.height(), bands = bg.band_count();
  const bool air = !L.air.transmittance.empty();
  if (air && (L.air.transmittance.size() != bands || L.air.path_radiance.size() != bands))
    throw Error("composite: the atmosphere's bands are not the photograph's");
  for (std::size_t b = 0; air && b < bands; ++b)
    if (!std::isfinite(L.air.transmittance[b]) || !std::isfinite(L.air.path_radiance[b]) ||
        !(L.air.transmittance[b] > 0))
      throw Error({.field = "atmosphere band " + bg.bands()[b].name,
                   .expected = "finite τ > 0 and path radiance"},
                  "composite: bad atmosphere");
  if (L.vehicle != nullptr) {
    if (L.vehicle->band_count() < bands || !L.vehicle->has_extra_plane("coverage") ||
        L.vehicle_x0 + L.vehicle->width() > w || L.vehicle_y0 + L.vehicle->height() > h)
      throw Error(
          "composite: the vehicle's window does not fit the photograph or lacks its bands and "
          "coverage");
    for (std::size_t b = 0; b < bands; ++b)
      if (L.vehicle->bands()[b].name != bg.bands()[b].name)
        throw Error({.field = "band " + bg.bands()[b].name, .got = L.vehicle->bands()[b].name},
                    "composite: the render's bands are not the photograph's");
  }
  if (L.shadow != nullptr &&
      (L.shadow->ratio.size() != bands || L.shadow->x0 + L.shadow->width > w ||
       L.shadow->y0 + L.shadow->height > h))
    throw Error("composite: the shadow field does not fit the photograph");
  if (!L.empirical_ratio.empty() && L.empirical_ratio.size() != bands)
    throw Error("composite: the empirical shadow ratio's bands are not the photograph's");
  if (L.vegetation != nullptr && L.vegetation->size() != w * h)
    throw Error("composite: the vegetation mask is not the photograph's size");

  CompositeImage out{bg, std::vector<float>(w * h, 1.0f)};
  std::vector<float> coverage(w * h, 0.0f);
  std::vector<std::vector<float>> ratio_planes(bands, std::vector<float>(w * h, 1.0f));
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const std::size_t p = y * w + x;
      double alpha = 0;
      std::size_t vp = 0;
      const bool in_vehicle = L.vehicle != nullptr && x >= L.vehicle_x0 && y >= L.vehicle_y0 &&
                              x < L.vehicle_x0 + L.vehicle->width() &&
                              y < L.vehicle_y0 + L.vehicle->height();
      if (in_vehicle) {
        vp = (y - L.vehicle_y0) * L.vehicle->width() + (x - L.vehicle_x0);
        alpha = std::clamp(double(L.vehicle->extra_plane("coverage")[vp]), 0.0, 1.0);
      }
      const bool in_shadow = L.shadow != nullptr && x >= L.shadow->x0 && y >= L.shadow->y0 &&
                             x < L.shadow->x0 + L.shadow->width &&
                             y < L.shadow->y0 + L.shadow->height;
      const std::size_t sp =
          in_shadow ? (y - L.shadow->y0) * L.shadow->width + (x - L.shadow->x0) : 0;
      const double m =
          L.vegetation != nullptr ? std::clamp(double((*L.vegetation)[p]), 0.0, 1.0) : 0.0;
      coverage[p] = static_cast<float>(alpha * (1 - m));
      for (std::size_t b = 0; b < bands; ++b) {
        double r = 1;
        if (in_shadow) {
          r = L.shadow->ratio[b][sp];
          if (!L.empirical_ratio.empty())
            r = 1 - (1 - double(L.shadow->sun_visible[sp])) * (1 - L.empirical_ratio[b]);
        }
        ratio_planes[b][p] = static_cast<float>(r);
        const double tau = air ? L.air.transmittance[b] : 1.0,
                     path = air ? L.air.path_radiance[b] : 0.0;
        const double B = bg.plane(b)[p];
        const double shadowed = r * (B - path) + path;
        double c = (1 - alpha) * shadowed;
        if (in_vehicle)
          c += tau * double(L.vehicle->plane(b)[vp]) + alpha * path;
        const double o = m * B + (1 - m) * c;
        if (!std::isfinite(o))
          throw Error("composite: a non-finite pixel at (" + std::to_string(x) + ", " +
                      std::to_string(y) + ")");
        out.image.plane(b)[p] = static_cast<float>(o);
        if (b == 0)
          out.background_weight[p] = static_cast<float>(m + (1 - m) * (1 - alpha) * r);
      }
    }
  out.image.set_extra_plane("coverage", std::move(coverage));
  for (std::size_t b = 0; b < bands; ++b)
    out.image.set_extra_plane("shadow_ratio." + bg.bands()[b].name, std::move(ratio_planes[b]));
  return out;
}

}  // namespace rv::composite
