#include "composite_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rv::composite {

ContrastRegions contrast_regions(const std::vector<float>& coverage, std::size_t w, std::size_t h) {
  ContrastRegions r;
  r.x_lo = w, r.y_lo = h;
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x)
      if (coverage[y * w + x] >= 0.5f)
        r.x_lo = std::min(r.x_lo, x), r.x_hi = std::max(r.x_hi, x + 1),
        r.y_lo = std::min(r.y_lo, y), r.y_hi = std::max(r.y_hi, y + 1);
  if (r.x_hi <= r.x_lo)
    return {};
  r.defined = true;
  const std::size_t gx = r.x_hi - r.x_lo, gy = r.y_hi - r.y_lo;
  const std::size_t bx0 = r.x_lo > gx ? r.x_lo - gx : 0, by0 = r.y_lo > gy ? r.y_lo - gy : 0;
  const std::size_t bx1 = std::min(w, r.x_hi + gx), by1 = std::min(h, r.y_hi + gy);
  for (std::size_t y = by0; y < by1; ++y)
    for (std::size_t x = bx0; x < bx1; ++x) {
      const std::size_t p = y * w + x;
      if (coverage[p] >= 0.5f)
        r.vehicle.push_back(p);
      else if (coverage[p] < 0.01f)
        r.background.push_back(p);
    }
  return r;
}

nlohmann::json composite_metrics(const image::RadianceImage& image,
                                 const std::vector<float>& coverage, double px_per_deg,
                                 double range_m) {
  const std::size_t w = image.width(), h = image.height();
  double area_px = 0;
  for (const float a : coverage)
    area_px += static_cast<double>(a);
  nlohmann::json j{{"coverage_area_px", area_px},
                   {"area_deg2", area_px / (px_per_deg * px_per_deg)},
                   {"range_m", range_m}};
  const ContrastRegions regions = contrast_regions(coverage, w, h);
  if (!regions.defined) {
    j["note"] = "no final pixel is half covered by the vehicle: size and contrast not defined";
    return j;
  }
  const double width_px = double(regions.x_hi - regions.x_lo),
               height_px = double(regions.y_hi - regions.y_lo);
  j["bounding_box_px"] = {regions.x_lo, regions.y_lo, regions.x_hi - regions.x_lo,
                          regions.y_hi - regions.y_lo};
  j["angular_size_deg"] = {{"width", width_px / px_per_deg}, {"height", height_px / px_per_deg}};
  j["angular_size_mrad"] = {{"width", width_px / px_per_deg * std::numbers::pi / 0.18},
                            {"height", height_px / px_per_deg * std::numbers::pi / 0.18}};
  nlohmann::json contrast = nlohmann::json::object();
  for (std::size_t b = 0; b < image.band_count(); ++b) {
    double sv = 0, sb = 0;
    for (const std::size_t p : regions.vehicle)
      sv += static_cast<double>(image.plane(b)[p]);
    for (const std::size_t p : regions.background)
      sb += static_cast<double>(image.plane(b)[p]);
    const double nv = static_cast<double>(regions.vehicle.size()),
                 nb = static_cast<double>(regions.background.size());
    const double lv = nv > 0 ? sv / nv : 0, lb = nb > 0 ? sb / nb : 0;
    contrast[image.bands()[b].name] = {
        {"vehicle_mean", lv},
        {"background_mean", lb},
        {"weber_contrast", lb > 0 ? nlohmann::json((lv - lb) / lb) : nlohmann::json(nullptr)},
        {"background_pixels", nb}};
  }
  j["contrast"] = contrast;
  return j;
}

}  // namespace rv::composite
