#include "libraw_checks.hpp"

#include <iterator>
#include <vector>

#include "container_truncation.hpp"

#include <algorithm>
#include <ctime>
#include <fstream>
#include <optional>
#include <string>

#include "rv/core/error.hpp"

namespace rv::raw::detail {
namespace {

// Any raw codec spends at least one bit per 8x8 block of photosites (a block transform's DC
// code or end-of-block code, ITU-T T.81 Annex F; a lossless predictor's Huffman code, T.81
// Annex H, spends at least one bit per photosite). Stored data below 1 bit per 64 photosites
// therefore cannot hold the image: the file was cut.
constexpr double kMinBitsPerPhotosite = 1.0 / 64.0;

// Rows of zero DN at the end that count as "the data stops here" when the black level is
// above zero: a real sensor's noise around a black level B > 0 never gives a whole row of
// exact zeros, let alone two.
constexpr std::size_t kZeroTailRows = 2;

std::string bytes_text(std::uintmax_t bytes) {
  return std::to_string(bytes) + " bytes";
}

}  // namespace

void refuse(std::string_view file, std::string what) {
  throw Error({.file = std::string(file)}, std::move(what));
}

std::string printable(const char* text) {
  std::string out;
  if (text == nullptr)
    return out;
  for (const char* c = text; *c != '\0'; ++c) {
    const auto byte = static_cast<unsigned char>(*c);
    out.push_back(byte >= 0x20 && byte < 0x7F ? *c : '?');
  }
  while (!out.empty() && out.back() == ' ')
    out.pop_back();
  return out;
}

void check_file_size(std::uintmax_t bytes, std::string_view file, const DecodeLimits& limits) {
  if (bytes > limits.max_file_bytes) {
    refuse(file, "file too large: " + bytes_text(bytes) + ", the limit is " +
                     bytes_text(limits.max_file_bytes));
  }
}

bool starts_like_jpeg(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[3] = {};
  if (!in.read(head, 3))
    return false;
  return static_cast<unsigned char>(head[0]) == 0xFF &&
         static_cast<unsigned char>(head[1]) == 0xD8 && static_cast<unsigned char>(head[2]) == 0xFF;
}

void check_opened_layout(LibRaw& processor, std::string_view file, const DecodeLimits& limits) {
  const auto& d = processor.imgdata;
  if (d.idata.raw_count == 0 || d.sizes.raw_width == 0 || d.sizes.raw_height == 0) {
    refuse(file, "holds no raw image (only a preview or thumbnail)");
  }
  const std::size_t pixels = std::size_t{d.sizes.raw_width} * d.sizes.raw_height;
  if (pixels > limits.max_pixels) {
    refuse(file, "raw image too large: " + std::to_string(d.sizes.raw_width) + " x " +
                     std::to_string(d.sizes.raw_height) + " photosites, the limit is " +
                     std::to_string(limits.max_pixels));
  }
  if (d.sizes.width < 2 || d.sizes.height < 2 ||
      std::size_t{d.sizes.left_margin} + d.sizes.width > d.sizes.raw_width ||
      std::size_t{d.sizes.top_margin} + d.sizes.height > d.sizes.raw_height) {
    refuse(file,
           "damaged metadata: visible area " + std::to_string(d.sizes.width) + " x " +
               std::to_string(d.sizes.height) + " at (" + std::to_string(d.sizes.left_margin) +
               ", " + std::to_string(d.sizes.top_margin) + ") does not fit the raw frame " +
               std::to_string(d.sizes.raw_width) + " x " + std::to_string(d.sizes.raw_height));
  }
  const std::string unsupported = "unsupported sensor layout: ";
  const std::string only = "; RenderView decodes 2x2 Bayer RGB mosaics only";
  if (d.idata.is_foveon != 0)
    refuse(file, unsupported + "Foveon (three layers per photosite)" + only);
  if (d.idata.filters == 0) {
    refuse(file, unsupported + "no colour filter array (" + std::to_string(d.idata.colors) +
                     " samples per pixel: a linear or monochrome image)" + only);
  }
  if (d.idata.filters == 9)
    refuse(file, unsupported + "Fujifilm X-Trans 6x6 CFA" + only);
  if (d.idata.filters < 1000) {
    refuse(file, unsupported + "a CFA that repeats over more than 2x2 photosites" + only);
  }
  if (processor.get_internal_data_pointer()->internal_output_params.fuji_width != 0) {
    refuse(file, unsupported + "Fujifilm SuperCCD (photosites on a 45-degree grid)" + only);
  }
  if (d.idata.colors != 3) {
    refuse(file, unsupported + std::to_string(d.idata.colors) + " filter colours ('" +
                     printable(d.idata.cdesc) + "')" + only);
  }
  // LibRaw's filters word describes 8 rows x 2 columns; a Bayer mosaic repeats every 2 rows.
  for (int row = 2; row < 8; ++row) {
    for (int col = 0; col < 2; ++col) {
      if (processor.FC(row, col) != processor.FC(row % 2, col)) {
        refuse(file, unsupported + "a CFA that repeats over more than 2 rows" + only);
      }
    }
  }
}

void check_unpacked_data(LibRaw& processor, const DataErrorCounter& errors, std::string_view file,
                         std::uintmax_t file_bytes) {
  const auto& d = processor.imgdata;
  if (errors.count > 0 || processor.error_count() > 0) {
    const std::size_t count = std::max<std::size_t>(
        errors.count, static_cast<std::size_t>(std::max(processor.error_count(), 0)));
    refuse(file, "damaged or truncated raw data: LibRaw reported " + std::to_string(count) +
                     " data error(s)" +
                     (errors.first_offset >= 0
                          ? ", the first at byte " + std::to_string(errors.first_offset)
                          : std::string()));
  }
  if (d.rawdata.raw_image == nullptr) {
    refuse(file, "unsupported sensor layout: LibRaw unpacked " +
                     std::string(d.rawdata.color3_image != nullptr ? "3" : "4") +
                     " samples per pixel, not a Bayer mosaic");
  }
  const std::size_t pixels = std::size_t{d.sizes.raw_width} * d.sizes.raw_height;
  const auto& unpacker = processor.get_internal_data_pointer()->unpacker_data;
  const auto offset = static_cast<std::uintmax_t>(std::max<INT64>(unpacker.data_offset, 0));
  if (offset >= file_bytes) {
    refuse(file, "truncated: the raw data should start at byte " + std::to_string(offset) +
                     " but the file has " + bytes_text(file_bytes));
  }
  std::uintmax_t stored = file_bytes - offset;
  if (unpacker.data_size > 0) {
    if (offset + unpacker.data_size > file_bytes) {
      refuse(file, "truncated: the raw data runs to byte " +
                       std::to_string(offset + unpacker.data_size) + " but the file has " +
                       bytes_text(file_bytes));
    }
    stored = unpacker.data_size;
  }
  libraw_decoder_info_t decoder{};
  processor.get_decoder_info(&decoder);
  if ((decoder.decoder_flags & LIBRAW_DECODER_FLATDATA) != 0 && unpacker.tiff_bps > 0) {
    const std::uintmax_t needed = pixels * unpacker.tiff_bps / 8;
    if (stored < needed) {
      refuse(file, "truncated: uncompressed raw data needs " + bytes_text(needed) +
                       " but the file holds " + bytes_text(stored));
    }
  }
  if (static_cast<double>(stored) * 8.0 < static_cast<double>(pixels) * kMinBitsPerPhotosite) {
    refuse(file, "truncated: the raw data is " + bytes_text(stored) + " for " +
                     std::to_string(d.sizes.raw_width) + " x " +
                     std::to_string(d.sizes.raw_height) +
                     " photosites, less than any raw codec needs (1 bit per 64 photosites)");
  }
  const auto blacks = block_black_levels(processor, file);
  if (*std::min_element(blacks.begin(), blacks.end()) > 0) {
    const std::size_t stride = d.sizes.raw_pitch / 2;
    std::size_t zero_rows = 0;
    for (std::size_t row = d.sizes.raw_height; row-- > 0;) {
      const std::uint16_t* line = d.rawdata.raw_image + row * stride;
      if (!std::all_of(line, line + d.sizes.raw_width, [](std::uint16_t v) { return v == 0; })) {
        break;
      }
      ++zero_rows;
    }
    if (zero_rows >= kZeroTailRows) {
      refuse(file, "truncated: the last " + std::to_string(zero_rows) + " of " +
                       std::to_string(d.sizes.raw_height) +
                       " raw rows are all 0, below the black level " +
                       std::to_string(*std::min_element(blacks.begin(), blacks.end())) +
                       ": the image data stops early");
    }
  }
}

CfaPattern visible_cfa(LibRaw& processor, std::string_view file) {
  std::array<int, 4> colors{};
  for (int i = 0; i < 4; ++i) {
    const int color = processor.COLOR(i / 2, i % 2);
    colors[static_cast<std::size_t>(i)] = color == 3 ? kCfaGreen : color;  // LibRaw: G2 = 3
  }
  for (const CfaPattern p :
       {CfaPattern::rggb, CfaPattern::bggr, CfaPattern::grbg, CfaPattern::gbrg}) {
    if (cfa_block_colors(p) == colors)
      return p;
  }
  refuse(file, "unsupported sensor layout: 2x2 block colours " + std::to_string(colors[0]) +
                   std::to_string(colors[1]) + std::to_string(colors[2]) +
                   std::to_string(colors[3]) + " (0 R, 1 G, 2 B) are not a Bayer pattern");
}

std::array<std::uint16_t, 4> block_black_levels(LibRaw& processor, std::string_view file) {
  const auto& c = processor.imgdata.color;
  const unsigned pattern_rows = c.cblack[4];
  const unsigned pattern_cols = c.cblack[5];
  const bool has_pattern = pattern_rows > 0 && pattern_cols > 0;
  if (has_pattern && pattern_rows * pattern_cols > LIBRAW_CBLACK_SIZE - 6) {
    refuse(file, "damaged metadata: black level pattern " + std::to_string(pattern_rows) + " x " +
                     std::to_string(pattern_cols) + " too large");
  }
  auto pattern_at = [&](unsigned row, unsigned col) -> unsigned {
    if (!has_pattern)
      return 0;
    return c.cblack[6 + row % pattern_rows * pattern_cols + col % pattern_cols];
  };
  std::array<std::uint16_t, 4> out{};
  for (unsigned i = 0; i < 4; ++i) {
    const unsigned row = i / 2;
    const unsigned col = i % 2;
    const int color = processor.COLOR(static_cast<int>(row), static_cast<int>(col));
    const unsigned colour_black = color >= 0 && color < 4 ? c.cblack[color] : 0;
    const unsigned long long black =
        static_cast<unsigned long long>(c.black) + colour_black + pattern_at(row, col);
    // A pattern must be the same at every position with the same place in the 2x2 block.
    if (has_pattern) {
      for (unsigned r = row; r < 2 * pattern_rows; r += 2) {
        for (unsigned k = col; k < 2 * pattern_cols; k += 2) {
          if (pattern_at(r, k) != pattern_at(row, col)) {
            refuse(file, "unsupported black level pattern " + std::to_string(pattern_rows) + " x " +
                             std::to_string(pattern_cols) +
                             " that does not repeat every 2x2 photosites");
          }
        }
      }
    }
    if (black > 65535) {
      refuse(file, "damaged metadata: black level " + std::to_string(black) + " beyond 16 bits");
    }
    out[i] = static_cast<std::uint16_t>(black);
  }
  return out;
}

std::string open_failure(int code, bool looks_like_jpeg, std::span<const std::uint8_t> bytes) {
  if (code == LIBRAW_FILE_UNSUPPORTED || code == LIBRAW_IO_ERROR) {
    if (const auto truncated = truncation_diagnosis(bytes))
      return *truncated + " (LibRaw open: " + libraw_strerror(code) + ", code " +
             std::to_string(code) + ")";
  }
  return libraw_failure("open", code, looks_like_jpeg);
}

std::string open_failure(int code, bool looks_like_jpeg, const std::filesystem::path& path) {
  std::vector<std::uint8_t> bytes;
  if (code == LIBRAW_FILE_UNSUPPORTED || code == LIBRAW_IO_ERROR) {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return open_failure(code, looks_like_jpeg, std::span<const std::uint8_t>(bytes));
}

std::string libraw_failure(const char* step, int code, bool looks_like_jpeg) {
  std::string reason;
  switch (code) {
    case LIBRAW_FILE_UNSUPPORTED:
      reason = looks_like_jpeg
                   ? "is a JPEG image (it starts with the JPEG marker FF D8), not a raw file: it "
                     "holds no raw sensor data"
                   : "not a raw file LibRaw can decode (unsupported format, or no raw sensor "
                     "data in it)";
      break;
    case LIBRAW_IO_ERROR:
      reason = "read error: the file is cut short or unreadable";
      break;
    case LIBRAW_DATA_ERROR:
      reason = "damaged raw data";
      break;
    case LIBRAW_UNSUFFICIENT_MEMORY:
    case LIBRAW_TOO_BIG:
    case LIBRAW_MEMPOOL_OVERFLOW:
      reason = "raw image too large for LibRaw's memory limit";
      break;
    case LIBRAW_REQUEST_FOR_NONEXISTENT_IMAGE:
      reason = "holds no raw image";
      break;
    default:
      reason = "LibRaw cannot decode it";
      break;
  }
  return reason + " (LibRaw " + step + ": " + libraw_strerror(code) + ", code " +
         std::to_string(code) + ")";
}

// The camera clock as "YYYY-MM-DDTHH:MM:SS". LibRaw turns the recorded local time into a
// time_t with mktime (docs/formats/dng.md); localtime_r turns it back.
std::optional<std::string> camera_clock(std::time_t timestamp) {
  if (timestamp <= 0)
    return std::nullopt;
  std::tm local{};
  if (localtime_r(&timestamp, &local) == nullptr)
    return std::nullopt;
  char text[32];
  if (std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &local) == 0)
    return std::nullopt;
  return std::string(text);
}

}  // namespace rv::raw::detail
