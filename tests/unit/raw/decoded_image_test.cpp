// The EXR layouts of a decoded raw: per-CFA planes, 2x2 superpixels and bilinear demosaic,
// black-subtracted in DN, with saturation masks and the raw metadata.
#include <doctest/doctest.h>

#include "raw_test_support.hpp"
#include "rv/core/error.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/raw/decoded_image.hpp"

namespace rv::raw {
namespace {

using test::TempDir;

// A decoded raw with chosen DNs, without going through a file.
DecodedRaw synthetic(CfaPattern cfa, std::size_t w, std::size_t h,
                     std::array<std::uint16_t, 4> blacks, std::uint16_t white) {
  DecodedRaw raw;
  raw.mosaic = {.width = w,
                .height = h,
                .cfa = cfa,
                .dn = std::vector<std::uint16_t>(w * h),
                .black_level_dn = 0,
                .white_level_dn = white,
                .bits_per_sample = 12};
  raw.metadata.cfa = cfa;
  raw.metadata.black_level_dn = blacks;
  raw.metadata.white_level_dn = white;
  return raw;
}

void set_dn(DecodedRaw& raw, std::size_t x, std::size_t y, std::uint16_t value) {
  raw.mosaic.dn[raw.mosaic.index(x, y)] = value;
}

TEST_CASE("planes: R, G1 (red rows), G2 (blue rows), B, each minus its own black level") {
  for (const CfaPattern cfa :
       {CfaPattern::rggb, CfaPattern::bggr, CfaPattern::grbg, CfaPattern::gbrg}) {
    CAPTURE(cfa_pattern_name(cfa));
    // Blacks differ per block position so that a mix-up shows.
    auto raw = synthetic(cfa, 4, 4, {10, 20, 30, 40}, 4000);
    const auto colors = cfa_block_colors(cfa);
    // Value at each photosite: 1000 x colour + 100 x (row is a red row) + black + x + y.
    std::size_t red_row = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      if (colors[i] == kCfaRed)
        red_row = i / 2;
    }
    for (std::size_t y = 0; y < 4; ++y) {
      for (std::size_t x = 0; x < 4; ++x) {
        const std::size_t pos = (y % 2) * 2 + x % 2;
        const int colour = colors[pos];
        const int on_red_row = (y % 2) == red_row ? 1 : 0;
        set_dn(
            raw, x, y,
            static_cast<std::uint16_t>(static_cast<std::size_t>(1000 * colour + 100 * on_red_row) +
                                       raw.metadata.black_level_dn[pos] + x + y));
      }
    }
    const auto img = decoded_raw_to_image(raw, DecodeLayout::planes, "synthetic");
    REQUIRE(img.width() == 2);
    REQUIRE(img.height() == 2);
    CHECK(img.band_names() == std::vector<std::string>{"R", "G1", "G2", "B"});
    CHECK(img.band("R").unit == "DN");
    // Block (1, 1) starts at photosite (2, 2): x + y adds 4 plus the position's offset.
    const auto expected = [&](int colour, int on_red_row) {
      return static_cast<float>(1000 * colour + 100 * on_red_row);
    };
    CHECK(img.at(0, 0, "R") - expected(0, 1) >= 0.0F);
    CHECK(img.at(0, 0, "R") - expected(0, 1) <= 2.0F);
    CHECK(img.at(0, 0, "G1") - expected(1, 1) <= 2.0F);
    CHECK(img.at(0, 0, "G1") - expected(1, 1) >= 0.0F);
    CHECK(img.at(0, 0, "G2") - expected(1, 0) <= 2.0F);
    CHECK(img.at(0, 0, "G2") - expected(1, 0) >= 0.0F);
    CHECK(img.at(0, 0, "B") - expected(2, 0) <= 2.0F);
    CHECK(img.at(0, 0, "B") - expected(2, 0) >= 0.0F);
    CHECK(img.at(1, 1, "R") == img.at(0, 0, "R") + 4.0F);
    CHECK(img.saturated_count() == 0);
  }
}

TEST_CASE("planes keep negative black-subtracted values and mark saturation per channel") {
  auto raw = synthetic(CfaPattern::rggb, 4, 2, {64, 64, 64, 64}, 1000);
  set_dn(raw, 0, 0, 60);    // R below black: -4
  set_dn(raw, 3, 0, 1000);  // G1 of block 1 at the white level: saturated
  set_dn(raw, 2, 1, 64);
  const auto img = decoded_raw_to_image(raw, DecodeLayout::planes, "synthetic");
  CHECK(img.at(0, 0, "R") == -4.0F);
  CHECK(img.at(1, 0, "G1") == 936.0F);
  CHECK(img.extra_plane("saturated.G1") == std::vector<float>{0.0F, 1.0F});
  CHECK(img.extra_plane("saturated.R") == std::vector<float>{0.0F, 0.0F});
  CHECK(img.saturated_mask() == std::vector<std::uint8_t>{0, 1});
  const auto stats = cfa_channel_statistics(raw);
  CHECK(stats[0].name == "R");
  CHECK(stats[0].mean_black_subtracted_dn == doctest::Approx((-4.0 + -64.0) / 2.0));
  CHECK(stats[1].name == "G1");
  CHECK(stats[1].saturated == 1);
  CHECK(stats[1].mean_black_subtracted_dn == -64.0);  // the one unsaturated G1 is 0 DN
}

TEST_CASE("superpixel: G is the mean of the two greens, saturated if any of the four is") {
  auto raw = synthetic(CfaPattern::bggr, 2, 2, {0, 0, 0, 0}, 4095);
  set_dn(raw, 0, 0, 300);   // B
  set_dn(raw, 1, 0, 100);   // G (blue row: G2)
  set_dn(raw, 0, 1, 201);   // G (red row: G1)
  set_dn(raw, 1, 1, 4095);  // R, saturated
  const auto img = decoded_raw_to_image(raw, DecodeLayout::superpixel, "synthetic");
  CHECK(img.band_names() == std::vector<std::string>{"R", "G", "B"});
  CHECK(img.at(0, 0, "R") == 4095.0F);
  CHECK(img.at(0, 0, "G") == 150.5F);
  CHECK(img.at(0, 0, "B") == 300.0F);
  CHECK(img.saturated_mask()[0] == 1);
}

TEST_CASE("demosaic: bilinear reproduces a uniform field exactly and fills missing colours") {
  auto raw = synthetic(CfaPattern::rggb, 6, 6, {100, 100, 100, 100}, 4095);
  for (std::size_t y = 0; y < 6; ++y) {
    for (std::size_t x = 0; x < 6; ++x) {
      const int colour = cfa_color_at(CfaPattern::rggb, x, y);
      set_dn(raw, x, y, static_cast<std::uint16_t>(100 + (colour + 1) * 500));
    }
  }
  const auto img = decoded_raw_to_image(raw, DecodeLayout::demosaic, "synthetic");
  REQUIRE(img.width() == 6);
  for (std::size_t y = 0; y < 6; ++y) {
    for (std::size_t x = 0; x < 6; ++x) {
      CHECK(img.at(x, y, "R") == 500.0F);
      CHECK(img.at(x, y, "G") == 1000.0F);
      CHECK(img.at(x, y, "B") == 1500.0F);
    }
  }
  // A saturated photosite spreads to every pixel that used it: its 3x3 neighbourhood.
  set_dn(raw, 2, 2, 4095);  // an R photosite
  const auto sat = decoded_raw_to_image(raw, DecodeLayout::demosaic, "synthetic");
  std::size_t count = 0;
  for (std::size_t y = 1; y <= 3; ++y) {
    for (std::size_t x = 1; x <= 3; ++x)
      count += sat.saturated_mask()[sat.index(x, y)];
  }
  CHECK(count == 9);
  CHECK(sat.saturated_count() == 9);
  // A horizontal ramp in R is interpolated linearly between R photosites.
  auto ramp = synthetic(CfaPattern::rggb, 6, 2, {0, 0, 0, 0}, 4095);
  for (std::size_t x = 0; x < 6; x += 2)
    set_dn(ramp, x, 0, static_cast<std::uint16_t>(10 * x));
  const auto r = decoded_raw_to_image(ramp, DecodeLayout::demosaic, "synthetic");
  CHECK(r.at(1, 0, "R") == 10.0F);
  CHECK(r.at(3, 0, "R") == 30.0F);
}

TEST_CASE("the EXR round trip keeps the planes, masks and the raw metadata") {
  const TempDir dir("raw-decoded-exr");
  auto raw = synthetic(CfaPattern::grbg, 4, 4, {5, 6, 7, 8}, 900);
  raw.metadata.make = "RenderView";
  raw.metadata.exposure_s = 0.004;
  set_dn(raw, 1, 0, 900);
  const auto img = decoded_raw_to_image(raw, DecodeLayout::planes, "in.dng");
  image::write_exr(dir / "out.exr", img);
  const auto back = image::read_exr(dir / "out.exr");
  CHECK(back.band_names() == img.band_names());
  CHECK(back.plane("G2") == img.plane("G2"));
  CHECK(back.saturated_mask() == img.saturated_mask());
  CHECK(back.extra_plane("saturated.R") == img.extra_plane("saturated.R"));
  CHECK(back.metadata()["raw"]["make"] == "RenderView");
  CHECK(back.metadata()["raw"]["exposure_s"] == 0.004);
  CHECK(back.metadata()["raw"]["cfa"] == "GRBG");
  CHECK(back.metadata()["layout"] == "planes");
  CHECK(back.metadata()["source_file"] == "in.dng");
}

TEST_CASE("layout names") {
  CHECK(parse_decode_layout("superpixel") == DecodeLayout::superpixel);
  CHECK(decode_layout_name(DecodeLayout::demosaic) == "demosaic");
  CHECK_THROWS_WITH_AS((void)parse_decode_layout("bayer"),
                       doctest::Contains("one of planes, superpixel, demosaic"), Error);
}

}  // namespace
}  // namespace rv::raw
