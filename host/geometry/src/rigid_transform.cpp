#include "rv/geometry/rigid_transform.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace rv::geometry {

RigidTransform RigidTransform::heading_placement(const Vec3& position_m, double heading_deg) {
  const double psi = heading_deg * std::numbers::pi / 180.0;
  const double s = std::sin(psi), c = std::cos(psi);
  return {.axes = {{{s, c, 0}, {-c, s, 0}, {0, 0, 1}}}, .translation_m = position_m};
}

bool RigidTransform::is_identity() const noexcept {
  return axes[0] == Vec3{1, 0, 0} && axes[1] == Vec3{0, 1, 0} && axes[2] == Vec3{0, 0, 1} &&
         translation_m == Vec3{};
}

double float_spacing_m(double magnitude_m) noexcept {
  const auto f = static_cast<float>(std::abs(magnitude_m));
  return static_cast<double>(std::nextafter(f, std::numeric_limits<float>::infinity()) - f);
}

}  // namespace rv::geometry
