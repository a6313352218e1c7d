// Benchmark helper for tools/bench/decode_bench.sh (not a test):
//   rv_raw_decode_bench write OUT.dng WIDTH HEIGHT   a 12-bit DNG like the virtual rig's
//   rv_raw_decode_bench libraw FILE   seconds for LibRaw's own open_file + unpack
//                                     (adjust_maximum_thr = 0), one decode in this process
//   rv_raw_decode_bench rv FILE       seconds for rv::raw::decode_raw_file (the same LibRaw
//                                     calls plus every check and the copy of the visible area)
//   rv_raw_decode_bench isolated FILE the same in a child process (decode_raw_file_isolated,
//                                     as every rview command decodes)
#include <libraw/libraw.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/raw/dng_writer.hpp"
#include "rv/raw/isolated_decode.hpp"
#include "rv/raw/raw_decoder.hpp"

namespace {

int write_mode(const std::string& out, std::size_t width, std::size_t height) {
  rv::raw::RawMosaic mosaic{.width = width,
                            .height = height,
                            .cfa = rv::raw::CfaPattern::rggb,
                            .dn = std::vector<std::uint16_t>(width * height),
                            .black_level_dn = 256,
                            .white_level_dn = 4095,
                            .bits_per_sample = 12};
  std::mt19937 random(20260101);
  std::normal_distribution<double> noise(0.0, 12.0);
  for (std::size_t y = 0; y < height; ++y) {
    for (std::size_t x = 0; x < width; ++x) {
      const double signal = 256.0 + 3000.0 * static_cast<double>(x) / static_cast<double>(width);
      const double value = std::clamp(signal + noise(random), 0.0, 4095.0);
      mosaic.dn[mosaic.index(x, y)] = static_cast<std::uint16_t>(value);
    }
  }
  rv::raw::DngMetadata metadata;
  metadata.make = "RenderView";
  metadata.model = "Virtual bench";
  metadata.datetime_original = "2026:01:01 12:00:00";
  rv::raw::write_dng(out, mosaic, metadata);
  return 0;
}

// One decode in a fresh process, so that neither side inherits the other's heap (a freed
// 24 MB buffer that glibc hands to the next decode, already paged in): prints seconds.
int time_mode(const std::string& which, const std::string& file) {
  const auto start = std::chrono::steady_clock::now();
  if (which == "libraw") {
    auto processor = std::make_unique<LibRaw>();
    processor->imgdata.params.adjust_maximum_thr = 0.0F;
    if (processor->open_file(file.c_str()) != LIBRAW_SUCCESS || processor->unpack() != 0) {
      std::cerr << file << ": LibRaw cannot decode it\n";
      return 1;
    }
  } else if (which == "isolated") {
    const auto decoded = rv::raw::decode_raw_file_isolated(file);
    if (decoded.mosaic.dn.empty())
      return 1;
  } else {
    const auto decoded = rv::raw::decode_raw_file(file);
    if (decoded.mosaic.dn.empty())
      return 1;
  }
  std::printf("%.9f\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.size() == 4 && args[0] == "write") {
      return write_mode(args[1], std::stoul(args[2]), std::stoul(args[3]));
    }
    if (args.size() == 2 && (args[0] == "libraw" || args[0] == "rv" || args[0] == "isolated")) {
      return time_mode(args[0], args[1]);
    }
    std::cerr << "usage: rv_raw_decode_bench write OUT.dng WIDTH HEIGHT | libraw FILE | rv FILE | "
                 "isolated FILE\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "rv_raw_decode_bench: " << error.what() << '\n';
    return 1;
  }
}
