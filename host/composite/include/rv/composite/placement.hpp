#pragma once
// Where the vehicle stands (issue 11): either a pixel of the at-range photograph (its ray's
// azimuth) plus a horizontal range, or geographic coordinates, from which the geodesic range
// and azimuth from the rig follow (GeographicLib, Karney 2013, through rv_geodesy). The
// vehicle's origin (ground under the hull centre) is put on the level terrain plane, lowered
// by `depression_m` into it. Earth curvature is left out: the terrain falls s²(1 − k)/(2R)
// below the tangent plane (k ≈ 0.13, standard refraction), 0.27 m at 2 km, seen 0.14 mrad low:
// about one final pixel at 2 km, 0.4 eye pixel at 400 m (docs/reference/compositing.md).
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "rv/composite/at_range_view.hpp"
#include "rv/core/vec3.hpp"

namespace rv::composite {

struct Placement {
  Vec3 origin_m{};            // ENU from the camera, on the terrain minus the depression
  double ground_range_m = 0;  // horizontal
  double slant_range_m = 0;   // camera to origin
  double azimuth_deg = 0;     // clockwise from north
  double depression_m = 0;
  std::string method{};  // "pixel" or "geographic"
  nlohmann::json detail = nlohmann::json::object();
  nlohmann::json to_json() const;
};

// rv::Error when the pixel lies outside the photograph or the range is not positive.
Placement place_at_pixel(const AtRangeView& view, double x, double y, double range_m,
                         double depression_m);
// rv::Error naming the field for coordinates out of range or a target on the rig.
Placement place_geographic(const AtRangeView& view, double rig_latitude_deg,
                           double rig_longitude_deg, double latitude_deg, double longitude_deg,
                           double depression_m);

}  // namespace rv::composite
