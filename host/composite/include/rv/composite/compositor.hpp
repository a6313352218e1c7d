#pragma once
// The composite itself (issue 11), on the eye grid: per band and pixel
//   terrain   B' = r (B − P) + P                       the shadow scales the terrain's own
//                                                       radiance, not the air in front of it
//   vehicle   C  = (1 − α) B' + τ V + α P              V the render premultiplied by its
//                                                       coverage α, seen through the air
//   foliage   O  = m B + (1 − m) C                     m the vegetation mask (1: in front)
// with τ and P the transmittance and path radiance of the air between the observer and the
// vehicle (the shadow lies within a few metres of it, so the same P serves the terrain).
// Alongside, the background's weight in each pixel, w = m + (1 − m)(1 − α) r, which the
// noise model needs: the photograph's own noise survives scaled by w.
#include <cstddef>
#include <optional>
#include <vector>

#include "rv/composite/terrain_shadow.hpp"
#include "rv/image/radiance_image.hpp"

namespace rv::composite {

struct AirToVehicle {
  std::vector<double> transmittance{};  // per band; empty: no atmosphere (τ = 1, P = 0)
  std::vector<double> path_radiance{};
};

struct CompositeLayers {
  const image::RadianceImage* background = nullptr;  // eye grid, the bands composited
  // The render of a window of the eye grid, bands named as the background's, premultiplied,
  // with its "coverage" plane; null: the terrain only (e.g. its shadow).
  const image::RadianceImage* vehicle = nullptr;
  std::size_t vehicle_x0 = 0, vehicle_y0 = 0;
  // The shadow ratio over its own window (same band order), or null.
  const ShadowField* shadow = nullptr;
  // Empirical depth: r = 1 − (1 − v_sun)(1 − ratio) per band with v_sun the field's
  // sun-visible fraction (the physical shape, the measured depth). Empty: physical r.
  std::vector<double> empirical_ratio{};
  AirToVehicle air{};
  const std::vector<float>* vegetation = nullptr;  // eye grid, 0 … 1, or null
};

struct CompositeImage {
  image::RadianceImage image;  // the composite; extra planes "coverage", "shadow_ratio.<band>"
  std::vector<float> background_weight;  // w per pixel (band 0's r; the bands differ by < 1 %)
};

// rv::Error when sizes or bands disagree or an input is not finite.
CompositeImage composite_layers(const CompositeLayers& layers);

}  // namespace rv::composite
