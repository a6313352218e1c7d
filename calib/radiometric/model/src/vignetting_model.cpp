#include "rv/calib/vignetting_model.hpp"

namespace rv::calib {

std::array<double, 5> VignettingModel::gradient(double x_px, double y_px) const {
  const double h2 = norm_radius_px * norm_radius_px;
  const double dx = x_px - centre_x_px;
  const double dy = y_px - centre_y_px;
  const double r2 = (dx * dx + dy * dy) / h2;
  const double dv_dr2 = k2 + 2.0 * k4 * r2 + 3.0 * k6 * r2 * r2;
  return {dv_dr2 * (-2.0 * dx / h2), dv_dr2 * (-2.0 * dy / h2), r2, r2 * r2, r2 * r2 * r2};
}

}  // namespace rv::calib
