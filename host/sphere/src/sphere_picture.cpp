#include "rv/sphere/sphere_picture.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/sphere/sphere_map.hpp"

namespace rv::sphere {
namespace {

// IEC 61966-2-1 sRGB transfer function on [0, 1].
double srgb(double v) {
  v = std::clamp(v, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

}  // namespace

PictureResult write_sphere_picture(const std::filesystem::path& path,
                                   const image::RadianceImage& map, const std::string& name,
                                   const PictureOptions& options) {
  const LatLongGrid grid = check_sphere_map(map, name);
  std::vector<std::size_t> shown;  // red, green, blue band indices
  if (map.has_band("R") && map.has_band("G") && map.has_band("B"))
    shown = {map.band_index("R"), map.band_index("G"), map.band_index("B")};
  else
    shown = {0, 0, 0};
  const std::vector<float>& key = map.plane(shown[1]);
  const auto& prov = map.extra_plane(kProvenancePlane);
  double exposure = 1.0;
  if (options.exposure) {
    if (!(std::isfinite(*options.exposure) && *options.exposure > 0.0))
      throw Error({.field = "exposure",
                   .expected = "a finite number > 0",
                   .got = std::to_string(*options.exposure)},
                  "invalid picture option");
    exposure = *options.exposure;
  } else {
    std::vector<float> valid;
    for (std::size_t i = 0; i < key.size(); ++i)
      if (prov[i] != 0.0F && key[i] > 0.0F)
        valid.push_back(key[i]);
    if (!valid.empty()) {
      const auto k = static_cast<std::size_t>(0.99 * static_cast<double>(valid.size() - 1));
      std::nth_element(valid.begin(), valid.begin() + static_cast<std::ptrdiff_t>(k), valid.end());
      if (valid[k] > 0.0F)
        exposure = 0.9 / static_cast<double>(valid[k]);
    }
  }
  const std::size_t w = grid.width(), h = grid.height();
  cv::Mat img(static_cast<int>(h), static_cast<int>(w), CV_8UC3);
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const std::size_t i = y * w + x;
      double rgb[3];
      for (std::size_t c = 0; c < 3; ++c)
        rgb[c] = srgb(static_cast<double>(map.plane(shown[c])[i]) * exposure);
      if (options.overlay) {
        const auto p = static_cast<Provenance>(static_cast<std::uint8_t>(prov[i]));
        const auto tint = [&](double r, double g, double b, double a) {
          rgb[0] = (1 - a) * rgb[0] + a * r;
          rgb[1] = (1 - a) * rgb[1] + a * g;
          rgb[2] = (1 - a) * rgb[2] + a * b;
        };
        if (p == Provenance::invalid)
          map.is_saturated(i) ? tint(0.9, 0.1, 0.9, 1.0) : tint(0.35, 0.0, 0.0, 1.0);
        else if (p == Provenance::sun_model)
          tint(1.0, 0.9, 0.0, 0.5);
        else if (p == Provenance::filled)
          tint(0.2, 0.4, 1.0, 0.35);
        if (y == h / 2)
          tint(0.5, 0.5, 0.5, 0.6);
      }
      cv::Vec3b& px = img.at<cv::Vec3b>(static_cast<int>(y), static_cast<int>(x));
      for (int c = 0; c < 3; ++c)  // OpenCV stores blue, green, red
        px[2 - c] = static_cast<std::uint8_t>(std::lround(255.0 * rgb[c]));
    }
  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", img, png))
    throw Error({.file = path.string(), .expected = "a PNG"}, "cannot encode the sphere picture");
  write_file_atomically(path,
                        std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  return {exposure, w, h};
}

}  // namespace rv::sphere
