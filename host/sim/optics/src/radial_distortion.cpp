#include "rv/sim/radial_distortion.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rv/core/error.hpp"

namespace rv::sim {
namespace {

// g(r) = r (1 + k1 r² + k2 r⁴) and g'(r) = 1 + 3 k1 r² + 5 k2 r⁴.
double radial_map(double k1, double k2, double r) {
  const double r2 = r * r;
  return r * (1.0 + r2 * (k1 + k2 * r2));
}
double radial_map_slope(double k1, double k2, double r) {
  const double r2 = r * r;
  return 1.0 + r2 * (3.0 * k1 + 5.0 * k2 * r2);
}

[[noreturn]] void fail(const std::string& what, double distorted_radius) {
  throw Error(ErrorContext{.field = "k1, k2",
                           .expected = "a distorted radius inside the invertible region",
                           .got = std::to_string(distorted_radius)},
              what);
}

}  // namespace

std::optional<double> distortion_fold_radius(double k1, double k2) {
  // Smallest positive root s = r² of 5 k2 s² + 3 k1 s + 1 = 0.
  const double a = 5.0 * k2;
  const double b = 3.0 * k1;
  if (a == 0.0) {
    if (b < 0.0)
      return std::sqrt(-1.0 / b);
    return std::nullopt;
  }
  const double discriminant = b * b - 4.0 * a;
  if (discriminant < 0.0)
    return std::nullopt;  // no real root: g' > 0 everywhere
  // Roots without cancellation: q = −(b + sign(b)√D)/2, s = q/a and 1/q (Numerical Recipes
  // §5.6, eq. 5.6.4–5.6.5; here c = 1).
  const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
  double smallest = -1.0;
  for (const double s : {q / a, 1.0 / q}) {
    if (s > 0.0 && (smallest < 0.0 || s < smallest))
      smallest = s;
  }
  if (smallest < 0.0)
    return std::nullopt;
  return std::sqrt(smallest);
}

NormalizedPoint distort_normalized(double k1, double k2, NormalizedPoint p) {
  const double r2 = p.x * p.x + p.y * p.y;
  const double factor = 1.0 + r2 * (k1 + k2 * r2);
  return {p.x * factor, p.y * factor};
}

NormalizedPoint undistort_normalized(double k1, double k2, NormalizedPoint distorted) {
  return RadialUndistorter(k1, k2)(distorted);
}

RadialUndistorter::RadialUndistorter(double k1, double k2) : k1_(k1), k2_(k2) {
  if (!std::isfinite(k1) || !std::isfinite(k2)) {
    throw Error(ErrorContext{.field = "k1, k2", .expected = "finite values"},
                "distortion coefficients are not finite");
  }
  fold_radius_ = distortion_fold_radius(k1, k2);
  if (fold_radius_)
    fold_image_radius_ = radial_map(k1, k2, *fold_radius_);
}

NormalizedPoint RadialUndistorter::operator()(NormalizedPoint distorted) const {
  if (!std::isfinite(distorted.x) || !std::isfinite(distorted.y)) {
    throw Error(ErrorContext{.field = "k1, k2", .expected = "a finite point"},
                "distortion inverse of a non-finite point");
  }
  if (k1_ == 0.0 && k2_ == 0.0)
    return distorted;
  // (std::hypot is several times slower; normalised coordinates are far from overflow.)
  const double target = std::sqrt(distorted.x * distorted.x + distorted.y * distorted.y);
  if (target == 0.0)
    return distorted;

  // Bracket [lo, hi] with g(lo) ≤ target ≤ g(hi) inside the increasing part of g.
  double lo = 0.0;
  double hi = 0.0;
  if (fold_radius_) {
    hi = *fold_radius_;
    if (fold_image_radius_ < target) {
      fail("distorted point lies beyond the fold of the radial distortion", target);
    }
  } else {
    hi = target;
    for (int i = 0; radial_map(k1_, k2_, hi) < target; ++i) {
      if (i == 200)
        fail("distortion inverse could not bracket the radius", target);
      hi *= 2.0;
    }
  }

  double r = std::min(std::max(target, lo), hi);
  constexpr int kMaxIterations = 100;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    const double residual = radial_map(k1_, k2_, r) - target;
    if (residual < 0.0) {
      lo = r;
    } else {
      hi = r;
    }
    const double slope = radial_map_slope(k1_, k2_, r);
    double next = slope > 0.0 ? r - residual / slope : 0.5 * (lo + hi);
    if (!(next >= lo && next <= hi))
      next = 0.5 * (lo + hi);
    const double step = std::abs(next - r);
    r = next;
    if (step <= 1e-14 * r || hi - lo <= 1e-15 * r) {
      if (std::abs(radial_map(k1_, k2_, r) - target) > 1e-12 * target)
        break;
      const double scale = r / target;
      return {distorted.x * scale, distorted.y * scale};
    }
  }
  fail("distortion inverse (Newton iteration) did not converge", target);
}

}  // namespace rv::sim
