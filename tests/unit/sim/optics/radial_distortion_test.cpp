#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "rv/core/error.hpp"
#include "rv/sim/radial_distortion.hpp"

using rv::sim::distort_normalized;
using rv::sim::distortion_fold_radius;
using rv::sim::NormalizedPoint;
using rv::sim::undistort_normalized;

namespace {
// 2000 px per unit of normalised coordinate: a 1e-9 px round trip is 5e-13 in (x, y).
constexpr double kFocalPx = 2000.0;
}  // namespace

TEST_CASE("the distortion inverse round-trips to 1e-9 px across the field") {
  struct Coefficients {
    double k1;
    double k2;
  };
  // Barrel, pincushion, mixed-sign, and a strong barrel close to its fold.
  for (const Coefficients c : {Coefficients{-0.25, 0.05}, Coefficients{0.2, 0.05},
                               Coefficients{0.1, -0.05}, Coefficients{-0.45, 0.0}}) {
    CAPTURE(c.k1);
    CAPTURE(c.k2);
    // Only where the model is a lens: inside its fold (undistorted), or inside the fold's
    // image (distorted).
    const auto fold = distortion_fold_radius(c.k1, c.k2);
    const double fold_r = fold ? *fold : 1e300;
    const double fold_image_r = fold ? distort_normalized(c.k1, c.k2, {*fold, 0.0}).x : 1e300;
    double worst_px = 0.0;
    int tested = 0;
    for (int i = -10; i <= 10; ++i) {
      for (int j = -10; j <= 10; ++j) {
        // Up to |x|, |y| = 0.6: a 62° diagonal field, past the image corners of most lenses.
        const NormalizedPoint p{0.06 * i, 0.06 * j};
        const double r = std::hypot(p.x, p.y);
        if (r < 0.98 * fold_r) {
          const NormalizedPoint back =
              undistort_normalized(c.k1, c.k2, distort_normalized(c.k1, c.k2, p));
          worst_px = std::fmax(worst_px, kFocalPx * std::hypot(back.x - p.x, back.y - p.y));
          ++tested;
        }
        if (r < 0.98 * fold_image_r) {
          const NormalizedPoint forward =
              distort_normalized(c.k1, c.k2, undistort_normalized(c.k1, c.k2, p));
          worst_px = std::fmax(worst_px, kFocalPx * std::hypot(forward.x - p.x, forward.y - p.y));
          ++tested;
        }
      }
    }
    CHECK(tested > 400);
    CHECK(worst_px < 1e-9);
  }
}

TEST_CASE("no distortion is the identity, and the centre stays put") {
  const NormalizedPoint p{0.3, -0.2};
  const NormalizedPoint q = undistort_normalized(0.0, 0.0, p);
  CHECK(q.x == p.x);
  CHECK(q.y == p.y);
  const NormalizedPoint centre = undistort_normalized(-0.3, 0.1, {0.0, 0.0});
  CHECK(centre.x == 0.0);
  CHECK(centre.y == 0.0);
}

TEST_CASE("the fold of a barrel distortion bounds the inverse") {
  // k1 = −0.3, k2 = 0: g(r) = r − 0.3 r³ peaks at r² = 1/0.9, g = (2/3)·√(1/0.9) = 0.70273.
  const double fold = *distortion_fold_radius(-0.3, 0.0);
  CHECK(fold == doctest::Approx(std::sqrt(1.0 / 0.9)).epsilon(1e-15));
  CHECK_FALSE(distortion_fold_radius(0.2, 0.05).has_value());
  CHECK_FALSE(distortion_fold_radius(0.0, 0.0).has_value());
  // With k2 > 0 and k1 < 0 the derivative 1 + 3k1 s + 5k2 s² may stay positive.
  CHECK_FALSE(distortion_fold_radius(-0.1, 0.1).has_value());
  CHECK(distortion_fold_radius(0.1, -0.05).has_value());  // k2 < 0 always folds

  const double peak = fold * (1.0 - 0.3 * fold * fold);
  CHECK(peak == doctest::Approx(0.702728).epsilon(1e-6));
  const NormalizedPoint inside = undistort_normalized(-0.3, 0.0, {0.999 * peak, 0.0});
  CHECK(inside.x < fold);
  CHECK_THROWS_WITH_AS(undistort_normalized(-0.3, 0.0, {1.001 * peak, 0.0}),
                       doctest::Contains("beyond the fold"), rv::Error);
}

TEST_CASE("non-finite distortion input is an error") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(undistort_normalized(nan, 0.0, {0.1, 0.1}), rv::Error);
  CHECK_THROWS_AS(undistort_normalized(0.1, 0.0, {nan, 0.1}), rv::Error);
}
