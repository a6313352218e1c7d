// libFuzzer target over rv::raw::decode_raw_buffer (LibRaw open_buffer + unpack + the
// decoder's own checks): any input must either decode into a valid mosaic or be refused
// with rv::Error. Small limits keep each input fast; nothing is written or printed.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <span>

#include "rv/core/error.hpp"
#include "rv/raw/decoded_image.hpp"
#include "rv/raw/raw_decoder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const rv::raw::DecodeLimits limits{.max_file_bytes = 4U << 20, .max_pixels = 4'000'000};
  std::optional<rv::raw::DecodedRaw> raw;
  try {
    raw =
        rv::raw::decode_raw_buffer(std::span<const std::uint8_t>(data, size), "fuzz-input", limits);
  } catch (const rv::Error&) {
    return 0;  // a refusal is the expected outcome for almost every input
  }
  // What the decoder accepts must be a valid mosaic whose white level is above every black
  // level (so saturated(i) is meaningful).
  try {
    raw->mosaic.validate();
  } catch (const rv::Error&) {
    std::abort();
  }
  for (const auto black : raw->metadata.black_level_dn)
    if (black >= raw->metadata.white_level_dn)
      std::abort();
  (void)rv::raw::cfa_channel_statistics(*raw);
  return 0;
}
