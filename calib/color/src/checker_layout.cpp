#include "rv/calib/checker_layout.hpp"

#include <cmath>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "rv/core/error.hpp"
#include "rv/image/sidecar.hpp"

namespace rv::calib {
namespace {

// Signed area of the quad (shoelace); a convex, non-degenerate quad has all four corner
// cross products of one sign.
bool convex(const std::array<PixelPoint, 4>& q) {
  int sign = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& a = q[i];
    const auto& b = q[(i + 1) % 4];
    const auto& c = q[(i + 2) % 4];
    const double cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
    if (!std::isfinite(cross) || std::abs(cross) < 1e-6)
      return false;
    const int s = cross > 0 ? 1 : -1;
    if (sign != 0 && s != sign)
      return false;
    sign = s;
  }
  return true;
}

cv::Mat homography(const ChartCorners& corners) {
  if (!convex(corners.corners_px)) {
    throw Error({.file = corners.source,
                 .field = "corners_px",
                 .expected = "four finite corners of a convex quad (top-left, top-right, "
                             "bottom-right, bottom-left)"},
                "the chart corners do not form a quadrilateral");
  }
  const auto w = static_cast<float>(kCheckerColumns - kCheckerGapFraction);
  const auto h = static_cast<float>(kCheckerRows - kCheckerGapFraction);
  const std::vector<cv::Point2f> chart{{0, 0}, {w, 0}, {w, h}, {0, h}};
  std::vector<cv::Point2f> image;
  for (const auto& c : corners.corners_px) {
    image.emplace_back(static_cast<float>(c[0]), static_cast<float>(c[1]));
  }
  return cv::getPerspectiveTransform(chart, image);
}

PixelPoint apply(const cv::Mat& h, double u, double v) {
  const double d = h.at<double>(2, 0) * u + h.at<double>(2, 1) * v + h.at<double>(2, 2);
  return {(h.at<double>(0, 0) * u + h.at<double>(0, 1) * v + h.at<double>(0, 2)) / d,
          (h.at<double>(1, 0) * u + h.at<double>(1, 1) * v + h.at<double>(1, 2)) / d};
}

}  // namespace

PixelPoint chart_to_pixel(const ChartCorners& corners, double u, double v) {
  return apply(homography(corners), u, v);
}

std::vector<PatchRegion> patch_regions(const ChartCorners& corners, double inner_fraction) {
  if (!(inner_fraction > 0.0 && inner_fraction <= 1.0)) {
    throw Error(
        {.field = "inner_fraction", .expected = "in (0, 1]", .got = std::to_string(inner_fraction)},
        "invalid patch sampling fraction");
  }
  const cv::Mat h = homography(corners);
  const double side = 1.0 - kCheckerGapFraction;
  const double half = 0.5 * side * inner_fraction;
  std::vector<PatchRegion> regions;
  for (std::size_t p = 0; p < kCheckerPatches; ++p) {
    const double uc = static_cast<double>(p % kCheckerColumns) + 0.5 * side;
    const double vc = static_cast<double>(p / kCheckerColumns) + 0.5 * side;
    PatchRegion r{.index = p, .quad_px = {}, .centre_px = apply(h, uc, vc)};
    r.quad_px = {apply(h, uc - half, vc - half), apply(h, uc + half, vc - half),
                 apply(h, uc + half, vc + half), apply(h, uc - half, vc + half)};
    regions.push_back(r);
  }
  return regions;
}

ChartCorners read_corners_file(const std::filesystem::path& path) {
  const nlohmann::json doc = image::read_json_file(path);  // names the file, and line:column
  if (!doc.is_object()) {
    throw Error({.file = path.string(), .expected = "a JSON object"}, "malformed corner file");
  }
  for (const auto& [key, value] : doc.items()) {
    if (key != "schema" && key != "corners_px" && key != "comment") {
      throw Error(
          {.file = path.string(), .field = key, .expected = "only schema, corners_px, comment"},
          "unknown key in the corner file");
    }
  }
  if (doc.contains("schema") && doc["schema"] != kCornersSchema) {
    throw Error({.file = path.string(),
                 .field = "schema",
                 .expected = kCornersSchema,
                 .got = doc["schema"].dump()},
                "unsupported corner file version");
  }
  const auto& list = doc.value("corners_px", nlohmann::json());
  if (!list.is_array() || list.size() != 4) {
    throw Error({.file = path.string(),
                 .field = "corners_px",
                 .expected = "four [x, y] pairs (top-left, top-right, bottom-right, bottom-left)"},
                "malformed corner file");
  }
  ChartCorners corners{.corners_px = {}, .source = path.string()};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& p = list[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      throw Error({.file = path.string(),
                   .field = "corners_px[" + std::to_string(i) + "]",
                   .expected = "[x, y] in pixels",
                   .got = p.dump()},
                  "malformed corner file");
    }
    corners.corners_px[i] = {p[0].get<double>(), p[1].get<double>()};
  }
  (void)homography(corners);  // validates the quad, naming the file
  return corners;
}

}  // namespace rv::calib
