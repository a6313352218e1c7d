#pragma once
// Shared pieces of the raw tests: a fresh directory per test, a mosaic with a known pattern,
// typical metadata, and a capture of what the process writes to stderr.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <system_error>
#include <vector>

#include "rv/raw/dng_writer.hpp"
#include "rv/raw/raw_mosaic.hpp"
#include "scratch_dir.hpp"

namespace rv::raw::test {

using rv::test::TempDir;  // tests/support/scratch_dir.hpp

using rv::test::entries;  // the names in a directory, sorted

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Row 0 a ramp over the whole ADC range, row 1 zeros, row 2 the white level, row 3 the
// ADC maximum (above the white level when white < max), the rest uniform random DNs from a
// fixed seed.
inline RawMosaic make_test_mosaic(std::size_t width, std::size_t height, CfaPattern cfa,
                                  int bits = 12, std::uint16_t black = 256,
                                  std::uint16_t white = 3900, unsigned seed = 1234) {
  RawMosaic mosaic{.width = width,
                   .height = height,
                   .cfa = cfa,
                   .dn = std::vector<std::uint16_t>(width * height),
                   .black_level_dn = black,
                   .white_level_dn = white,
                   .bits_per_sample = bits};
  const std::uint32_t max = mosaic.max_dn();
  std::mt19937 random(seed);
  std::uniform_int_distribution<std::uint32_t> any_dn(0, max);
  for (std::size_t y = 0; y < height; ++y) {
    for (std::size_t x = 0; x < width; ++x) {
      std::uint32_t value = 0;
      if (y == 0)
        value = static_cast<std::uint32_t>(x * max / (width - 1));
      else if (y == 1)
        value = 0;
      else if (y == 2)
        value = white;
      else if (y == 3)
        value = max;
      else
        value = any_dn(random);
      mosaic.dn[mosaic.index(x, y)] = static_cast<std::uint16_t>(value);
    }
  }
  return mosaic;
}

inline DngMetadata make_test_metadata() {
  DngMetadata metadata;
  metadata.make = "RenderView";
  metadata.model = "Virtual D100";
  metadata.serial = "SIM-0042";
  metadata.exposure_time_s = 1.0 / 250.0;
  metadata.iso = 200;
  metadata.f_number = 5.6;
  metadata.focal_length_mm = 10.5;
  metadata.datetime_original = "2024:06:21 12:34:56";
  metadata.software = "RenderView test";
  return metadata;
}

// Sends fd 2 to a temporary file while alive; text() says what was written.
class StderrCapture {
 public:
  explicit StderrCapture(std::filesystem::path file) : file_(std::move(file)) {
    std::fflush(stderr);
    saved_ = ::dup(2);
    const int fd = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    ::close(fd);
  }
  ~StderrCapture() { restore(); }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  std::string text() {
    restore();
    return read_text(file_);
  }

 private:
  void restore() {
    if (saved_ < 0)
      return;
    std::fflush(stderr);
    ::dup2(saved_, 2);
    ::close(saved_);
    saved_ = -1;
  }
  std::filesystem::path file_;
  int saved_ = -1;
};

}  // namespace rv::raw::test
