// The unified projection and its analytic inverse: round trips over the whole valid domain
// for elliptic, parabolic and hyperbolic ξ, the domain checks (nullopt, never NaN) and the
// distortion inverse.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "rv/calib/mirror/unified_model.hpp"
#include "rv/core/error.hpp"

using namespace rv::calib::mirror;

namespace {

UnifiedIntrinsics sample_intrinsics(double xi) {
  UnifiedIntrinsics in;
  in.xi = xi;
  in.gamma1_px = 300.0;
  in.gamma2_px = 302.0;
  in.u0_px = 640.3;
  in.v0_px = 519.8;
  in.skew = 0.4;
  in.k1 = -0.05;
  in.k2 = 0.01;
  in.p1 = 1e-3;
  in.p2 = -5e-4;
  return in;
}

double angle_between(const Direction3& a, const Direction3& b) {
  const double cx = a.y * b.z - a.z * b.y, cy = a.z * b.x - a.x * b.z, cz = a.x * b.y - a.y * b.x;
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), a.x * b.x + a.y * b.y + a.z * b.z);
}

}  // namespace

TEST_CASE("lift inverts project over the valid domain for xi = 0 0.5 1 and 1.5") {
  for (const double xi : {0.0, 0.5, 1.0, 1.5}) {
    const UnifiedIntrinsics in = sample_intrinsics(xi);
    const double z_min = unified_min_z_s(xi);
    double worst_rad = 0;
    int tested = 0;
    // Polar angle from the axis up to just inside the valid cone (where ρ is still moderate,
    // so the distortion polynomial stays invertible: ρ ≤ 1.2).
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; j < 36; ++j) {
        const double zs = 1.0 - (1.0 - z_min) * i / 41.0;
        const double s = std::sqrt(1.0 - zs * zs), phi = j * M_PI / 18.0;
        const Direction3 d{s * std::cos(phi), s * std::sin(phi), zs};
        if (std::hypot(d.x, d.y) / (zs + xi) > 1.2)
          continue;
        const auto uv = project(in, d);
        REQUIRE(uv.has_value());
        const auto back = lift(in, *uv);
        REQUIRE(back.has_value());
        worst_rad = std::fmax(worst_rad, angle_between(d, *back));
        ++tested;
      }
    CAPTURE(xi);
    CHECK(tested > 300);
    // 1e-9 rad: the Newton inverse of the distortion stops at 1e-12 in normalised units.
    CHECK(worst_rad < 1e-9);
  }
}

TEST_CASE("projection outside the valid cone is reported and never NaN") {
  const UnifiedIntrinsics para = sample_intrinsics(1.0);
  CHECK_FALSE(project(para, {0.0, 0.0, -1.0}).has_value());  // the projection centre's antipode
  CHECK_FALSE(project(para, {0.0, 0.0, 0.0}).has_value());   // no direction
  const UnifiedIntrinsics hyper = sample_intrinsics(2.0);    // valid cone z_s > −1/2
  CHECK_FALSE(project(hyper, {std::sqrt(1.0 - 0.36), 0.0, -0.6}).has_value());
  CHECK(project(hyper, {std::sqrt(1.0 - 0.16), 0.0, -0.4}).has_value());
  const UnifiedIntrinsics ellip = sample_intrinsics(0.5);  // valid cone z_s > −1/2
  CHECK_FALSE(project(ellip, {std::sqrt(1.0 - 0.36), 0.0, -0.6}).has_value());
  // Lifting a pixel beyond the image of the cone for ξ > 1: 1 + (1 − ξ²) ρ² < 0.
  UnifiedIntrinsics plain = hyper;
  plain.k1 = plain.k2 = plain.p1 = plain.p2 = plain.skew = 0.0;
  CHECK_FALSE(lift(plain, {plain.u0_px + 0.7 * plain.gamma1_px, plain.v0_px})
                  .has_value());  // ρ = 0.7 > 1/√3
  CHECK(lift(plain, {plain.u0_px + 0.5 * plain.gamma1_px, plain.v0_px}).has_value());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(lift(para, {nan, 10.0}).has_value());
  CHECK_FALSE(project(para, {nan, 0.0, 1.0}).has_value());
  // Far beyond the fold of a strong barrel distortion the inverse does not exist.
  UnifiedIntrinsics barrel = para;
  barrel.k1 = -0.5;
  barrel.k2 = 0.0;
  barrel.p1 = barrel.p2 = 0.0;
  CHECK_FALSE(lift(barrel, {barrel.u0_px + 5.0 * barrel.gamma1_px, barrel.v0_px}).has_value());
}

TEST_CASE("xi = 1 without distortion is the stereographic-like parabolic mapping") {
  UnifiedIntrinsics in;
  in.xi = 1.0;
  in.gamma1_px = in.gamma2_px = 250.0;
  in.u0_px = 100.0;
  in.v0_px = 80.0;
  // The horizon (z_s = 0) images at radius γ (m = x_s / (0 + 1) = 1).
  const auto horizon = project(in, {1.0, 0.0, 0.0});
  REQUIRE(horizon.has_value());
  CHECK(horizon->u_px == doctest::Approx(350.0).epsilon(1e-15));
  CHECK(horizon->v_px == doctest::Approx(80.0).epsilon(1e-15));
  // 45° below the horizon: m = sin45 / (1 − cos45) = 1 + √2.
  const double c = std::sqrt(0.5);
  const auto below = project(in, {c, 0.0, -c});
  REQUIRE(below.has_value());
  CHECK(below->u_px - 100.0 == doctest::Approx(250.0 * (1.0 + std::sqrt(2.0))).epsilon(1e-14));
}

TEST_CASE("invalid intrinsics are named") {
  UnifiedIntrinsics in = sample_intrinsics(1.0);
  in.gamma2_px = 0.0;
  CHECK_THROWS_WITH_AS(validate(in), doctest::Contains("gamma"), rv::Error);
  in = sample_intrinsics(1.0);
  in.k1 = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH_AS(validate(in), doctest::Contains("k1"), rv::Error);
  in = sample_intrinsics(-0.1);
  CHECK_THROWS_WITH_AS(validate(in), doctest::Contains("xi"), rv::Error);
}
