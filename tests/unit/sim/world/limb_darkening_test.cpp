#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "rv/core/error.hpp"
#include "rv/sim/limb_darkening.hpp"

using namespace rv::sim;

namespace {
double polynomial(const std::array<double, 6>& a, double mu) {
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    sum += a[k] * std::pow(mu, static_cast<double>(k));
  return sum;
}
}  // namespace

TEST_CASE("Neckel limb darkening is 1 at the disk centre at every wavelength") {
  for (double lambda = 300.0; lambda <= 1100.0; lambda += 7.3) {
    CAPTURE(lambda);
    CHECK(limb_darkening_profile(lambda, 1.0) == doctest::Approx(1.0).epsilon(1e-12));
    const double limb = limb_darkening_profile(lambda, 0.0);
    CHECK(limb > 0.05);
    CHECK(limb < 0.6);
  }
  CHECK_THROWS_WITH_AS(neckel_limb_darkening(299.0), doctest::Contains("300, 1100"), rv::Error);
  CHECK_THROWS_AS(limb_darkening_profile(500.0, 1.01), rv::Error);
}

TEST_CASE("Neckel 2005 agrees with the Neckel & Labs 1994 tabulated fits") {
  // Neckel & Labs (1994) Table (5th-order coefficients at measured continuum windows).
  struct Row {
    double lambda_nm;
    std::array<double, 6> a;
  };
  const Row rows[] = {
      {401.970, {0.12323, 1.08648, -0.43974, 0.45912, -0.32759, 0.09850}},
      {443.885, {0.16220, 1.24893, -0.92165, 0.89978, -0.50148, 0.11220}},
      {559.950, {0.26892, 1.34319, -1.58427, 1.91271, -1.31350, 0.37295}},
      {700.875, {0.37885, 1.25553, -1.70908, 2.19647, -1.59554, 0.47378}},
      {869.600, {0.45396, 1.25101, -2.02958, 2.75410, -2.02287, 0.59338}},
      {1046.60, {0.49870, 1.21429, -2.06976, 2.80703, -2.05247, 0.60221}},
  };
  // The analytical fit smooths the window-to-window scatter of the 1994 fits; at μ ≥ 0.5 the
  // two differ by at most 0.4 % at these windows, so 1 % catches any transcription error
  // (a wrong sign in one coefficient moves I(0.5) by several per cent).
  for (const auto& row : rows) {
    for (const double mu : {0.5, 0.8}) {
      CAPTURE(row.lambda_nm);
      CAPTURE(mu);
      CHECK(limb_darkening_profile(row.lambda_nm, mu) ==
            doctest::Approx(polynomial(row.a, mu)).epsilon(1e-2));
    }
  }
}

TEST_CASE("the limb darkening coefficients are continuous between Neckel's ranges") {
  const auto below = neckel_limb_darkening(422.5699999);
  const auto above = neckel_limb_darkening(422.57);
  for (std::size_t k = 0; k < below.size(); ++k)
    CHECK(below[k] == doctest::Approx(above[k]).epsilon(1e-3));
  // Across the 372.98–385 nm gap the interpolation joins both fits exactly.
  const auto gap_start = neckel_limb_darkening(372.98);
  const auto last_uv = neckel_limb_darkening(372.9799999);
  for (std::size_t k = 0; k < below.size(); ++k) {
    CHECK(gap_start[k] == doctest::Approx(last_uv[k]).epsilon(1e-6));
  }
}

TEST_CASE("disk moments: solid angle and the first moment in closed form") {
  for (const double alpha : {0.2666 * std::numbers::pi / 180.0, 0.1, 1.2}) {
    CAPTURE(alpha);
    const auto m = disk_mu_moments_sr(alpha);
    CHECK(m[0] == doctest::Approx(2.0 * std::numbers::pi * (1.0 - std::cos(alpha))).epsilon(1e-12));
    // ∫₀^α sqrt(1 − sin²θ / sin²α) sinθ dθ = [sinα/2 − (cos²α/2) atanh(sinα)] / sinα.
    const double s = std::sin(alpha);
    const double c = std::cos(alpha);
    const double m1 = 2.0 * std::numbers::pi * (0.5 * s - 0.5 * c * c * std::atanh(s)) / s;
    CHECK(m[1] == doctest::Approx(m1).epsilon(1e-7));
    // Small disks: the planar limit ⟨μ^k⟩ = 2 / (k + 2).
    if (alpha < 0.01) {
      for (std::size_t k = 0; k < m.size(); ++k) {
        CHECK(m[k] / m[0] == doctest::Approx(2.0 / (static_cast<double>(k) + 2.0)).epsilon(1e-4));
      }
    }
  }
  CHECK(sun_angular_radius_rad(1.0) == doctest::Approx(0.2666 * std::numbers::pi / 180.0));
  CHECK(sun_angular_radius_rad(0.98) > sun_angular_radius_rad(1.0));
  CHECK_THROWS_AS(disk_mu_moments_sr(0.0), rv::Error);
  CHECK_THROWS_AS(sun_angular_radius_rad(-1.0), rv::Error);
}
