#pragma once
// Whether a raw file LibRaw cannot open was cut short (a copy interrupted, a card pulled):
// LibRaw then only says "unsupported format", which sends a user looking for the wrong fault.
// The two containers raw files come in are walked far enough to tell:
//   TIFF (DNG, NEF, CR2, ARW, ORF, PEF): every directory (IFD0 and its chain, SubIFDs, the
//     Exif IFD), each tag's out-of-line data, and every strip and tile must lie inside the
//     file (TIFF 6.0 §2, Adobe DNG 1.6 §"SubIFD trees").
//   CIFF (Canon CRW): the heap's directory, whose offset the last four bytes of the file give,
//     must lie inside the heap (Canon "CIFF specification" 1.0r4, §3.1).
// Private to rv_raw; used only after a failed open, so a whole file LibRaw does not support
// keeps LibRaw's message.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace rv::raw::detail {

// "truncated: …" naming the structure that lies past the end, or none when the container
// looks whole (or is neither TIFF nor CIFF).
std::optional<std::string> truncation_diagnosis(std::span<const std::uint8_t> bytes);

}  // namespace rv::raw::detail
