// The reference quadrature's weights: the exact projected solid angle of map pixels.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "rv/render/projected_solid_angle.hpp"

namespace {
using rv::Vec3;
constexpr double kPi = std::numbers::pi;

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  const Vec3 v{g(rng), g(rng), g(rng)};
  return rv::normalized(v);
}

// Independent check: midpoint rule on a fine grid equal in (azimuth, sin e), i.e. equal in
// solid angle, of max(0, n·d).
double brute_force(const rv::sphere::LatLongGrid& grid, std::size_t x, std::size_t y, const Vec3& n,
                   int k) {
  const double a0 = 2 * kPi * double(x) / double(grid.width()),
               a1 = 2 * kPi * double(x + 1) / double(grid.width());
  const double s0 = std::sin(grid.elevation_bottom_rad(y)),
               s1 = std::sin(grid.elevation_top_rad(y));
  const double cell = (a1 - a0) * (s1 - s0) / double(k) / double(k);
  double sum = 0;
  for (int i = 0; i < k; ++i) {
    const double s = s0 + (s1 - s0) * (i + 0.5) / k;
    const double c = std::sqrt(1 - s * s);
    for (int j = 0; j < k; ++j) {
      const double a = a0 + (a1 - a0) * (j + 0.5) / k;
      sum += std::max(0.0, n.x * c * std::sin(a) + n.y * c * std::cos(a) + n.z * s) * cell;
    }
  }
  return sum;
}
}  // namespace

TEST_CASE("positive part of a sinusoid integrates exactly") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const double p = u(rng), q = u(rng), c = 0.8 * u(rng);
    const double a0 = 3 * u(rng), a1 = a0 + kPi * (1 + u(rng));
    const int n = 200000;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double a = a0 + (a1 - a0) * (i + 0.5) / n;
      sum += std::max(0.0, p * std::sin(a) + q * std::cos(a) + c);
    }
    sum *= (a1 - a0) / n;
    // The midpoint rule's error on a kinked integrand of this size is below 1e-8.
    CHECK(rv::render::positive_sinusoid_integral(p, q, c, a0, a1) ==
          doctest::Approx(sum).epsilon(1e-7));
  }
}

TEST_CASE("projected solid angles of all pixels sum to pi for any normal") {
  std::mt19937_64 rng(5);
  for (const std::size_t height : {8u, 32u}) {
    const rv::render::ProjectedSolidAngles weights(rv::sphere::LatLongGrid::with_height(height));
    for (int trial = 0; trial < 10; ++trial) {
      const Vec3 n = trial == 0 ? Vec3{0, 0, 1} : trial == 1 ? Vec3{1, 0, 0} : random_unit(rng);
      double total = 0;
      for (std::size_t y = 0; y < height; ++y)
        for (std::size_t x = 0; x < 2 * height; ++x)
          total += weights.of_pixel(x, y, n);
      // ∫ max(0, n·d) dΩ = π; the clipped pixels are integrated to 1e-12 relative.
      CHECK(total == doctest::Approx(kPi).epsilon(1e-10));
    }
  }
}

TEST_CASE("a pixel cut by the horizon matches a brute-force integral") {
  const auto grid = rv::sphere::LatLongGrid::with_height(16);
  const rv::render::ProjectedSolidAngles weights(grid);
  const Vec3 n = rv::normalized(Vec3{0.3, -0.5, 0.2});
  int straddling = 0;
  for (std::size_t y = 0; y < grid.height(); ++y)
    for (std::size_t x = 0; x < grid.width(); ++x) {
      if (!weights.straddles(y * grid.width() + x, n))
        continue;
      ++straddling;
      const double exact = weights.of_pixel(x, y, n);
      // 800 × 800 midpoint cells: the cells the horizon cuts carry the error, ~ 800 cells of
      // (1/800)² of the pixel each with an error of a fraction of their own size.
      CHECK(std::abs(exact - brute_force(grid, x, y, n, 800)) <= 2e-6 * grid.solid_angle_sr(y));
      if (straddling > 6)
        return;
    }
  CHECK(straddling > 0);
}
