#pragma once
// The checks between LibRaw's calls that turn "LibRaw returned success" into "the file is a
// whole Bayer raw": each failure is one rv::Error naming the file. Private to rv_raw; the
// rules are listed in docs/reference/raw-decoding.md.
#include <libraw/libraw.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "rv/raw/raw_decoder.hpp"

namespace rv::raw::detail {

// Counts LibRaw's data-error callbacks (set_dataerror_handler): LibRaw calls it for every
// damaged or missing piece of image data and carries on.
struct DataErrorCounter {
  std::size_t count = 0;
  long long first_offset = -1;  // byte offset LibRaw reported first
};

[[noreturn]] void refuse(std::string_view file, std::string what);

// "not a raw file LibRaw can decode (... LibRaw open: <libraw_strerror>, code N)" for a
// failed LibRaw step; a JPEG is named as such.
std::string libraw_failure(const char* step, int code, bool looks_like_jpeg);

// The message for a failed LibRaw open: "truncated: …" when the file's TIFF or CIFF structure
// runs past its end (container_truncation.hpp), else libraw_failure("open", …).
std::string open_failure(int code, bool looks_like_jpeg, std::span<const std::uint8_t> bytes);
std::string open_failure(int code, bool looks_like_jpeg, const std::filesystem::path& path);

// The camera clock as "YYYY-MM-DDTHH:MM:SS" from LibRaw's timestamp; none when unrecorded.
std::optional<std::string> camera_clock(std::time_t timestamp);

// Printable ASCII of a C string from the file (anything else becomes '?'), trailing blanks
// removed: LibRaw copies maker strings byte for byte.
std::string printable(const char* text);

void check_file_size(std::uintmax_t bytes, std::string_view file, const DecodeLimits& limits);
bool starts_like_jpeg(const std::filesystem::path& path);

// After open: a raw image exists, fits the limits, and is a 2x2 Bayer RGB mosaic.
void check_opened_layout(LibRaw& processor, std::string_view file, const DecodeLimits& limits);

// After unpack: no data errors, a Bayer raw buffer, enough stored data for the photosites,
// and no long run of zero rows at the end where the black level is above zero.
void check_unpacked_data(LibRaw& processor, const DataErrorCounter& errors, std::string_view file,
                         std::uintmax_t file_bytes);

// The CFA pattern of the visible area's top-left 2x2 block.
CfaPattern visible_cfa(LibRaw& processor, std::string_view file);

// black + cblack[colour] + the cblack[6...] pattern at the four block positions, row by row.
std::array<std::uint16_t, 4> block_black_levels(LibRaw& processor, std::string_view file);

}  // namespace rv::raw::detail
