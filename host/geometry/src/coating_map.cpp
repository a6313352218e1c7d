// Coating index maps (rv/geometry/coating_map.hpp).
#include "rv/geometry/coating_map.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"

namespace rv::geometry {
namespace {

[[noreturn]] void fail(const std::filesystem::path& png, const std::string& field,
                       const std::string& expected, const std::string& got,
                       const std::string& what) {
  throw rv::Error(
      rv::ErrorContext{.file = png.string(), .field = field, .expected = expected, .got = got},
      what);
}

// Texel index along one axis for a wrapped coordinate: floor(frac(c) * n), clamped because
// frac of a tiny negative number rounds to 1.0f.
std::size_t wrap_index(float c, std::size_t n) {
  if (!std::isfinite(c))
    c = 0.0F;
  const double f = static_cast<double>(c) - std::floor(static_cast<double>(c));
  const auto i = static_cast<std::size_t>(f * static_cast<double>(n));
  return i < n ? i : n - 1;
}

}  // namespace

CoatingMap::CoatingMap(std::size_t width, std::size_t height, std::vector<std::uint8_t> texels)
    : width_(width), height_(height), texels_(std::move(texels)) {
  if (width == 0 || height == 0 || texels_.size() != width * height)
    throw rv::Error(rv::ErrorContext{.field = "coating map",
                                     .expected = "width * height texels, both > 0",
                                     .got = std::to_string(width) + " x " + std::to_string(height) +
                                            " with " + std::to_string(texels_.size()) + " texels"},
                    "inconsistent coating map size");
}

CoatingMap CoatingMap::load(const std::filesystem::path& png, std::size_t max_index) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(png, ec))
    fail(png, "", "an existing PNG file", "no such file", "cannot read the coating map");
  // IMREAD_UNCHANGED keeps the channel count and depth, so colour and 16-bit files are seen
  // (and refused) instead of being silently converted to grey.
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
  if (image.empty())
    fail(png, "", "a readable PNG", "unreadable or not an image", "cannot read the coating map");
  if (image.channels() != 1)
    fail(png, "channels", "1 (an 8-bit grey PNG of coating indices)",
         std::to_string(image.channels()), "the coating map is a colour image");
  if (image.depth() != CV_8U)
    fail(png, "depth", "8 bits", "another depth (16-bit or float)", "the coating map is not 8-bit");
  const auto w = static_cast<std::size_t>(image.cols);
  const auto h = static_cast<std::size_t>(image.rows);
  std::vector<std::uint8_t> texels(w * h);
  for (std::size_t r = 0; r < h; ++r) {
    const auto* row = image.ptr<std::uint8_t>(static_cast<int>(r));
    for (std::size_t c = 0; c < w; ++c) {
      if (row[c] >= max_index)
        throw rv::Error(rv::ErrorContext{.file = png.string(),
                                         .field = "texel (column " + std::to_string(c) + ", row " +
                                                  std::to_string(r) + ")",
                                         .expected = "an index below " + std::to_string(max_index) +
                                                     " (the number of coatings listed)",
                                         .got = std::to_string(row[c])},
                        "coating index out of range");
      texels[r * w + c] = row[c];
    }
  }
  return CoatingMap(w, h, std::move(texels));
}

std::uint8_t CoatingMap::index_at(float s, float t) const noexcept {
  const std::size_t col = wrap_index(s, width_);
  // t = 0 is the bottom row of the image (OBJ / OpenGL texture space); rows are stored top first.
  const std::size_t row = height_ - 1 - wrap_index(t, height_);
  return texels_[row * width_ + col];
}

void CoatingMap::write_png(const std::filesystem::path& png) const {
  const cv::Mat image(static_cast<int>(height_), static_cast<int>(width_), CV_8UC1,
                      const_cast<std::uint8_t*>(texels_.data()));
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes))
    fail(png, "", "a PNG encoding", "OpenCV refused", "cannot encode the coating map");
  write_file_atomically(
      png, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

std::vector<double> CoatingMap::index_fractions() const {
  std::vector<double> counts(256, 0.0);
  for (const std::uint8_t v : texels_)
    counts[v] += 1.0;
  for (double& c : counts)
    c /= static_cast<double>(texels_.size());
  return counts;
}

}  // namespace rv::geometry
