#include "rv/calib/checker_detection.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/mcc.hpp>

#include "rv/color/color_spaces.hpp"
#include "rv/core/error.hpp"

namespace rv::calib {
namespace {

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const auto n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ma += a[i] / n;
    mb += b[i] / n;
  }
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : -1.0;
}

}  // namespace

double luminance_correlation(const std::vector<PatchSample>& samples,
                             const std::vector<double>& reference_luminance) {
  std::vector<double> measured;
  for (const auto& s : samples)
    measured.push_back(s.mean[0] + s.mean[1] + s.mean[2]);
  return pearson(measured, reference_luminance);
}

std::vector<unsigned char> tone_mapped_bgr8(const image::RadianceImage& image,
                                            const ColourPlanes& planes) {
  const std::array<std::size_t, 3> idx{planes.b, planes.g, planes.r};  // BGR order
  std::vector<unsigned char> out(image.pixel_count() * 3, 0);
  for (std::size_t c = 0; c < 3; ++c) {
    std::vector<float> values;
    for (std::size_t i = 0; i < image.pixel_count(); ++i) {
      if (image.is_valid(i, idx[c]))
        values.push_back(image.plane(idx[c])[i]);
    }
    if (values.empty())
      continue;
    const std::size_t k = std::min(values.size() - 1, values.size() * 99 / 100);
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    const double p99 = static_cast<double>(values[k]);
    const double scale = p99 > 0 ? 0.9 / p99 : 1.0;
    for (std::size_t i = 0; i < image.pixel_count(); ++i) {
      double v = static_cast<double>(image.plane(idx[c])[i]);
      if (c == 1 && planes.g2)
        v = 0.5 * (v + static_cast<double>(image.plane(*planes.g2)[i]));
      if (image.is_saturated(i))
        v = 1.0 / scale;
      if (!std::isfinite(v) || image.is_invalid(i))
        v = 0.0;
      const double display = color::srgb_encode(std::clamp(v * scale, 0.0, 1.0));
      out[i * 3 + c] = static_cast<unsigned char>(std::lround(255.0 * display));
    }
  }
  return out;
}

DetectionResult orient_corners(const image::RadianceImage& image, const ColourPlanes& planes,
                               const std::array<PixelPoint, 4>& box,
                               const std::vector<double>& reference_luminance) {
  DetectionResult best{.corners = {}, .orientation_correlation = -2.0};
  for (int mirror = 0; mirror < 2; ++mirror) {
    for (std::size_t rotation = 0; rotation < 4; ++rotation) {
      ChartCorners c{.corners_px = {}, .source = "mcc detector"};
      for (std::size_t i = 0; i < 4; ++i) {
        const std::size_t j = mirror ? (rotation + 4 - i) % 4 : (rotation + i) % 4;
        c.corners_px[i] = box[j];
      }
      std::vector<PatchSample> samples;
      try {
        samples = sample_patches(
            image, planes, c, {.inner_fraction = 0.5, .glare_cv_threshold = 1e9, .min_pixels = 1});
      } catch (const Error&) {
        continue;  // this order makes a bow tie
      }
      const double r = luminance_correlation(samples, reference_luminance);
      if (r > best.orientation_correlation) {
        best.corners = c;
        best.orientation_correlation = r;
      }
    }
  }
  return best;
}

std::optional<DetectionResult> detect_checker(const image::RadianceImage& image,
                                              const ColourPlanes& planes,
                                              const std::vector<double>& reference_luminance) {
  auto bytes = tone_mapped_bgr8(image, planes);
  const cv::Mat bgr(static_cast<int>(image.height()), static_cast<int>(image.width()), CV_8UC3,
                    bytes.data());
  auto detector = cv::mcc::CCheckerDetector::create();
  if (!detector->process(bgr, cv::mcc::MCC24, 1))
    return std::nullopt;
  const auto checker = detector->getBestColorChecker();
  if (!checker)
    return std::nullopt;
  const auto box = checker->getBox();
  if (box.size() != 4)
    return std::nullopt;
  // The mcc box outlines the grid of patch cells (pitch × pitch each, the patch centred in
  // its cell), i.e. half a gap outside the patches' outer edges (measured on simulated charts:
  // the box lies 0.12 ± 0.03 pitch outside them). Map it to the patch-edge corners used here.
  std::vector<cv::Point2f> cells{{0, 0}, {6, 0}, {6, 4}, {0, 4}};
  const cv::Mat h = cv::getPerspectiveTransform(cells, box);
  const double g = 0.5 * kCheckerGapFraction;
  const std::array<std::array<double, 2>, 4> inner{
      {{g, g}, {6 - g, g}, {6 - g, 4 - g}, {g, 4 - g}}};
  std::array<PixelPoint, 4> corners{};
  for (std::size_t i = 0; i < 4; ++i) {
    const double u = inner[i][0], v = inner[i][1];
    const double d = h.at<double>(2, 0) * u + h.at<double>(2, 1) * v + h.at<double>(2, 2);
    corners[i] = {(h.at<double>(0, 0) * u + h.at<double>(0, 1) * v + h.at<double>(0, 2)) / d,
                  (h.at<double>(1, 0) * u + h.at<double>(1, 1) * v + h.at<double>(1, 2)) / d};
  }
  auto result = orient_corners(image, planes, corners, reference_luminance);
  result.detector_cost = checker->getCost();
  return result;
}

}  // namespace rv::calib
