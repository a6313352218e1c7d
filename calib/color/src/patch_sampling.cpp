#include "rv/calib/patch_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "rv/core/error.hpp"

namespace rv::calib {

std::string PatchSample::flags() const {
  std::string out;
  const auto add = [&out](const char* f) { out += (out.empty() ? "" : ";") + std::string(f); };
  if (saturated)
    add("saturated");
  if (glare)
    add("glare");
  if (too_few_pixels)
    add("too-few-pixels");
  if (clipped)
    add("clipped");
  return out;
}

ColourPlanes colour_planes(const image::RadianceImage& image) {
  // Upper case as apply-calib writes them, lower case as the catalogue camera curves name
  // them (`rview chart predict`).
  for (const bool upper : {true, false}) {
    const std::string r = upper ? "R" : "r", g = upper ? "G" : "g", b = upper ? "B" : "b";
    if (!image.has_band(r) || !image.has_band(b))
      continue;
    if (image.has_band(g)) {
      return {.r = image.band_index(r), .g = image.band_index(g), .b = image.band_index(b)};
    }
    if (image.has_band(g + "1") && image.has_band(g + "2")) {
      return {.r = image.band_index(r),
              .g = image.band_index(g + "1"),
              .b = image.band_index(b),
              .g2 = image.band_index(g + "2")};
    }
  }
  std::string names;
  for (const auto& n : image.band_names())
    names += (names.empty() ? "" : ", ") + n;
  throw Error({.field = "bands", .expected = "R, G, B or R, G1, G2, B (apply-calib)", .got = names},
              "the image has no camera RGB bands");
}

namespace {

// The largest unmasked, finite value of each colour band over the whole image: the clip level
// if the file was written without a saturation mask.
std::array<double, 3> band_maxima(const image::RadianceImage& image,
                                  const std::array<std::size_t, 3>& idx) {
  std::array<double, 3> top{-std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < image.pixel_count(); ++i) {
    if (image.is_invalid(i) || image.is_saturated(i))
      continue;
    for (std::size_t c = 0; c < 3; ++c) {
      const double v = static_cast<double>(image.plane(idx[c])[i]);
      if (std::isfinite(v))
        top[c] = std::max(top[c], v);
    }
  }
  return top;
}

// See the header: values at the band maximum in two patches, or twice in a patch of an image
// with noise, are a clip level the mask does not show.
void flag_unmasked_clipping(std::vector<PatchSample>& samples) {
  const auto at_top = static_cast<std::size_t>(std::count_if(
      samples.begin(), samples.end(), [](const PatchSample& s) { return s.clipped_pixels > 0; }));
  const bool noisy = std::any_of(samples.begin(), samples.end(), [](const PatchSample& s) {
    return s.clipped_pixels == 0 && s.pixels > 1 && s.std_dev[0] > 0.0 && s.std_dev[1] > 0.0 &&
           s.std_dev[2] > 0.0;
  });
  for (PatchSample& s : samples)
    s.clipped = s.clipped_pixels > 0 && (at_top >= 2 || (noisy && s.clipped_pixels >= 2));
}

}  // namespace

std::vector<PatchSample> sample_patches(const image::RadianceImage& image,
                                        const ColourPlanes& planes, const ChartCorners& corners,
                                        const SamplingOptions& options) {
  const auto regions = patch_regions(corners, options.inner_fraction);
  const std::array<std::size_t, 3> idx{planes.r, planes.g, planes.b};
  const std::array<double, 3> top = band_maxima(image, idx);
  // The G band sampled is (G1 + G2)/2: it clipped where either plane did.
  const double top_g2 =
      planes.g2 ? band_maxima(image, {*planes.g2, *planes.g2, *planes.g2})[0] : 0.0;
  const auto at_top = [](double v, double level) {
    return level > 0.0 && v >= level * (1.0 - 1e-7);
  };
  std::vector<PatchSample> samples;
  for (const auto& region : regions) {
    PatchSample s{.index = region.index, .centre_px = region.centre_px};
    std::vector<cv::Point2f> contour;
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& p : region.quad_px) {
      contour.emplace_back(static_cast<float>(p[0]), static_cast<float>(p[1]));
      x0 = std::min(x0, p[0]);
      x1 = std::max(x1, p[0]);
      y0 = std::min(y0, p[1]);
      y1 = std::max(y1, p[1]);
    }
    const auto w = static_cast<double>(image.width()), h = static_cast<double>(image.height());
    const auto xs = static_cast<std::size_t>(std::clamp(std::ceil(x0), 0.0, w));
    const auto xe = static_cast<std::size_t>(std::clamp(std::floor(x1) + 1.0, 0.0, w));
    const auto ys = static_cast<std::size_t>(std::clamp(std::ceil(y0), 0.0, h));
    const auto ye = static_cast<std::size_t>(std::clamp(std::floor(y1) + 1.0, 0.0, h));
    // Welford's running mean and variance (Knuth, TAOCP vol. 2, 3rd ed., §4.2.2), stable for
    // large means with small spread.
    std::array<double, 4> mean{}, m2{};
    for (std::size_t y = ys; y < ye; ++y) {
      for (std::size_t x = xs; x < xe; ++x) {
        const cv::Point2f centre(static_cast<float>(x), static_cast<float>(y));
        if (cv::pointPolygonTest(contour, centre, false) < 0)
          continue;
        const std::size_t i = image.index(x, y);
        if (image.is_invalid(i)) {
          ++s.invalid_pixels;
          continue;
        }
        if (image.is_saturated(i)) {
          ++s.saturated_pixels;
          continue;
        }
        std::array<double, 4> v{};
        bool finite = true;
        for (std::size_t c = 0; c < 3; ++c) {
          v[c] = static_cast<double>(image.plane(idx[c])[i]);
          if (c == 1 && planes.g2)
            v[c] = 0.5 * (v[c] + static_cast<double>(image.plane(*planes.g2)[i]));
          finite = finite && std::isfinite(v[c]);
        }
        if (!finite) {
          ++s.invalid_pixels;
          continue;
        }
        v[3] = v[0] + v[1] + v[2];
        ++s.pixels;
        bool at_clip = planes.g2 && at_top(static_cast<double>(image.plane(*planes.g2)[i]), top_g2);
        for (std::size_t c = 0; c < 3; ++c)
          at_clip = at_clip || at_top(static_cast<double>(image.plane(idx[c])[i]), top[c]);
        if (at_clip)
          ++s.clipped_pixels;
        for (std::size_t c = 0; c < 4; ++c) {
          const double d = v[c] - mean[c];
          mean[c] += d / static_cast<double>(s.pixels);
          m2[c] += d * (v[c] - mean[c]);
        }
      }
    }
    const double dof = s.pixels > 1 ? static_cast<double>(s.pixels - 1) : 1.0;
    for (std::size_t c = 0; c < 3; ++c) {
      s.mean[c] = mean[c];
      s.std_dev[c] = std::sqrt(std::max(0.0, m2[c] / dof));
    }
    const double sum_std = std::sqrt(std::max(0.0, m2[3] / dof));
    s.variation = mean[3] > 0.0   ? sum_std / mean[3]
                  : sum_std > 0.0 ? std::numeric_limits<double>::infinity()
                                  : 0.0;
    s.saturated = s.saturated_pixels > 0;
    s.too_few_pixels = s.pixels < options.min_pixels;
    s.glare = !s.too_few_pixels && s.variation > options.glare_cv_threshold;
    samples.push_back(s);
  }
  flag_unmasked_clipping(samples);
  return samples;
}

}  // namespace rv::calib
