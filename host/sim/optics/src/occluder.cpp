#include "rv/sim/occluder.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rv/core/error.hpp"

namespace rv::sim {
namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

void validate(const CylinderOccluder& cylinder, const char* what) {
  if (!finite(cylinder.end_a_m) || !finite(cylinder.end_b_m)) {
    throw Error(ErrorContext{.field = std::string(what) + ".end_a_m/end_b_m",
                             .expected = "finite coordinates"},
                "invalid occluder");
  }
  if (!(norm(cylinder.end_b_m - cylinder.end_a_m) > 0.0)) {
    throw Error(ErrorContext{.field = std::string(what) + ".end_b_m",
                             .expected = "an end distinct from end_a_m"},
                "invalid occluder");
  }
  if (!(std::isfinite(cylinder.radius_m) && cylinder.radius_m > 0.0)) {
    throw Error(ErrorContext{.field = std::string(what) + ".radius_m",
                             .expected = "a finite value > 0",
                             .got = std::to_string(cylinder.radius_m)},
                "invalid occluder");
  }
}

PreparedCylinder::PreparedCylinder(const CylinderOccluder& cylinder) {
  validate(cylinder, "occluder");
  base_m_ = cylinder.end_a_m;
  const Vec3 span = cylinder.end_b_m - cylinder.end_a_m;
  length_m_ = norm(span);
  axis_ = span / length_m_;
  radius2_m2_ = cylinder.radius_m * cylinder.radius_m;
  centre_m_ = base_m_ + (0.5 * length_m_) * axis_;
  bounding_radius2_m2_ = radius2_m2_ + 0.25 * length_m_ * length_m_;
}

std::optional<double> PreparedCylinder::entry_distance(const Vec3& origin_m, const Vec3& direction,
                                                       double max_distance) const {
  // Quick rejection by the bounding sphere (centre at mid-axis, radius √(R² + (L/2)²)): a
  // line whose distance from the centre, |(c − o) × d| / |d|, exceeds it misses the
  // cylinder, and so does a ray that starts outside the sphere and moves away from it. This
  // costs no division and settles most rays of a mirror image.
  const Vec3 to_centre = centre_m_ - origin_m;
  const double d2 = dot(direction, direction);
  const Vec3 moment = cross(to_centre, direction);
  if (dot(moment, moment) > bounding_radius2_m2_ * d2)
    return std::nullopt;
  if (dot(to_centre, direction) < 0.0 && dot(to_centre, to_centre) > bounding_radius2_m2_) {
    return std::nullopt;
  }

  double lo = 0.0;
  double hi = max_distance;
  const Vec3 offset = origin_m - base_m_;
  const double offset_axial = dot(offset, axis_);
  const double direction_axial = dot(direction, axis_);

  // Slab between the caps.
  if (direction_axial == 0.0) {
    if (offset_axial < 0.0 || offset_axial > length_m_)
      return std::nullopt;
  } else {
    double t0 = -offset_axial / direction_axial;
    double t1 = (length_m_ - offset_axial) / direction_axial;
    if (t0 > t1)
      std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi)
      return std::nullopt;
  }

  // Infinite cylinder: |p + t q|² ≤ R² with p, q the parts perpendicular to the axis.
  const Vec3 p = offset - offset_axial * axis_;
  const Vec3 q = direction - direction_axial * axis_;
  const double a = dot(q, q);
  const double b = dot(p, q);
  const double c = dot(p, p) - radius2_m2_;
  if (a == 0.0) {
    if (c > 0.0)
      return std::nullopt;  // parallel to the axis, outside the radius
  } else {
    const double discriminant = b * b - a * c;
    if (discriminant < 0.0)
      return std::nullopt;
    // Cancellation-free roots (Numerical Recipes 3rd ed. §5.6): q' = −(b + sign(b)√D),
    // t = q'/a and c/q'.
    const double q_root = -(b + std::copysign(std::sqrt(discriminant), b));
    double t0 = q_root / a;
    double t1 = q_root != 0.0 ? c / q_root : t0;
    if (t0 > t1)
      std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  if (lo > hi)
    return std::nullopt;
  return lo;
}

}  // namespace rv::sim
