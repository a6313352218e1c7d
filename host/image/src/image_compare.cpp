#include "rv/image/image_compare.hpp"

#include <algorithm>
#include <cmath>

#include "rv/core/error.hpp"

namespace rv::image {
namespace {
const std::vector<float>& plane_named(const RadianceImage& image, const std::string& name,
                                      const std::string& file) {
  if (image.has_band(name))
    return image.plane(std::string_view(name));
  if (image.has_extra_plane(name))
    return image.extra_plane(name);
  throw Error({.file = file, .field = name, .expected = "a band or plane of that name"},
              "no such plane");
}
}  // namespace

ImageComparison compare_images(const RadianceImage& test, const RadianceImage& reference,
                               const std::vector<std::string>& bands, const std::string& mask_plane,
                               const std::string& test_name, const std::string& reference_name) {
  if (test.width() != reference.width() || test.height() != reference.height())
    throw Error({.file = test_name,
                 .expected = std::to_string(reference.width()) + "×" +
                             std::to_string(reference.height()) + " as " + reference_name,
                 .got = std::to_string(test.width()) + "×" + std::to_string(test.height())},
                "images of different sizes");
  if (bands.empty())
    throw Error({.field = "bands", .expected = "at least one band"}, "nothing to compare");
  const std::vector<float>* mask =
      mask_plane.empty() ? nullptr : &plane_named(reference, mask_plane, reference_name);
  ImageComparison result;
  std::vector<char> use(reference.pixel_count(), 0);
  for (std::size_t p = 0; p < reference.pixel_count(); ++p) {
    const bool valid = !reference.is_invalid(p) && !test.is_invalid(p);
    use[p] = valid && (mask == nullptr || (*mask)[p] > 0.0f) ? 1 : 0;
    result.pixels += static_cast<std::size_t>(use[p]);
  }
  if (result.pixels == 0)
    throw Error({.file = reference_name, .field = mask_plane}, "no pixel to compare");
  for (const auto& band : bands) {
    const auto& t = plane_named(test, band, test_name);
    const auto& r = plane_named(reference, band, reference_name);
    double diff2 = 0, ref2 = 0, tsum = 0, rsum = 0;
    for (std::size_t p = 0; p < r.size(); ++p) {
      if (!use[p])
        continue;
      const double tv = static_cast<double>(t[p]), rv_ = static_cast<double>(r[p]);
      if (!std::isfinite(tv) || !std::isfinite(rv_))
        throw Error({.file = std::isfinite(tv) ? reference_name : test_name,
                     .field = band,
                     .expected = "finite values",
                     .got = "a non-finite pixel"},
                    "cannot compare");
      diff2 += (tv - rv_) * (tv - rv_);
      ref2 += rv_ * rv_;
      tsum += tv;
      rsum += rv_;
    }
    if (!(ref2 > 0))
      throw Error({.file = reference_name, .field = band},
                  "the reference is black: no relative error");
    const double n = static_cast<double>(result.pixels);
    result.bands.push_back({band, std::sqrt(diff2 / ref2), tsum / n, rsum / n});
    result.worst_relative_rms_error =
        std::max(result.worst_relative_rms_error, result.bands.back().relative_rms_error);
  }
  return result;
}

}  // namespace rv::image
