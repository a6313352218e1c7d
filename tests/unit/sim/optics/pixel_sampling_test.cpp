#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/sim/pixel_sampling.hpp"

using rv::sim::Pixel;
using rv::sim::StratifiedPixelSampler;

TEST_CASE("each stratum of a pixel holds exactly one sample") {
  const StratifiedPixelSampler sampler(4, 7);
  CHECK(sampler.samples_per_pixel() == 16);
  CHECK(sampler.sample_weight() == 1.0 / 16.0);
  std::vector<Pixel> samples(16);
  for (const std::size_t column : {std::size_t{0}, std::size_t{17}, std::size_t{3007}}) {
    sampler.fill(column, 5, samples);
    std::vector<int> per_stratum(16, 0);
    for (const Pixel& p : samples) {
      const double fu = p.u_px - static_cast<double>(column);
      const double fv = p.v_px - 5.0;
      REQUIRE(fu >= 0.0);
      REQUIRE(fu < 1.0);
      REQUIRE(fv >= 0.0);
      REQUIRE(fv < 1.0);
      ++per_stratum[static_cast<std::size_t>(std::floor(fv * 4) * 4 + std::floor(fu * 4))];
    }
    for (const int count : per_stratum)
      CHECK(count == 1);
  }
}

TEST_CASE("samples are deterministic per seed and independent of visiting order") {
  const StratifiedPixelSampler a(3, 42);
  const StratifiedPixelSampler b(3, 42);
  const StratifiedPixelSampler c(3, 43);
  const Pixel late = a.sample(1000, 900, 8);
  for (std::size_t k = 0; k < 9; ++k)
    (void)a.sample(5, 6, k);  // other work in between
  CHECK(b.sample(1000, 900, 8).u_px == late.u_px);
  CHECK(b.sample(1000, 900, 8).v_px == late.v_px);
  CHECK(c.sample(1000, 900, 8).u_px != late.u_px);
  // Neighbouring pixels get different jitter.
  CHECK(a.sample(1001, 900, 8).u_px - 1001.0 != late.u_px - 1000.0);
}

TEST_CASE("the jitter is uniform: its mean and variance match U(0, 1)") {
  // n = 1: the whole pixel is one stratum. 40 000 samples: the mean's standard error is
  // sqrt(1/12/40000) = 0.0014; allow 5 sigma. Variance 1/12 ± 5 · sqrt(1/180/40000).
  const StratifiedPixelSampler sampler(1, 2024);
  double sum = 0.0;
  double sum2 = 0.0;
  constexpr int kCount = 40000;
  for (int i = 0; i < kCount; ++i) {
    const Pixel p =
        sampler.sample(static_cast<std::size_t>(i % 200), static_cast<std::size_t>(i / 200), 0);
    const double f = p.u_px - std::floor(p.u_px);
    sum += f;
    sum2 += f * f;
  }
  const double mean = sum / kCount;
  const double variance = sum2 / kCount - mean * mean;
  CHECK(std::abs(mean - 0.5) < 5 * 0.0014);
  CHECK(std::abs(variance - 1.0 / 12.0) < 5 * std::sqrt(1.0 / 180.0 / kCount));
}

TEST_CASE("samples stay inside far-away pixels and bad sizes are errors") {
  const StratifiedPixelSampler sampler(16, 1);
  for (std::size_t k = 0; k < 256; ++k) {
    const Pixel p = sampler.sample(4000000000ULL, 123456789ULL, k);
    CHECK(p.u_px >= 4000000000.0);
    CHECK(p.u_px < 4000000001.0);
    CHECK(p.v_px >= 123456789.0);
    CHECK(p.v_px < 123456790.0);
  }
  CHECK_THROWS_AS(StratifiedPixelSampler(0, 1), rv::Error);
  CHECK_THROWS_AS(StratifiedPixelSampler(1025, 1), rv::Error);
  std::vector<Pixel> wrong(10);
  CHECK_THROWS_WITH_AS(sampler.fill(0, 0, wrong), doctest::Contains("wrong size"), rv::Error);
}
