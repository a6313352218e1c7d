#include "rv/sim/ground_texture.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rv/core/error.hpp"
#include "rv/core/splitmix64.hpp"

namespace rv::sim {
namespace {

constexpr double kClampM = 1e9;

using rv::splitmix64;  // rv/core/splitmix64.hpp

// One SplitMix64 round of the octave key and the lattice point, the point folded in with two
// large odd multipliers (Weyl-sequence style) so that neighbouring points decorrelate.
double lattice_value(std::uint64_t key, std::int64_t i, std::int64_t j) {
  const std::uint64_t point = static_cast<std::uint64_t>(i) * 0xD1B54A32D192ED03ULL +
                              static_cast<std::uint64_t>(j) * 0xABC98388FB8FAC03ULL;
  return rv::unit_interval(splitmix64(key ^ point));  // [0, 1)
}

double fade(double t) {
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

double smoothstep(double lo, double hi, double x) {
  const double t = std::clamp((x - lo) / (hi - lo), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

GroundTexture::GroundTexture(std::uint64_t seed, double scale_m) {
  for (std::uint64_t field = 0; field < kFields; ++field) {
    for (std::uint64_t octave = 0; octave < kOctaves; ++octave) {
      keys_[field][octave] = splitmix64(seed ^ splitmix64(field * 16 + octave));
    }
  }
  if (!std::isfinite(scale_m) || scale_m <= 0.0) {
    throw Error({.field = "ground_texture_scale_m",
                 .expected = "a finite length > 0 m",
                 .got = std::to_string(scale_m)},
                "bad ground texture");
  }
  inverse_scale_per_m_ = 1.0 / scale_m;
}

std::array<double, 2> GroundTexture::fractal_noise_pair(double x_m, double y_m) const noexcept {
  // Both fields share the lattice cells and fades; only the hash keys differ.
  const double x0 = std::clamp(x_m, -kClampM, kClampM) * inverse_scale_per_m_;
  const double y0 = std::clamp(y_m, -kClampM, kClampM) * inverse_scale_per_m_;
  std::array<double, 2> sum{0.0, 0.0};
  double amplitude = 1.0;
  double total = 0.0;
  double frequency = 1.0;
  for (std::size_t octave = 0; octave < kOctaves; ++octave) {
    const double x = x0 * frequency;
    const double y = y0 * frequency;
    const double fx = std::floor(x);
    const double fy = std::floor(y);
    const auto i = static_cast<std::int64_t>(fx);
    const auto j = static_cast<std::int64_t>(fy);
    const double u = fade(x - fx);
    const double v = fade(y - fy);
    for (std::size_t field = 0; field < kFields; ++field) {
      const std::uint64_t key = keys_[field][octave];
      const double v00 = lattice_value(key, i, j);
      const double v10 = lattice_value(key, i + 1, j);
      const double v01 = lattice_value(key, i, j + 1);
      const double v11 = lattice_value(key, i + 1, j + 1);
      const double bottom = v00 + u * (v10 - v00);
      const double top = v01 + u * (v11 - v01);
      sum[field] += amplitude * (bottom + v * (top - bottom));
    }
    total += amplitude;
    amplitude *= 0.5;
    frequency *= 2.0;
  }
  return {sum[0] / total, sum[1] / total};
}

double GroundTexture::fractal_noise(std::uint64_t field, double x_m, double y_m) const noexcept {
  return fractal_noise_pair(x_m, y_m)[field == 0 ? 0 : 1];
}

std::array<double, kGroundMaterialCount> GroundTexture::material_weights(
    double x_m, double y_m) const noexcept {
  const auto noise = fractal_noise_pair(x_m, y_m);
  const double grass = smoothstep(0.40, 0.60, noise[0]);
  const double gravel = smoothstep(0.58, 0.68, noise[1]);
  return {(1.0 - gravel) * (1.0 - grass), (1.0 - gravel) * grass, gravel};
}

}  // namespace rv::sim
