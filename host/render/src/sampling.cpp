#include "rv/render/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rv/core/splitmix64.hpp"

namespace rv::render {
namespace {
constexpr std::uint64_t kGolden = kSplitMix64Gamma;  // rv/core/splitmix64.hpp

constexpr std::uint64_t mix(std::uint64_t z) noexcept {
  return splitmix64_finalizer(z);
}
}  // namespace

RandomStream::RandomStream(std::uint64_t pixel, std::uint64_t sample, std::uint64_t stream) noexcept
    : state_(mix(mix(mix(pixel + kGolden) ^ (sample * 0xD1B54A32D192ED03ull)) ^ (stream + 1))) {}

double RandomStream::uniform() noexcept {
  state_ += kGolden;
  return unit_interval(mix(state_));  // [0, 1)
}

namespace {
std::uint32_t reverse_bits(std::uint32_t x) noexcept {
  x = (x << 16) | (x >> 16);
  x = ((x & 0x00ff00ffu) << 8) | ((x & 0xff00ff00u) >> 8);
  x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
  x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
  return ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
}
// Laine & Karras (2011) hash, as Burley (2020) listing 2: a nested uniform scramble of the
// bit-reversed value.
std::uint32_t laine_karras(std::uint32_t x, std::uint32_t seed) noexcept {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}
std::uint32_t owen_scramble(std::uint32_t x, std::uint32_t seed) noexcept {
  return reverse_bits(laine_karras(reverse_bits(x), seed));
}
// Sobol's second dimension: generator matrix the Pascal triangle mod 2, its columns
// v_0 = 2^31, v_{k+1} = v_k ^ (v_k >> 1); y = XOR of the columns of the index's set bits,
// looked up a byte at a time.
struct SobolSecondTable {
  std::uint32_t byte[4][256];
  constexpr SobolSecondTable() : byte{} {
    std::uint32_t column[32] = {};
    column[0] = 1u << 31;
    for (int k = 1; k < 32; ++k)
      column[k] = column[k - 1] ^ (column[k - 1] >> 1);
    for (int b = 0; b < 4; ++b)
      for (int v = 0; v < 256; ++v) {
        std::uint32_t y = 0;
        for (int bit = 0; bit < 8; ++bit)
          if (v & (1 << bit))
            y ^= column[8 * b + bit];
        byte[b][v] = y;
      }
  }
};
constexpr SobolSecondTable kSobolSecond{};

std::uint32_t sobol_second(std::uint32_t i) noexcept {
  return kSobolSecond.byte[0][i & 0xffu] ^ kSobolSecond.byte[1][(i >> 8) & 0xffu] ^
         kSobolSecond.byte[2][(i >> 16) & 0xffu] ^ kSobolSecond.byte[3][i >> 24];
}
}  // namespace

Point2 stratified_point(std::uint32_t index, std::uint64_t seed) noexcept {
  const std::uint64_t h = mix(seed + kGolden);
  const auto s0 = static_cast<std::uint32_t>(h), s1 = static_cast<std::uint32_t>(h >> 32);
  const auto s2 = static_cast<std::uint32_t>(mix(h ^ 0xA5A5A5A5A5A5A5A5ull));
  const std::uint32_t i = owen_scramble(index, s0);  // shuffles within aligned blocks
  return {static_cast<double>(owen_scramble(reverse_bits(i), s1)) * 0x1.0p-32,
          static_cast<double>(owen_scramble(sobol_second(i), s2)) * 0x1.0p-32};
}

Frame Frame::around(const Vec3& n) noexcept {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double b = n.x * n.y * a;
  return {{1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x}, {b, sign + n.y * n.y * a, -n.y}, n};
}

double one_minus_cos(double angle_rad) noexcept {
  const double s = std::sin(0.5 * angle_rad);
  return 2.0 * s * s;
}

Vec3 sample_uniform_cone(const Vec3& axis, double one_minus_cos_max, double u1,
                         double u2) noexcept {
  // cos θ uniform in [cos θmax, 1], i.e. 1 − cos θ uniform in [0, 1 − cos θmax].
  const double one_minus = u1 * one_minus_cos_max;
  const double cos_theta = 1.0 - one_minus;
  const double sin_theta = std::sqrt(std::max(0.0, one_minus * (2.0 - one_minus)));
  const double phi = 2.0 * std::numbers::pi * u2;
  const Frame frame = Frame::around(axis);
  return frame.to_world({sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta});
}

}  // namespace rv::render
