#include "rv/raw/raw_mosaic.hpp"

#include <cctype>
#include <limits>
#include <string>

#include "rv/core/error.hpp"

namespace rv::raw {
namespace {

constexpr std::string_view kAcceptedPatterns = "one of RGGB, BGGR, GRBG, GBRG";

}  // namespace

CfaPattern parse_cfa_pattern(std::string_view name) {
  std::string upper(name);
  for (char& c : upper)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (upper == "RGGB")
    return CfaPattern::rggb;
  if (upper == "BGGR")
    return CfaPattern::bggr;
  if (upper == "GRBG")
    return CfaPattern::grbg;
  if (upper == "GBRG")
    return CfaPattern::gbrg;
  throw Error({.field = "cfa",
               .expected = std::string(kAcceptedPatterns),
               .got = "'" + std::string(name) + "'"},
              "unknown CFA pattern");
}

std::string_view cfa_pattern_name(CfaPattern pattern) noexcept {
  switch (pattern) {
    case CfaPattern::rggb:
      return "RGGB";
    case CfaPattern::bggr:
      return "BGGR";
    case CfaPattern::grbg:
      return "GRBG";
    case CfaPattern::gbrg:
      return "GBRG";
  }
  return "RGGB";  // unreachable: every enumerator is handled above
}

std::array<int, 4> cfa_block_colors(CfaPattern pattern) noexcept {
  constexpr int r = kCfaRed;
  constexpr int g = kCfaGreen;
  constexpr int b = kCfaBlue;
  switch (pattern) {
    case CfaPattern::rggb:
      return {r, g, g, b};
    case CfaPattern::bggr:
      return {b, g, g, r};
    case CfaPattern::grbg:
      return {g, r, b, g};
    case CfaPattern::gbrg:
      return {g, b, r, g};
  }
  return {r, g, g, b};  // unreachable
}

int cfa_color_at(CfaPattern pattern, std::size_t x, std::size_t y) noexcept {
  return cfa_block_colors(pattern)[(y % 2) * 2 + (x % 2)];
}

std::uint32_t RawMosaic::max_dn() const noexcept {
  if (bits_per_sample < 1 || bits_per_sample > 16)
    return 0;
  return (std::uint32_t{1} << static_cast<unsigned>(bits_per_sample)) - 1;
}

void RawMosaic::validate() const {
  auto fail = [](std::string field, std::string expected, std::string got, std::string what) {
    throw Error({.field = std::move(field), .expected = std::move(expected), .got = std::move(got)},
                std::move(what));
  };
  if (width == 0 || width % 2 != 0) {
    fail("width", "a positive even number of photosites (whole 2x2 CFA blocks)",
         std::to_string(width), "invalid raw mosaic size");
  }
  if (height == 0 || height % 2 != 0) {
    fail("height", "a positive even number of rows (whole 2x2 CFA blocks)", std::to_string(height),
         "invalid raw mosaic size");
  }
  if (width > std::numeric_limits<std::uint32_t>::max() / height) {
    fail("width", "width * height below 2^32",
         std::to_string(width) + " x " + std::to_string(height), "raw mosaic too large");
  }
  if (dn.size() != width * height) {
    fail("dn", std::to_string(width * height) + " values (width * height)",
         std::to_string(dn.size()), "raw mosaic data does not match its size");
  }
  if (bits_per_sample < 1 || bits_per_sample > 16) {
    fail("bits_per_sample", "1 to 16", std::to_string(bits_per_sample), "invalid ADC resolution");
  }
  const std::uint32_t max = max_dn();
  if (white_level_dn > max) {
    fail("white_level_dn", "at most 2^bits_per_sample - 1 = " + std::to_string(max),
         std::to_string(white_level_dn), "white level beyond the ADC range");
  }
  if (black_level_dn >= white_level_dn) {
    fail("black_level_dn", "below the white level " + std::to_string(white_level_dn),
         std::to_string(black_level_dn), "black level not below the white level");
  }
  for (std::size_t i = 0; i < dn.size(); ++i) {
    if (dn[i] > max) {
      fail("dn", "at most 2^bits_per_sample - 1 = " + std::to_string(max),
           std::to_string(dn[i]) + " at x " + std::to_string(i % width) + ", y " +
               std::to_string(i / width),
           "digital number beyond the ADC range");
    }
  }
}

}  // namespace rv::raw
