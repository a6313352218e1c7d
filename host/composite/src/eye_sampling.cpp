#include "rv/composite/eye_sampling.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include <opencv2/imgproc.hpp>

#include "rv/core/error.hpp"

namespace rv::composite {
namespace {

cv::Mat plane_mat(const image::RadianceImage& img, std::size_t band) {
  cv::Mat m(static_cast<int>(img.height()), static_cast<int>(img.width()), CV_32F);
  const auto& p = img.plane(band);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool bad =
        !std::isfinite(p[i]) || (!img.invalid_mask().empty() && img.invalid_mask()[i] != 0);
    m.at<float>(static_cast<int>(i / img.width()), static_cast<int>(i % img.width())) =
        bad ? 0.0f : p[i];
  }
  return m;
}

cv::Mat invalid_mat(const image::RadianceImage& img) {
  cv::Mat m(static_cast<int>(img.height()), static_cast<int>(img.width()), CV_32F, cv::Scalar(0));
  for (std::size_t i = 0; i < img.pixel_count(); ++i) {
    bool bad = !img.invalid_mask().empty() && img.invalid_mask()[i] != 0;
    for (std::size_t b = 0; b < img.band_count(); ++b)
      bad = bad || !std::isfinite(img.plane(b)[i]);
    if (bad)
      m.at<float>(static_cast<int>(i / img.width()), static_cast<int>(i % img.width())) = 1.0f;
  }
  return m;
}

void store(image::RadianceImage& out, std::size_t band, const cv::Mat& m) {
  auto& p = out.plane(band);
  for (std::size_t i = 0; i < p.size(); ++i)
    p[i] = m.at<float>(static_cast<int>(i / out.width()), static_cast<int>(i % out.width()));
}

void store_invalid(image::RadianceImage& out, const cv::Mat& m) {
  auto& mask = out.invalid_mask();
  mask.assign(out.pixel_count(), 0);
  for (std::size_t i = 0; i < mask.size(); ++i)
    mask[i] = m.at<float>(static_cast<int>(i / out.width()), static_cast<int>(i % out.width())) > 0
                  ? 1
                  : 0;
}

}  // namespace

EyeGrid eye_grid(const AtRangeView& view, double pixels_per_degree) {
  if (!(pixels_per_degree > 0) || !std::isfinite(pixels_per_degree))
    throw Error({.field = "composite.eye_px_per_deg", .expected = "a finite number > 0"},
                "bad eye sampling");
  const double k = pixels_per_degree / view.pixels_per_degree();
  const double w = std::round(static_cast<double>(view.width()) * k),
               h = std::round(static_cast<double>(view.height()) * k);
  if (!(w >= 2 && h >= 2 && w <= 16384 && h <= 16384))
    throw Error({.field = "composite.eye_px_per_deg",
                 .expected = "a rate that gives the photograph 2 … 16384 pixels a side",
                 .got = std::to_string(pixels_per_degree) + " px/deg → " + std::to_string(w) +
                        " × " + std::to_string(h)},
                "eye grid out of range");
  EyeGrid g;
  g.width = static_cast<std::size_t>(w);
  g.height = static_cast<std::size_t>(h);
  g.scale_x = w / static_cast<double>(view.width());
  g.scale_y = h / static_cast<double>(view.height());
  const auto& in = view.intrinsics();
  g.intrinsics = {.fx_px = in.fx_px * g.scale_x,
                  .fy_px = in.fy_px * g.scale_y,
                  .cx_px = in.cx_px * g.scale_x,
                  .cy_px = in.cy_px * g.scale_y};
  g.pixels_per_degree = g.intrinsics.fx_px * std::numbers::pi / 180.0;
  return g;
}

image::RadianceImage resample_photo(const image::RadianceImage& photo, const EyeGrid& grid) {
  image::RadianceImage out(grid.width, grid.height, photo.bands());
  const cv::Size size(static_cast<int>(grid.width), static_cast<int>(grid.height));
  const int method = grid.scale_x < 1.0 ? cv::INTER_AREA : cv::INTER_LINEAR;
  for (std::size_t b = 0; b < photo.band_count(); ++b) {
    cv::Mat resized;
    cv::resize(plane_mat(photo, b), resized, size, 0, 0, method);
    store(out, b, resized);
  }
  cv::Mat invalid;
  cv::resize(invalid_mat(photo), invalid, size, 0, 0, method);
  store_invalid(out, invalid);
  out.metadata() = photo.metadata();
  return out;
}

image::RadianceImage blur_and_decimate(const image::RadianceImage& fine, double sigma_px) {
  if (!(sigma_px >= 0) || !std::isfinite(sigma_px))
    throw Error({.field = "composite.blur_sigma_px", .expected = "a finite σ ≥ 0 px"}, "bad blur");
  const std::size_t w = fine.width() / 2, h = fine.height() / 2;
  if (w == 0 || h == 0)
    throw Error("blur_and_decimate: the image is too small to decimate by two");
  image::RadianceImage out(w, h, fine.bands());
  const cv::Rect even(0, 0, static_cast<int>(2 * w), static_cast<int>(2 * h));
  for (std::size_t b = 0; b < fine.band_count(); ++b) {
    cv::Mat m = plane_mat(fine, b), blurred;
    if (sigma_px > 0)
      cv::GaussianBlur(m, blurred, cv::Size(0, 0), sigma_px, sigma_px, cv::BORDER_REFLECT);
    else
      blurred = m;
    cv::Mat coarse;
    cv::resize(blurred(even), coarse, cv::Size(static_cast<int>(w), static_cast<int>(h)), 0, 0,
               cv::INTER_AREA);
    store(out, b, coarse);
  }
  cv::Mat invalid;
  cv::resize(invalid_mat(fine)(even), invalid, cv::Size(static_cast<int>(w), static_cast<int>(h)),
             0, 0, cv::INTER_AREA);
  store_invalid(out, invalid);
  return out;
}

}  // namespace rv::composite
