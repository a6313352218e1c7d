#include "rv/sim/pixel_sampling.hpp"

#include <cmath>
#include <string>

#include "rv/core/error.hpp"
#include "rv/core/splitmix64.hpp"

namespace rv::sim {
namespace {

using rv::splitmix64;  // rv/core/splitmix64.hpp
using rv::unit_interval;

}  // namespace

StratifiedPixelSampler::StratifiedPixelSampler(std::size_t samples_per_axis, std::uint64_t seed)
    : n_(samples_per_axis), seed_(splitmix64(seed)) {
  if (samples_per_axis < 1 || samples_per_axis > 1024) {
    throw Error(ErrorContext{.field = "samples_per_axis",
                             .expected = "1 to 1024",
                             .got = std::to_string(samples_per_axis)},
                "invalid supersampling");
  }
}

Pixel StratifiedPixelSampler::sample(std::size_t column, std::size_t row,
                                     std::size_t index) const noexcept {
  const std::size_t k = index < n_ * n_ ? index : index % (n_ * n_);
  const std::size_t stratum_v = k / n_;
  const std::size_t stratum_u = k - stratum_v * n_;
  const std::uint64_t key =
      splitmix64(splitmix64(splitmix64(seed_ ^ static_cast<std::uint64_t>(column)) ^
                            static_cast<std::uint64_t>(row)) ^
                 static_cast<std::uint64_t>(k));
  const std::uint64_t bits_u = splitmix64(key);
  const std::uint64_t bits_v = splitmix64(bits_u);
  const double n = static_cast<double>(n_);
  const double su = static_cast<double>(stratum_u) + unit_interval(bits_u);
  const double sv = static_cast<double>(stratum_v) + unit_interval(bits_v);
  // (stratum + ξ)/n < 1 for ξ < 1 in exact arithmetic, but the rounded sum column + that
  // fraction can reach the next pixel's edge: keep it strictly inside the pixel.
  const double column_px = static_cast<double>(column);
  const double row_px = static_cast<double>(row);
  double u = column_px + su / n;
  double v = row_px + sv / n;
  if (u >= column_px + 1.0)
    u = std::nextafter(column_px + 1.0, column_px);
  if (v >= row_px + 1.0)
    v = std::nextafter(row_px + 1.0, row_px);
  return {u, v};
}

void StratifiedPixelSampler::fill(std::size_t column, std::size_t row, std::span<Pixel> out) const {
  if (out.size() != n_ * n_) {
    throw Error(ErrorContext{.field = "out",
                             .expected = std::to_string(n_ * n_) + " samples",
                             .got = std::to_string(out.size())},
                "supersampling buffer has the wrong size");
  }
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k] = sample(column, row, k);
}

}  // namespace rv::sim
