#include "rv/composite/placement.hpp"

#include <cmath>
#include <numbers>

#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/geodesy/geodesic_range.hpp"

namespace rv::composite {
namespace {

Placement on_terrain(const AtRangeView& view, double azimuth_deg, double ground_range_m,
                     double depression_m) {
  Placement p;
  p.azimuth_deg = std::fmod(azimuth_deg + 360.0, 360.0);
  p.ground_range_m = ground_range_m;
  p.depression_m = depression_m;
  p.origin_m = {ground_range_m * std::sin(azimuth_deg * kRadiansPerDegree),
                ground_range_m * std::cos(azimuth_deg * kRadiansPerDegree),
                view.terrain_z_m() - depression_m};
  p.slant_range_m = norm(p.origin_m);
  return p;
}
}  // namespace

nlohmann::json Placement::to_json() const {
  nlohmann::json j{{"method", method},
                   {"origin_enu_m", {origin_m.x, origin_m.y, origin_m.z}},
                   {"ground_range_m", ground_range_m},
                   {"slant_range_m", slant_range_m},
                   {"azimuth_deg", azimuth_deg},
                   {"depression_m", depression_m}};
  j.update(detail);
  return j;
}

Placement place_at_pixel(const AtRangeView& view, double x, double y, double range_m,
                         double depression_m) {
  if (!(x >= 0 && y >= 0 && x < static_cast<double>(view.width()) &&
        y < static_cast<double>(view.height())))
    throw Error({.field = "composite.pixel",
                 .expected = "a pixel inside the at-range frame (" + std::to_string(view.width()) +
                             " × " + std::to_string(view.height()) + ")",
                 .got = "[" + std::to_string(x) + ", " + std::to_string(y) + "]"},
                "the vehicle's pixel is outside the photograph");
  if (!(range_m > 0) || !std::isfinite(range_m))
    throw Error({.field = "composite.range_m", .expected = "a finite range > 0 m"}, "bad range");
  const Vec3 d = view.camera().ray_direction(x, y);
  Placement p = on_terrain(view, std::atan2(d.x, d.y) / kRadiansPerDegree, range_m, depression_m);
  p.method = "pixel";
  p.detail["pixel"] = {x, y};
  // Where that pixel's own ray meets the terrain: a pixel on the terrain at the given range
  // agrees with it; a large difference means the pixel or the range is not what was meant.
  if (d.z < 0)
    p.detail["pixel_ray_ground_range_m"] = view.pointing().height_m / -d.z * std::hypot(d.x, d.y);
  else
    p.detail["pixel_ray_ground_range_m"] = nullptr;
  return p;
}

Placement place_geographic(const AtRangeView& view, double rig_latitude_deg,
                           double rig_longitude_deg, double latitude_deg, double longitude_deg,
                           double depression_m) {
  const auto g = firmware::geodesy::geodesic_inverse(rig_latitude_deg, rig_longitude_deg,
                                                     latitude_deg, longitude_deg);
  if (!(g.distance_m > 1.0))
    throw Error({.field = "composite.latitude_deg",
                 .expected = "a place at least 1 m from the rig",
                 .got = std::to_string(g.distance_m) + " m"},
                "the vehicle stands on the rig");
  Placement p = on_terrain(view, g.forward_azimuth_deg, g.distance_m, depression_m);
  p.method = "geographic";
  p.detail["latitude_deg"] = latitude_deg;
  p.detail["longitude_deg"] = longitude_deg;
  p.detail["rig_latitude_deg"] = rig_latitude_deg;
  p.detail["rig_longitude_deg"] = rig_longitude_deg;
  p.detail["geodesic"] = "GeographicLib Geodesic::WGS84 inverse (Karney 2013)";
  return p;
}

}  // namespace rv::composite
