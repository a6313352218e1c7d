#include "grey_image.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "rv/core/error.hpp"

#include "rv/raw/isolated_decode.hpp"

namespace rv::calib::mirror {
namespace {

bool is_raw_file(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".dng" || ext == ".crw" || ext == ".nef" || ext == ".cr2" || ext == ".arw" ||
         ext == ".raf" || ext == ".orf";
}

// A raw frame as a full-resolution 8-bit grey image for the corner detectors: the CFA mosaic
// above black with each of the four channels scaled so that its 99th percentile (the board's
// white) maps to 230. A chessboard is grey, so equalising the channels removes the Bayer
// pattern without demosaicing, and the corners keep the frame's own pixel coordinates (the
// calibration must be in the frame's pixels, which a half-size preview is not).
cv::Mat grey_from_raw(const std::filesystem::path& file) {
  const raw::DecodedRaw decoded = raw::decode_raw_file_isolated(file);
  const raw::RawMosaic& m = decoded.mosaic;
  std::array<float, 4> white{};
  for (std::size_t k = 0; k < 4; ++k) {
    std::vector<float> v;
    v.reserve(m.pixel_count() / 4);
    for (std::size_t y = k / 2; y < m.height; y += 2)
      for (std::size_t x = k % 2; x < m.width; x += 2)
        v.push_back(static_cast<float>(m.at(x, y)) - static_cast<float>(m.black_level_dn));
    const auto q = static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + q, v.end());
    white[k] = std::max(1.0F, v[static_cast<std::size_t>(q)]);
  }
  cv::Mat grey(static_cast<int>(m.height), static_cast<int>(m.width), CV_8UC1);
  for (std::size_t y = 0; y < m.height; ++y)
    for (std::size_t x = 0; x < m.width; ++x) {
      const float v = (static_cast<float>(m.at(x, y)) - static_cast<float>(m.black_level_dn)) *
                      230.0F / white[(y % 2) * 2 + x % 2];
      grey.at<std::uint8_t>(static_cast<int>(y), static_cast<int>(x)) =
          static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  return grey;
}

// Why a JPEG stream is incomplete, walking its markers (ITU-T T.81 Annex B: segments with a
// two-byte length, entropy-coded data after SOS ended by the next marker that is neither a
// stuffed FF 00 nor a restart FF D0–D7) to its end-of-image marker FF D9. libjpeg pads a cut
// file with grey and only warns on stderr, so a cut view would otherwise be used (or fail as
// "no chessboard") without a word about the file.
std::optional<std::string> jpeg_problem(const std::vector<std::uint8_t>& b) {
  const std::size_t n = b.size();
  std::size_t pos = 2;
  while (pos + 1 < n) {
    if (b[pos] != 0xFF)
      return "damaged: expected a JPEG marker at byte " + std::to_string(pos);
    while (pos + 1 < n && b[pos + 1] == 0xFF)
      ++pos;  // fill bytes
    if (pos + 1 >= n)
      break;
    const std::uint8_t marker = b[pos + 1];
    if (marker == 0xD9)
      return std::nullopt;  // end of image
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {
      pos += 2;
      continue;
    }
    if (pos + 4 > n)
      break;
    const std::size_t length = (static_cast<std::size_t>(b[pos + 2]) << 8) | b[pos + 3];
    if (pos + 2 + length > n)
      return "truncated: the JPEG segment at byte " + std::to_string(pos) + " needs " +
             std::to_string(length) + " bytes, the file ends after " + std::to_string(n - pos - 2);
    pos += 2 + length;
    if (marker != 0xDA)
      continue;
    // Entropy-coded data up to the next real marker.
    while (pos + 1 < n &&
           !(b[pos] == 0xFF && b[pos + 1] != 0x00 && !(b[pos + 1] >= 0xD0 && b[pos + 1] <= 0xD7)))
      ++pos;
  }
  return "truncated: the JPEG image data ends at byte " + std::to_string(n) +
         " without its end-of-image marker (FF D9): the file was cut short";
}

// PNG (ISO/IEC 15948 §5.3): chunks of length, type, data and CRC, the last one IEND.
std::optional<std::string> png_problem(const std::vector<std::uint8_t>& b) {
  std::size_t pos = 8;
  while (pos + 8 <= b.size()) {
    const std::size_t length = (static_cast<std::size_t>(b[pos]) << 24) |
                               (static_cast<std::size_t>(b[pos + 1]) << 16) |
                               (static_cast<std::size_t>(b[pos + 2]) << 8) | b[pos + 3];
    const bool end = std::memcmp(b.data() + pos + 4, "IEND", 4) == 0;
    if (pos + 12 + length > b.size())
      break;
    if (end)
      return std::nullopt;
    pos += 12 + length;
  }
  return "truncated: the PNG file ends at byte " + std::to_string(b.size()) +
         " before its IEND chunk: the file was cut short";
}

}  // namespace

cv::Mat read_grey_image(const std::filesystem::path& file) {
  if (is_raw_file(file))
    return grey_from_raw(file);
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw Error({.file = file.string(), .expected = "a readable image file", .got = "cannot open"},
                "cannot read image");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  std::optional<std::string> problem;
  if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF)
    problem = jpeg_problem(bytes);
  else if (bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0)
    problem = png_problem(bytes);
  if (problem)
    throw Error({.file = file.string(), .expected = "a whole image file", .got = *problem},
                "cannot read image");
  return cv::imdecode(bytes, cv::IMREAD_GRAYSCALE);
}

}  // namespace rv::calib::mirror
