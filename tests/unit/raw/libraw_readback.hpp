#pragma once
// What LibRaw makes of a raw file, read the way the decoder (issue 6) will read it:
// open_file + unpack with adjust_maximum_thr = 0, so that the white level is the file's.
#include <libraw/libraw.h>

#include <array>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace rv::raw::test {

struct LibRawReadback {
  int open_result = -1;
  int unpack_result = -1;
  int error_count = -1;
  unsigned raw_width = 0, raw_height = 0;
  std::vector<std::uint16_t> raw;   // raw_width * raw_height, row-major
  std::array<unsigned, 4> black{};  // black + cblack + pattern black at the 2x2 positions
  unsigned maximum = 0;             // imgdata.color.maximum
  std::array<int, 4> colors{};      // COLOR() at the 2x2 positions, second green (3) as 1
  std::string make, model, serial;
  unsigned dng_version = 0;
  float shutter = 0, iso = 0, aperture = 0, focal_length = 0;
  std::time_t timestamp = 0;
  unsigned illuminant = 0;
  std::array<float, 9> color_matrix{};
};

inline LibRawReadback read_with_libraw(const std::filesystem::path& path) {
  auto processor = std::make_unique<LibRaw>();
  processor->imgdata.params.adjust_maximum_thr = 0.0f;
  LibRawReadback out;
  out.open_result = processor->open_file(path.c_str());
  if (out.open_result != LIBRAW_SUCCESS)
    return out;
  out.unpack_result = processor->unpack();
  if (out.unpack_result != LIBRAW_SUCCESS)
    return out;
  out.error_count = processor->error_count();
  const auto& d = processor->imgdata;
  out.raw_width = d.sizes.raw_width;
  out.raw_height = d.sizes.raw_height;
  if (d.rawdata.raw_image != nullptr) {
    const std::size_t stride = d.sizes.raw_pitch / 2;
    out.raw.resize(std::size_t{out.raw_width} * out.raw_height);
    for (std::size_t y = 0; y < out.raw_height; ++y) {
      for (std::size_t x = 0; x < out.raw_width; ++x) {
        out.raw[y * out.raw_width + x] = d.rawdata.raw_image[y * stride + x];
      }
    }
  }
  const unsigned* cblack = d.color.cblack;
  for (int i = 0; i < 4; ++i) {
    const int row = i / 2, col = i % 2;
    const int color = processor->COLOR(row, col);
    out.colors[static_cast<std::size_t>(i)] = color == 3 ? 1 : color;
    unsigned black = d.color.black + cblack[color];
    if (cblack[4] > 0 && cblack[5] > 0) {
      black += cblack[6 + static_cast<unsigned>(row) % cblack[4] * cblack[5] +
                      static_cast<unsigned>(col) % cblack[5]];
    }
    out.black[static_cast<std::size_t>(i)] = black;
  }
  out.maximum = d.color.maximum;
  out.make = d.idata.make;
  out.model = d.idata.model;
  out.serial = d.shootinginfo.BodySerial;
  out.dng_version = d.idata.dng_version;
  out.shutter = d.other.shutter;
  out.iso = d.other.iso_speed;
  out.aperture = d.other.aperture;
  out.focal_length = d.other.focal_len;
  out.timestamp = d.other.timestamp;
  out.illuminant = d.color.dng_color[0].illuminant;
  for (std::size_t i = 0; i < 9; ++i)
    out.color_matrix[i] = d.color.dng_color[0].colormatrix[i / 3][i % 3];
  return out;
}

// The time_t LibRaw derives from an EXIF "YYYY:MM:DD HH:MM:SS" (local time, as mktime).
inline std::time_t exif_local_time(const std::string& text) {
  std::tm t{};
  t.tm_year = std::stoi(text.substr(0, 4)) - 1900;
  t.tm_mon = std::stoi(text.substr(5, 2)) - 1;
  t.tm_mday = std::stoi(text.substr(8, 2));
  t.tm_hour = std::stoi(text.substr(11, 2));
  t.tm_min = std::stoi(text.substr(14, 2));
  t.tm_sec = std::stoi(text.substr(17, 2));
  t.tm_isdst = -1;
  return std::mktime(&t);
}

}  // namespace rv::raw::test
