#pragma once
// Decodes a camera raw file (NEF, CRW, DNG, KDC, ... anything LibRaw 0.20 reads) into the
// Bayer mosaic of its visible area and the metadata a radiometric calibration needs. Nothing
// is processed: no black subtraction, no white balance, no scaling; the DNs are the file's.
//
// Damaged files are refused rather than decoded silently (LibRaw returns success on many of
// them). Every refusal is one rv::Error whose context names the file. What is checked, and
// how the messages read: docs/reference/raw-decoding.md.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/raw/raw_mosaic.hpp"

namespace rv::raw {

// Resource caps, checked before LibRaw allocates anything large.
struct DecodeLimits {
  std::uintmax_t max_file_bytes = std::uintmax_t{1} << 30;  // 1 GiB
  std::size_t max_pixels = 250'000'000;                     // raw photosites, margins included
};

struct RawMetadata {
  std::string make{};  // LibRaw's normalised make ("Nikon", "Canon", ...)
  std::string model{};
  std::string serial{};  // body serial number; empty when the file has none
  // Nominal settings as recorded; 0 when the file does not record them.
  double exposure_s = 0;
  double iso = 0;
  double aperture_f = 0;
  double focal_length_mm = 0;  // EXIF FocalLength; 0 when the file gives none
  // The camera clock, "YYYY-MM-DDTHH:MM:SS" without a UTC offset: EXIF (before 2.31) and
  // maker notes record no time zone. Empty when the file records no time.
  std::optional<std::string> timestamp_camera_clock{};
  std::uint16_t white_level_dn = 0;  // LibRaw color.maximum with adjust_maximum_thr = 0
  // Black level at the four positions of the top-left 2x2 block of the visible area, row by
  // row {(0,0), (1,0), (0,1), (1,1)}: black + cblack[colour] + the cblack[6...] pattern.
  std::array<std::uint16_t, 4> black_level_dn{};
  CfaPattern cfa = CfaPattern::rggb;  // of the visible area's top-left 2x2 block
  // Significant bits: the smallest b with 2^b - 1 >= the white level and every DN.
  int bits_per_sample = 0;
  int container_bits = 0;  // LibRaw's raw_bps (bits per stored sample)
  std::size_t width = 0;   // visible area as LibRaw reports it (may be odd)
  std::size_t height = 0;
  std::size_t left_margin = 0;  // visible area's offset inside the raw frame
  std::size_t top_margin = 0;
  std::size_t raw_width = 0;  // whole raw frame, masked margins included
  std::size_t raw_height = 0;
  std::string decoder{};  // LibRaw's unpack function, e.g. "lossless_dng_load_raw()"
};

struct DecodedRaw {
  // The visible area cropped to whole 2x2 blocks (an odd last row or column is dropped).
  // black_level_dn is the smallest of metadata.black_level_dn, white_level_dn and
  // bits_per_sample are the metadata's.
  RawMosaic mosaic{};
  RawMetadata metadata{};
  std::size_t data_error_count = 0;  // LibRaw data errors (always 0: any error is refused)
  // A photosite is saturated where its DN reaches the file's true white level. No mask is
  // stored: it would be a second 12 MB buffer per 12-MP frame, derived from the DNs alone
  // (tools/bench/decode_bench.sh), and every consumer tests DN >= white_level_dn itself.
  bool saturated(std::size_t index) const noexcept {
    return mosaic.dn[index] >= metadata.white_level_dn;
  }
};

// Decodes a file. rv::Error naming the file when it is missing, too large, not a raw file,
// holds no raw mosaic (a JPEG, a thumbnail only), is damaged or cut short, or holds a sensor
// layout other than a 2x2 Bayer RGB mosaic.
DecodedRaw decode_raw_file(const std::filesystem::path& path, const DecodeLimits& limits = {});

// The same from memory (LibRaw open_buffer): `name` is what errors report as the file.
DecodedRaw decode_raw_buffer(std::span<const std::uint8_t> bytes, std::string_view name,
                             const DecodeLimits& limits = {});

// Everything in the metadata, for EXR attributes and --json output.
nlohmann::json raw_metadata_to_json(const RawMetadata& metadata);

}  // namespace rv::raw
