// Every DNG the writer makes must decode in LibRaw to exactly what was written: sizes, every
// DN, black and white levels, CFA layout and the camera's metadata.
#include <doctest/doctest.h>

#include "libraw_readback.hpp"
#include "raw_test_support.hpp"
#include "rv/raw/dng_writer.hpp"

namespace rv::raw {
namespace {

void check_round_trip(const RawMosaic& mosaic, const DngMetadata& metadata,
                      const std::filesystem::path& path) {
  write_dng(path, mosaic, metadata);
  const test::LibRawReadback back = test::read_with_libraw(path);
  REQUIRE(back.open_result == LIBRAW_SUCCESS);
  REQUIRE(back.unpack_result == LIBRAW_SUCCESS);
  CHECK(back.error_count == 0);
  CHECK(back.dng_version == 0x01040000u);
  REQUIRE(back.raw_width == mosaic.width);
  REQUIRE(back.raw_height == mosaic.height);
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < mosaic.dn.size(); ++i) {
    if (back.raw[i] != mosaic.dn[i]) {
      if (mismatches++ < 5) {
        CHECK_MESSAGE(back.raw[i] == mosaic.dn[i], "x ", i % mosaic.width, ", y ",
                      i / mosaic.width);
      }
    }
  }
  CHECK(mismatches == 0);
  for (std::size_t i = 0; i < 4; ++i) {
    CAPTURE(i);
    CHECK(back.black[i] == mosaic.black_level_dn);
    CHECK(back.colors[i] == cfa_color_at(mosaic.cfa, i % 2, i / 2));
  }
  CHECK(back.maximum == mosaic.white_level_dn);
  CHECK(back.make == metadata.make);
  CHECK(back.model == metadata.model);
  CHECK(back.serial == metadata.serial);
  CHECK(back.shutter == doctest::Approx(metadata.exposure_time_s).epsilon(1e-6));
  CHECK(back.iso == doctest::Approx(metadata.iso).epsilon(1e-6));
  CHECK(back.aperture == doctest::Approx(metadata.f_number).epsilon(1e-6));
  CHECK(back.focal_length == doctest::Approx(metadata.focal_length_mm).epsilon(1e-6));
  CHECK(back.timestamp == test::exif_local_time(metadata.datetime_original));
  CHECK(back.illuminant == 21);
  for (std::size_t i = 0; i < 9; ++i) {
    CAPTURE(i);
    CHECK(back.color_matrix[i] == doctest::Approx(metadata.color_matrix1[i]).epsilon(1e-6));
  }
}

TEST_CASE("a 12-bit mosaic round-trips through LibRaw bit-exactly for every CFA pattern") {
  const test::TempDir dir("roundtrip");
  for (const CfaPattern cfa :
       {CfaPattern::rggb, CfaPattern::bggr, CfaPattern::grbg, CfaPattern::gbrg}) {
    CAPTURE(cfa_pattern_name(cfa));
    const RawMosaic mosaic = test::make_test_mosaic(64, 48, cfa);
    check_round_trip(mosaic, test::make_test_metadata(),
                     dir / (std::string(cfa_pattern_name(cfa)) + ".dng"));
  }
  CHECK(test::entries(dir.path()).size() == 4);  // the four DNGs and no temporaries
}

TEST_CASE("a 16-bit mosaic keeps the full range, DN 0 to 65535") {
  const test::TempDir dir("roundtrip16");
  const RawMosaic mosaic = test::make_test_mosaic(64, 48, CfaPattern::grbg, 16, 2048, 65535);
  check_round_trip(mosaic, test::make_test_metadata(), dir / "full-range.dng");
}

TEST_CASE("extreme frames: all zero, all saturated, the smallest LibRaw accepts") {
  const test::TempDir dir("extremes");
  RawMosaic dark = test::make_test_mosaic(64, 48, CfaPattern::rggb);
  std::fill(dark.dn.begin(), dark.dn.end(), std::uint16_t{0});
  check_round_trip(dark, test::make_test_metadata(), dir / "zero.dng");

  RawMosaic saturated = dark;
  std::fill(saturated.dn.begin(), saturated.dn.end(), std::uint16_t{4095});
  check_round_trip(saturated, test::make_test_metadata(), dir / "saturated.dng");

  const RawMosaic smallest =
      test::make_test_mosaic(kMinDngSidePx, kMinDngSidePx, CfaPattern::gbrg, 12, 0, 1);
  check_round_trip(smallest, test::make_test_metadata(), dir / "smallest.dng");
}

TEST_CASE("extreme exposures and settings read back as written") {
  const test::TempDir dir("settings");
  const RawMosaic mosaic = test::make_test_mosaic(64, 48, CfaPattern::bggr);
  struct Row {
    double exposure_s, iso, f_number, focal_mm;
    const char* datetime;
  };
  const Row rows[] = {
      {1.0 / 8000.0, 100, 1.4, 8, "1999:12:31 23:59:59"},
      {30.0, 3200, 22, 600, "2000:02:29 00:00:00"},
      {1.0 / 3.0, 65535, 2.8, 10.5, "2038:01:19 03:14:08"},
  };
  int n = 0;
  for (const auto& row : rows) {
    CAPTURE(row.exposure_s);
    DngMetadata metadata = test::make_test_metadata();
    metadata.exposure_time_s = row.exposure_s;
    metadata.iso = row.iso;
    metadata.f_number = row.f_number;
    metadata.focal_length_mm = row.focal_mm;
    metadata.datetime_original = row.datetime;
    metadata.serial = "";  // optional: left out
    check_round_trip(mosaic, metadata, dir / ("settings-" + std::to_string(n++) + ".dng"));
  }
}

TEST_CASE("a camera-sized mosaic (3008 x 2000, the D100's) round-trips") {
  const test::TempDir dir("large");
  const RawMosaic mosaic = test::make_test_mosaic(3008, 2000, CfaPattern::grbg);
  check_round_trip(mosaic, test::make_test_metadata(), dir / "d100.dng");
}

}  // namespace
}  // namespace rv::raw
