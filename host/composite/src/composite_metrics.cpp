#include "composite_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rv::composite {

nlohmann::json composite_metrics(const image::RadianceImage& image, const std::vector<float>& coverage,
                                 double px_per_deg, double range_m) {
  const std::size_t w = image.width(), h = image.height();
  std::size_t x_lo = w, x_hi = 0, y_lo = h, y_hi = 0;
  double area_px = 0;
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const double a = coverage[y * w + x];
      area_px += a;
      if (a >= 0.5) x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x + 1), y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y + 1);
    }
  nlohmann::json j{{"coverage_area_px", area_px},
                   {"area_deg2", area_px / (px_per_deg * px_per_deg)},
                   {"range_m", range_m}};
  if (x_hi <= x_lo) {
    j["note"] = "no final pixel is half covered by the vehicle: size and contrast not defined";
    return j;
  }
  const double width_px = double(x_hi - x_lo), height_px = double(y_hi - y_lo);
  j["bounding_box_px"] = {x_lo, y_lo, x_hi - x_lo, y_hi - y_lo};
  j["angular_size_deg"] = {{"width", width_px / px_per_deg}, {"height", height_px / px_per_deg}};
  j["angular_size_mrad"] = {{"width", width_px / px_per_deg * std::numbers::pi / 0.18},
                            {"height", height_px / px_per_deg * std::numbers::pi / 0.18}};
  const std::size_t gx = x_hi - x_lo, gy = y_hi - y_lo;
  const std::size_t bx0 = x_lo > gx ? x_lo - gx : 0, by0 = y_lo > gy ? y_lo - gy : 0;
  const std::size_t bx1 = std::min(w, x_hi + gx), by1 = std::min(h, y_hi + gy);
  nlohmann::json contrast = nlohmann::json::object();
  for (std::size_t b = 0; b < image.band_count(); ++b) {
    double sv = 0, nv = 0, sb = 0, nb = 0;
    for (std::size_t y = by0; y < by1; ++y)
      for (std::size_t x = bx0; x < bx1; ++x) {
        const std::size_t p = y * w + x;
        const double v = image.plane(b)[p];
        const double a = coverage[p];
        if (a >= 0.5) sv += v, nv += 1;
        else if (a < 0.01) sb += v, nb += 1;
      }
    const double lv = nv > 0 ? sv / nv : 0, lb = nb > 0 ? sb / nb : 0;
    contrast[image.bands()[b].name] = {{"vehicle_mean", lv},
                                       {"background_mean", lb},
                                       {"weber_contrast", lb > 0 ? nlohmann::json((lv - lb) / lb) : nlohmann::json(nullptr)},
                                       {"background_pixels", nb}};
  }
  j["contrast"] = contrast;
  return j;
}

}  // namespace rv::composite
