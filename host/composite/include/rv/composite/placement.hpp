#pragma once
// Where the vehicle stands (issue 11): either a pixel of the at-range photograph (its ray's
// azimuth) plus a horizontal range, or geographic coordinates, from which the geodesic range
// and azimuth from the rig follow (GeographicLib, Karney 2013, through rv_geodesy). The
// vehicle's origin (ground under the hull centre) is put on the level terrain plane, lowered
// by `depression_m` into it. Earth curvature is left out: over 2 km the terrain falls
// s²/(2R) ≈ 0.3 m below the tangent plane, 0.009 mrad, under a tenth of a pixel at 240 px/deg.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "rv/composite/at_range_view.hpp"
#include "rv/core/vec3.hpp"

namespace rv::composite {

struct Placement {
  Vec3 origin_m{};                // ENU from the camera, on the terrain minus the depression
  double ground_range_m = 0;      // horizontal
  double slant_range_m = 0;       // camera to origin
  double azimuth_deg = 0;         // clockwise from north
  double depression_m = 0;
  std::string method{};           // "pixel" or "geographic"
  nlohmann::json detail = nlohmann::json::object();
  nlohmann::json to_json() const;
};

// rv::Error when the pixel lies outside the photograph or the range is not positive.
Placement place_at_pixel(const AtRangeView& view, double x, double y, double range_m, double depression_m);
// rv::Error naming the field for coordinates out of range or a target on the rig.
Placement place_geographic(const AtRangeView& view, double rig_latitude_deg, double rig_longitude_deg,
                           double latitude_deg, double longitude_deg, double depression_m);

}  // namespace rv::composite
