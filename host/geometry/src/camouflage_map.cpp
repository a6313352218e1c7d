// The built-in three-colour camouflage pattern (make_camouflage_map in rv/geometry/tank_model.hpp).
//
// Two smooth random fields f and g on the torus (so the map tiles without seams), each a sum
// of Gaussian blobs of random centre, width and sign, are thresholded at their own quantiles:
// index 2 where g is in its top 30 %, otherwise 1 where f is above its median, otherwise 0.
// That gives about 35 % / 35 % / 30 % of colours 0 / 1 / 2 in rounded blobs whose size is set
// by the blob widths (6-16 % of the tile, i.e. 0.8-2 m on the tank's 12.8 m tile), which is
// the scale of a woodland pattern on a vehicle.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/geometry/tank_model.hpp"

namespace rv::geometry {
namespace {

// Uniform in [0, 1) from the engine's bits (std::uniform_real_distribution is not
// reproducible across standard libraries; the mt19937_64 sequence is fixed by the standard).
double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

std::vector<double> blob_field(std::size_t size, std::mt19937_64& rng) {
  constexpr int kBlobs = 14;
  const auto n = static_cast<double>(size);
  std::vector<double> field(size * size, 0.0);
  for (int k = 0; k < kBlobs; ++k) {
    const double cx = uniform(rng) * n, cy = uniform(rng) * n;
    const double sigma = (0.06 + 0.10 * uniform(rng)) * n;
    const double weight = uniform(rng) < 0.5 ? -1.0 : 1.0;
    // 1-D factors per row and column (the Gaussian separates), with the periodic distance.
    std::vector<double> gx(size), gy(size);
    for (std::size_t i = 0; i < size; ++i) {
      const double c = static_cast<double>(i) + 0.5;
      double dx = std::abs(c - cx), dy = std::abs(c - cy);
      dx = std::min(dx, n - dx);
      dy = std::min(dy, n - dy);
      gx[i] = std::exp(-0.5 * dx * dx / (sigma * sigma));
      gy[i] = std::exp(-0.5 * dy * dy / (sigma * sigma));
    }
    for (std::size_t r = 0; r < size; ++r)
      for (std::size_t c = 0; c < size; ++c)
        field[r * size + c] += weight * gy[r] * gx[c];
  }
  return field;
}

double quantile(std::vector<double> values, double q) {
  const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace

CoatingMap make_camouflage_map(std::size_t size_px, std::uint64_t seed) {
  if (size_px < 4 || size_px > 8192)
    throw rv::Error(
        rv::ErrorContext{
            .field = "size_px", .expected = "4 .. 8192", .got = std::to_string(size_px)},
        "camouflage map size out of range");
  std::mt19937_64 rng(seed);
  const std::vector<double> f = blob_field(size_px, rng);
  const std::vector<double> g = blob_field(size_px, rng);
  const double f_median = quantile(f, 0.5);
  const double g_top = quantile(g, 0.7);
  std::vector<std::uint8_t> texels(size_px * size_px);
  for (std::size_t i = 0; i < texels.size(); ++i)
    texels[i] = g[i] > g_top ? 2 : (f[i] > f_median ? 1 : 0);
  return CoatingMap(size_px, size_px, std::move(texels));
}

}  // namespace rv::geometry
