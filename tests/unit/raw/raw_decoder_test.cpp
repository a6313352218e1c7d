// rv::raw::decode_raw_file on files that must decode: the virtual rig's DNGs (exactly the
// DNs written) and, when ../shared/data/raw is present, two real cameras' raws.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <vector>

#include "raw_test_support.hpp"
#include "rv/raw/decoded_image.hpp"
#include "rv/raw/raw_decoder.hpp"

namespace rv::raw {
namespace {

using test::make_test_metadata;
using test::make_test_mosaic;
using test::TempDir;

void check_rig_roundtrip(const RawMosaic& written, const DecodedRaw& decoded) {
  CHECK(decoded.mosaic.width == written.width);
  CHECK(decoded.mosaic.height == written.height);
  CHECK(decoded.mosaic.cfa == written.cfa);
  CHECK(decoded.metadata.cfa == written.cfa);
  CHECK(decoded.mosaic.dn == written.dn);  // bit for bit
  CHECK(decoded.mosaic.black_level_dn == written.black_level_dn);
  CHECK(decoded.mosaic.white_level_dn == written.white_level_dn);
  for (const auto black : decoded.metadata.black_level_dn)
    CHECK(black == written.black_level_dn);
  CHECK(decoded.metadata.white_level_dn == written.white_level_dn);
  std::size_t mismatched = 0;
  for (std::size_t i = 0; i < written.dn.size(); ++i) {
    const bool expected = written.dn[i] >= written.white_level_dn;
    if (decoded.saturated(i) != expected)
      ++mismatched;
  }
  CHECK(mismatched == 0);
  CHECK(decoded.data_error_count == 0);
}

TEST_CASE("the virtual rig's DNG decodes to exactly the DNs written, for every CFA pattern") {
  const TempDir dir("raw-decode-rig");
  for (const CfaPattern cfa :
       {CfaPattern::rggb, CfaPattern::bggr, CfaPattern::grbg, CfaPattern::gbrg}) {
    CAPTURE(cfa_pattern_name(cfa));
    const auto mosaic = make_test_mosaic(64, 48, cfa);  // 12 bit, black 256, white 3900
    const auto file = dir / (std::string(cfa_pattern_name(cfa)) + ".dng");
    write_dng(file, mosaic, make_test_metadata());
    const auto decoded = decode_raw_file(file);
    check_rig_roundtrip(mosaic, decoded);
    // Row 3 holds the ADC maximum 4095: 12 significant bits, stored in 16.
    CHECK(decoded.metadata.bits_per_sample == 12);
    CHECK(decoded.metadata.container_bits == 16);
    CHECK(decoded.metadata.width == 64);
    CHECK(decoded.metadata.height == 48);
  }
}

TEST_CASE("rig DNG metadata: camera, settings and the camera clock come through") {
  const TempDir dir("raw-decode-meta");
  const auto file = dir / "meta.dng";
  write_dng(file, make_test_mosaic(22, 22, CfaPattern::rggb), make_test_metadata());
  const auto m = decode_raw_file(file).metadata;
  CHECK(m.make == "RenderView");
  CHECK(m.model == "Virtual D100");
  CHECK(m.serial == "SIM-0042");
  // libtiff stores rationals through float (docs/formats/dng.md): float precision.
  CHECK(m.exposure_s == doctest::Approx(1.0 / 250.0).epsilon(1e-6));
  CHECK(m.iso == 200.0);
  CHECK(m.aperture_f == doctest::Approx(5.6).epsilon(1e-6));
  REQUIRE(m.timestamp_camera_clock.has_value());
  CHECK(*m.timestamp_camera_clock == "2024-06-21T12:34:56");
  const auto json = raw_metadata_to_json(m);
  CHECK(json["cfa"] == "RGGB");
  CHECK(json["black_level_dn"] == nlohmann::json::array({256, 256, 256, 256}));
}

TEST_CASE("16-bit rig DNG at both extremes: all zero and all saturated") {
  const TempDir dir("raw-decode-16");
  auto mosaic = make_test_mosaic(32, 24, CfaPattern::gbrg, 16, 0, 65535);
  const auto file = dir / "ramp16.dng";
  write_dng(file, mosaic, make_test_metadata());
  const auto decoded = decode_raw_file(file);
  check_rig_roundtrip(mosaic, decoded);
  CHECK(decoded.metadata.bits_per_sample == 16);

  // Black 0 and every DN 0 (a dark frame of a camera without a black offset) is a valid
  // frame, not a truncated one: the zero-row check needs a black level above zero.
  std::fill(mosaic.dn.begin(), mosaic.dn.end(), std::uint16_t{0});
  write_dng(dir / "zero.dng", mosaic, make_test_metadata());
  check_rig_roundtrip(mosaic, decode_raw_file(dir / "zero.dng"));

  std::fill(mosaic.dn.begin(), mosaic.dn.end(), std::uint16_t{65535});
  write_dng(dir / "white.dng", mosaic, make_test_metadata());
  const auto white = decode_raw_file(dir / "white.dng");
  check_rig_roundtrip(mosaic, white);
  for (const auto& s : cfa_channel_statistics(white)) {
    CHECK(s.saturated == s.photosites);
    CHECK(s.mean_black_subtracted_dn == 0.0);  // no unsaturated photosite
  }
}

TEST_CASE("decode_raw_buffer gives the same result as decode_raw_file") {
  const TempDir dir("raw-decode-buffer");
  const auto mosaic = make_test_mosaic(24, 22, CfaPattern::bggr);
  const auto file = dir / "buffer.dng";
  write_dng(file, mosaic, make_test_metadata());
  std::ifstream in(file, std::ios::binary);
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                        std::istreambuf_iterator<char>()};
  const auto decoded = decode_raw_buffer(bytes, "memory.dng");
  check_rig_roundtrip(mosaic, decoded);
}

#ifdef RV_SHARED_RAW_DIR
const std::filesystem::path kShared = RV_SHARED_RAW_DIR;

// Expected numbers: dimensions and CFA from `raw-identify -v` (libraw-bin 0.20.2: "Image
// size: 2312 x 1720", "Filter pattern: RGGB..."), margins from `unprocessed_raw` ("Raw size:
// 2376x1728, Margins: top=6, left=12"), black 32 and white 1023 from
// ../shared/data/README.md (LibRaw's black and maximum after unpack with
// adjust_maximum_thr = 0); settings from raw-identify ("ISO speed: 50", "Shutter: 1/5.0",
// "Aperture: f/2.8"). DN checks: the visible area of unprocessed_raw's PGM (its 2376x1728
// frame cropped at left 12, top 6), sums and pixels computed from that file.
TEST_CASE("Canon PowerShot S40 CRW: dimensions, levels, CFA and DNs as LibRaw's tools say") {
  const auto raw = decode_raw_file(kShared / "canon-powershot-s40.crw");
  const auto& m = raw.metadata;
  CHECK(m.make == "Canon");
  CHECK(m.model == "PowerShot S40");
  CHECK(m.width == 2312);
  CHECK(m.height == 1720);
  CHECK(m.raw_width == 2376);
  CHECK(m.raw_height == 1728);
  CHECK(m.left_margin == 12);
  CHECK(m.top_margin == 6);
  CHECK(m.cfa == CfaPattern::rggb);
  CHECK(m.black_level_dn == std::array<std::uint16_t, 4>{32, 32, 32, 32});
  CHECK(m.white_level_dn == 1023);
  CHECK(m.bits_per_sample == 10);
  CHECK(m.iso == 50.0);
  CHECK(m.exposure_s == doctest::Approx(0.2).epsilon(0.01));  // APEX-rounded "1/5"
  CHECK(m.aperture_f == doctest::Approx(2.8).epsilon(0.01));
  CHECK(m.serial == "1135765812");
  REQUIRE(raw.mosaic.width == 2312);
  REQUIRE(raw.mosaic.height == 1720);
  // From unprocessed_raw's PGM: the first two rows start 82 118 82 122 / 109 74 107 74,
  // pixel (500, 1000) is 100, the visible DNs sum to 621089820, 5755 are at 1023.
  CHECK(raw.mosaic.at(0, 0) == 82);
  CHECK(raw.mosaic.at(3, 0) == 122);
  CHECK(raw.mosaic.at(0, 1) == 109);
  CHECK(raw.mosaic.at(500, 1000) == 100);
  std::uint64_t sum = 0;
  for (const auto v : raw.mosaic.dn)
    sum += v;
  CHECK(sum == 621089820U);
  const auto stats = cfa_channel_statistics(raw);
  std::size_t saturated = 0;
  for (const auto& s : stats)
    saturated += s.saturated;
  CHECK(saturated == 5755);
}

// Expected: "Image size: 848 x 976", "Filter pattern: GRBG..." (raw-identify -v), "ISO
// speed: 160", "Shutter: 1/266.0", "Aperture: f/3.7"; black 0 and white 510 are LibRaw's
// black and maximum after unpack (kodak_jpeg_load_raw; the DNs are 8-bit JPEG samples
// through the camera curve, unprocessed_raw's PGM peaks at 309). DN sum and the first
// pixels from that PGM.
TEST_CASE("Kodak DC120 KDC: dimensions, levels, CFA and DNs as LibRaw's tools say") {
  const auto raw = decode_raw_file(kShared / "kodak-dc120.kdc");
  const auto& m = raw.metadata;
  CHECK(m.make == "Kodak");
  CHECK(m.model == "DC120");
  CHECK(m.width == 848);
  CHECK(m.height == 976);
  CHECK(m.cfa == CfaPattern::grbg);
  CHECK(m.black_level_dn == std::array<std::uint16_t, 4>{0, 0, 0, 0});
  CHECK(m.white_level_dn == 510);
  CHECK(m.iso == 160.0);
  CHECK(m.exposure_s == doctest::Approx(1.0 / 266.0).epsilon(0.01));
  CHECK(m.aperture_f == doctest::Approx(3.7).epsilon(0.01));
  CHECK(raw.mosaic.at(0, 0) == 184);
  CHECK(raw.mosaic.at(1, 0) == 230);
  CHECK(raw.mosaic.at(0, 1) == 172);
  std::uint64_t sum = 0;
  for (const auto v : raw.mosaic.dn)
    sum += v;
  CHECK(sum == 116980900U);
}
#endif

}  // namespace
}  // namespace rv::raw
