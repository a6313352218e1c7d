#include <doctest/doctest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/image/preview_io.hpp"
#include "test_dir.hpp"

namespace fs = std::filesystem;
using rv::image::PreviewEncoding;
using rv::image::PreviewOptions;
using rv::image::RadianceImage;
using rv::image::test::entries;
using rv::image::test::fresh_dir;

namespace {

// 4 x 1 RGB: a known colour, a saturated pixel, an invalid pixel, a bright one.
RadianceImage four_pixels() {
  RadianceImage image(4, 1, {{.name = "R"}, {.name = "G"}, {.name = "B"}});
  image.plane("R") = {0.5F, 0.1F, 0.2F, 2.0F};
  image.plane("G") = {0.25F, 0.1F, 0.2F, 2.0F};
  image.plane("B") = {0.0F, 0.1F, 0.2F, 2.0F};
  image.saturated_mask()[1] = 1;
  image.invalid_mask()[2] = 1;
  return image;
}

cv::Mat read_back(const fs::path& path) {
  const cv::Mat picture = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  REQUIRE_FALSE(picture.empty());
  return picture;
}

}  // namespace

TEST_CASE("a 16-bit sRGB PNG holds the expected code values, B G R in OpenCV order") {
  const auto dir = fresh_dir("preview-srgb");
  const auto result =
      rv::image::write_preview(dir / "view.png", four_pixels(), {.bands = {}, .exposure = 1.0});
  CHECK(result.bands == std::vector<std::string>{"R", "G", "B"});
  CHECK_FALSE(result.automatic_exposure);
  CHECK(entries(dir) == std::vector<std::string>{"view.png"});

  const auto picture = read_back(dir / "view.png");
  REQUIRE(picture.type() == CV_16UC3);
  REQUIRE(picture.cols == 4);
  // R = 0.5 -> 1.055 * 0.5^(1/2.4) - 0.055 = 0.735357 -> 48192; G = 0.25 -> 0.537099 -> 35199.
  const auto known = picture.at<cv::Vec3w>(0, 0);
  CHECK(known[2] == 48192);
  CHECK(known[1] == 35199);
  CHECK(known[0] == 0);
  CHECK(picture.at<cv::Vec3w>(0, 1) == cv::Vec3w(65535, 65535, 65535));  // saturated
  CHECK(picture.at<cv::Vec3w>(0, 2) == cv::Vec3w(0, 0, 0));              // invalid
  CHECK(picture.at<cv::Vec3w>(0, 3) == cv::Vec3w(65535, 65535, 65535));  // clipped
}

TEST_CASE("a linear TIFF preview of one band is 16-bit grey") {
  const auto dir = fresh_dir("preview-linear");
  const PreviewOptions options{
      .bands = {"G"}, .exposure = 2.0, .encoding = PreviewEncoding::linear};
  rv::image::write_preview(dir / "grey.tiff", four_pixels(), options);
  const auto picture = read_back(dir / "grey.tiff");
  REQUIRE(picture.type() == CV_16UC1);
  CHECK(picture.at<std::uint16_t>(0, 0) == 32768);  // 0.25 * 2 * 65535 = 32767.5, rounded up
}

TEST_CASE("the automatic exposure maps the 99th percentile of valid pixels to 0.9") {
  const auto dir = fresh_dir("preview-auto");
  RadianceImage image(101, 1, {{.name = "Y"}});
  for (std::size_t i = 0; i < 100; ++i)
    image.plane("Y")[i] = static_cast<float>(i + 1);
  image.plane("Y")[100] = 1e6F;  // a hot pixel, masked saturated: left out of the percentile
  image.saturated_mask()[100] = 1;
  const auto result = rv::image::write_preview(
      dir / "auto.png", image, {.bands = {}, .exposure = {}, .encoding = PreviewEncoding::linear});
  CHECK(result.automatic_exposure);
  CHECK(result.exposure == doctest::Approx(0.9 / 99.0));  // nearest rank: 99 of 1..100
  const auto picture = read_back(dir / "auto.png");
  // 0.9 * 65535 = 58981.5, so one count either way depends on the rounding of 99 * 0.9 / 99.
  CHECK(std::abs(int{picture.at<std::uint16_t>(0, 98)} - 58982) <= 1);
  CHECK(picture.at<std::uint16_t>(0, 100) == 65535);
}

TEST_CASE("default preview bands follow the rules, and bad choices are errors") {
  RadianceImage spectral(1, 1,
                         {{.name = "b450", .centre_nm = 450.0},
                          {.name = "b650", .centre_nm = 650.0},
                          {.name = "b550", .centre_nm = 550.0}});
  CHECK(rv::image::preview_bands(spectral, {}) == std::vector<std::string>{"b650", "b550", "b450"});
  spectral.add_band({.name = "lwir"});
  CHECK_THROWS_WITH_AS((void)rv::image::preview_bands(spectral, {}),
                       doctest::Contains("b450, b650, b550, lwir"), rv::Error);
  CHECK_THROWS_WITH_AS((void)rv::image::preview_bands(spectral, {.bands = {"b450", "x", "y"}}),
                       doctest::Contains("'x'"), rv::Error);
  CHECK_THROWS_AS((void)rv::image::preview_bands(spectral, {.bands = {"b450", "b550"}}), rv::Error);
}

TEST_CASE("a preview with a bad extension or exposure is an error and leaves no file") {
  const auto dir = fresh_dir("preview-bad");
  CHECK_THROWS_WITH_AS(rv::image::write_preview(dir / "view.jpg", four_pixels()),
                       doctest::Contains("view.jpg"), rv::Error);
  CHECK_THROWS_WITH_AS(
      rv::image::write_preview(dir / "view.png", four_pixels(), {.bands = {}, .exposure = -1.0}),
      doctest::Contains("exposure"), rv::Error);
  CHECK_THROWS_AS(rv::image::write_preview(dir / "missing" / "view.png", four_pixels()), rv::Error);
  CHECK(entries(dir).empty());
}
