#include "rv/sim/parabolic_mirror.hpp"

#include <string>

#include "rv/core/error.hpp"

namespace rv::sim {
namespace {

[[noreturn]] void bad_field(const char* field, const char* expected, const std::string& got) {
  throw Error(
      ErrorContext{.field = std::string("mirror.") + field, .expected = expected, .got = got},
      "invalid parabolic mirror");
}

}  // namespace

void validate(const ParabolicMirror& mirror) {
  if (!(std::isfinite(mirror.focal_parameter_m) && mirror.focal_parameter_m > 0.0)) {
    bad_field("focal_parameter_m", "a finite value > 0", std::to_string(mirror.focal_parameter_m));
  }
  if (!(std::isfinite(mirror.rim_radius_m) && mirror.rim_radius_m > 0.0)) {
    bad_field("rim_radius_m", "a finite value > 0", std::to_string(mirror.rim_radius_m));
  }
  const Vec3& a = mirror.apex_position_m;
  if (!(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z))) {
    bad_field("apex_position_m", "finite coordinates", "a non-finite coordinate");
  }
  for (const double value : mirror.reflectance.values()) {
    if (!(value >= 0.0 && value <= 1.0)) {
      bad_field("reflectance", "values in [0, 1]", std::to_string(value));
    }
  }
}

Rotation nominal_mirror_to_rig(bool facing_up) {
  if (!facing_up)
    return Rotation{};
  return Rotation::from_columns({1.0, 0.0, 0.0}, {0.0, -1.0, 0.0}, {0.0, 0.0, -1.0},
                                "nominal sky-mirror frame");
}

Rotation mirror_to_rig(const ParabolicMirror& mirror) {
  return mirror.orientation * nominal_mirror_to_rig(mirror.facing_up);
}

}  // namespace rv::sim
