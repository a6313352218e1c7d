// Files the decoder must refuse, each with one rv::Error naming the file and the reason:
// damaged real files from ../shared/data/raw (when present) and damage made here.
#include <doctest/doctest.h>

#include <fstream>
#include <string>

#include "raw_test_support.hpp"
#include "rv/core/error.hpp"
#include "rv/raw/raw_decoder.hpp"

namespace rv::raw {
namespace {

using test::make_test_metadata;
using test::make_test_mosaic;
using test::read_text;
using test::TempDir;

// The message of the rv::Error that decoding `file` throws; fails the test if none.
std::string refusal(const std::filesystem::path& file, const DecodeLimits& limits = {}) {
  try {
    (void)decode_raw_file(file, limits);
  } catch (const Error& error) {
    CHECK(error.context().file == file.string());
    return error.what();
  }
  FAIL("decoded without error: " << file);
  return {};
}

void write_bytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

#ifdef RV_SHARED_RAW_DIR
const std::filesystem::path kShared = RV_SHARED_RAW_DIR;

TEST_CASE("truncated Nikon D70 NEF: LibRaw's data errors are counted and refused") {
  // LibRaw's unpack returns success here; its data-error handler fires at byte 1378
  // (dcraw_emu prints "data corrupted at 1378").
  const auto message = refusal(kShared / "nikon-d70-truncated.nef");
  CHECK(message.find("nikon-d70-truncated.nef") != std::string::npos);
  CHECK(message.find("damaged or truncated raw data: LibRaw reported") != std::string::npos);
  CHECK(message.find("the first at byte 1378") != std::string::npos);
}

TEST_CASE("truncated Canon 350D DNG: unpacked without error, refused for missing data") {
  // LibRaw unpacks it with error_count() 0 and an all-zero image: the 22 bytes stored for
  // 3516 x 2328 photosites are what gives it away.
  const auto message = refusal(kShared / "canon-350d-truncated.dng");
  CHECK(message.find("canon-350d-truncated.dng") != std::string::npos);
  CHECK(message.find("truncated: the raw data is 22 bytes for 3516 x 2328 photosites") !=
        std::string::npos);
}

TEST_CASE("a JPEG named .nef is refused as a JPEG without raw data") {
  const auto message = refusal(kShared / "nikon-d70s-jpeg-only.nef");
  CHECK(message.find("nikon-d70s-jpeg-only.nef") != std::string::npos);
  CHECK(message.find("is a JPEG image") != std::string::npos);
  CHECK(message.find("no raw sensor data") != std::string::npos);
}

TEST_CASE("a Canon CRW cut short is named truncated: its directory is at the end") {
  const std::string bytes = read_text(kShared / "canon-powershot-s40.crw");
  const TempDir dir("raw-decode-cut-crw");
  for (const std::size_t keep : {bytes.size() / 5, bytes.size() / 2, bytes.size() * 95 / 100}) {
    CAPTURE(keep);
    write_bytes(dir / "cut.crw", bytes.substr(0, keep));
    const std::string message = refusal(dir / "cut.crw");
    CHECK(message.find("cut.crw: truncated: the Canon CRW (CIFF) directory") != std::string::npos);
  }
}

TEST_CASE("limits: a file over the byte cap or the pixel cap is refused before decoding") {
  const auto crw = kShared / "canon-powershot-s40.crw";
  CHECK(refusal(crw, {.max_file_bytes = 1'000'000, .max_pixels = 250'000'000})
            .find("file too large: 2523906 bytes, the limit is 1000000 bytes") !=
        std::string::npos);
  CHECK(refusal(crw, {.max_file_bytes = 1U << 30, .max_pixels = 4'000'000})
            .find("raw image too large: 2376 x 1728 photosites, the limit is 4000000") !=
        std::string::npos);
}
#endif

TEST_CASE("missing, empty, directory and non-raw files are refused by name") {
  const TempDir dir("raw-decode-rejects");
  CHECK(refusal(dir / "missing.nef").find("missing.nef: cannot open raw file") !=
        std::string::npos);
  CHECK(refusal(dir.path()).find("not a regular file") != std::string::npos);
  write_bytes(dir / "empty.nef", "");
  CHECK(refusal(dir / "empty.nef").find("empty.nef: empty file") != std::string::npos);
  // LibRaw gives an I/O error for a file shorter than the headers it reads first.
  write_bytes(dir / "text.dng", "this is not a raw file at all, just some text\n");
  CHECK(refusal(dir / "text.dng").find("text.dng: read error: the file is cut short") !=
        std::string::npos);
  write_bytes(dir / "long-text.dng", std::string(4096, 'x'));
  CHECK(refusal(dir / "long-text.dng").find("not a raw file LibRaw can decode") !=
        std::string::npos);
  write_bytes(dir / "jpeg.cr2", std::string("\xFF\xD8\xFF\xE0", 4) + std::string(200, 'x'));
  CHECK(refusal(dir / "jpeg.cr2").find("is a JPEG image") != std::string::npos);
}

TEST_CASE("a rig DNG cut short loses its directory and is refused") {
  const TempDir dir("raw-decode-cut");
  const auto file = dir / "whole.dng";
  write_dng(file, make_test_mosaic(64, 64, CfaPattern::rggb), make_test_metadata());
  const std::string bytes = read_text(file);
  // The image directory follows the strip (docs/formats/dng.md): a cut into the strip or
  // the directory removes it. (Cutting only the last ~100 bytes, out-of-line tag values
  // the decoder does not use, goes unnoticed: docs/reference/raw-decoding.md.)
  for (const std::size_t keep : {bytes.size() / 2, bytes.size() - 300, std::size_t{16}}) {
    CAPTURE(keep);
    write_bytes(dir / "cut.dng", bytes.substr(0, keep));
    const std::string message = refusal(dir / "cut.dng");
    CHECK(message.find("cut.dng: ") != std::string::npos);
    // Named as truncated, not as an unsupported format (issue 22, item 15).
    CHECK(message.find("truncated: the file is " + std::to_string(keep) + " bytes but") !=
          std::string::npos);
    CHECK(message.find("unsupported format") == std::string::npos);
  }
  // A whole TIFF that is no raw keeps LibRaw's own reason: an empty directory, no chain.
  write_bytes(dir / "empty-tiff.dng",
              std::string("II*\0\x08\0\0\0\0\0\0\0\0\0", 14) + std::string(4096, '\0'));
  const std::string whole = refusal(dir / "empty-tiff.dng");
  CHECK(whole.find("truncated") == std::string::npos);
}

TEST_CASE("zero rows at the end below a black level above zero are refused as truncation") {
  const TempDir dir("raw-decode-zero-tail");
  auto mosaic = make_test_mosaic(32, 32, CfaPattern::rggb);  // black 256
  for (std::size_t x = 0; x < mosaic.width; ++x)
    mosaic.dn[mosaic.index(x, 31)] = 0;
  write_dng(dir / "one-row.dng", mosaic, make_test_metadata());
  // One zero row can be real (a dead row): it decodes.
  CHECK(decode_raw_file(dir / "one-row.dng").mosaic.dn == mosaic.dn);
  for (std::size_t x = 0; x < mosaic.width; ++x)
    mosaic.dn[mosaic.index(x, 30)] = 0;
  write_dng(dir / "two-rows.dng", mosaic, make_test_metadata());
  CHECK(refusal(dir / "two-rows.dng")
            .find("truncated: the last 2 of 32 raw rows are all 0, below the black level 256") !=
        std::string::npos);
}

}  // namespace
}  // namespace rv::raw
