#include "rv/firmware/geodesy/local_frame.hpp"

#include <GeographicLib/LocalCartesian.hpp>

namespace rv::firmware::geodesy {

LocalFrame::LocalFrame(const GeodeticPoint& origin) : origin_(origin) {
  check_point(origin, "origin");
  frame_ = std::make_shared<const GeographicLib::LocalCartesian>(
      origin.latitude_deg, origin.longitude_deg, origin.height_m);
}

EnuPoint LocalFrame::to_enu(const GeodeticPoint& point) const {
  check_point(point, "point");
  EnuPoint enu;
  frame_->Forward(point.latitude_deg, point.longitude_deg, point.height_m, enu.east_m, enu.north_m,
                  enu.up_m);
  return enu;
}

GeodeticPoint LocalFrame::to_geodetic(const EnuPoint& point) const {
  check_finite(point.east_m, "point.east_m");
  check_finite(point.north_m, "point.north_m");
  check_finite(point.up_m, "point.up_m");
  GeodeticPoint geodetic;
  frame_->Reverse(point.east_m, point.north_m, point.up_m, geodetic.latitude_deg,
                  geodetic.longitude_deg, geodetic.height_m);
  return geodetic;
}

}  // namespace rv::firmware::geodesy
