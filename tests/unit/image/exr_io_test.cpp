#include <doctest/doctest.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>

#include <bit>
#include <cstdint>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/image/exr_io.hpp"
#include "test_dir.hpp"

namespace fs = std::filesystem;
using rv::image::RadianceImage;
using rv::image::test::entries;
using rv::image::test::fresh_dir;

namespace {

// A 5 x 3 image with awkward values (negative zero, a denormal, a NaN payload, infinity)
// in its bands and an uncertainty plane, both masks partly set and nested metadata.
RadianceImage sample_image() {
  RadianceImage image(5, 3,
                      {{.name = "b450", .centre_nm = 450.0},
                       {.name = "b550", .centre_nm = 550.0},
                       {.name = "lwir", .unit = "W m-2 sr-1 um-1"}});
  for (std::size_t b = 0; b < image.band_count(); ++b) {
    auto& plane = image.plane(b);
    for (std::size_t i = 0; i < plane.size(); ++i) {
      plane[i] = 0.01F * static_cast<float>(i + 1) * static_cast<float>(b + 1);
    }
  }
  image.plane("b450")[0] = -0.0F;
  image.plane("b450")[1] = std::numeric_limits<float>::denorm_min();
  image.plane("b550")[4] = std::bit_cast<float>(std::uint32_t{0x7fc01234});  // NaN payload
  image.plane("lwir")[7] = std::numeric_limits<float>::infinity();
  image.set_extra_plane("uncertainty.b550", std::vector<float>(15, 0.125F));
  image.saturated_mask()[3] = 1;
  image.invalid_mask()[4] = 1;
  image.invalid_mask()[7] = 1;
  image.metadata() = {{"site", "Grayling"}, {"sun", {{"zenith_deg", 41.5}}}};
  return image;
}

bool bit_identical(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::bit_cast<std::uint32_t>(a[i]) != std::bit_cast<std::uint32_t>(b[i]))
      return false;
  }
  return true;
}

// Writes a 2 x 2 EXR directly: FLOAT channels `floats`, UINT channels `uints`, and the
// given string attributes plus the format version when `version` is non-zero.
void write_raw_exr(const fs::path& path, const std::vector<std::string>& floats,
                   const std::vector<std::string>& uints,
                   const std::vector<std::pair<std::string, std::string>>& strings, int version) {
  Imf::Header header(2, 2);
  if (version != 0)
    header.insert("renderview.format_version", Imf::IntAttribute(version));
  for (const auto& [name, value] : strings)
    header.insert(name, Imf::StringAttribute(value));
  std::vector<float> float_data(4, 0.5F);
  std::vector<std::uint32_t> uint_data(4, 0);
  Imf::FrameBuffer frame;
  for (const auto& name : floats) {
    header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    frame.insert(name, Imf::Slice::Make(Imf::FLOAT, float_data.data(), header.dataWindow()));
  }
  for (const auto& name : uints) {
    header.channels().insert(name, Imf::Channel(Imf::UINT));
    frame.insert(name, Imf::Slice::Make(Imf::UINT, uint_data.data(), header.dataWindow()));
  }
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(2);
}

const std::vector<std::pair<std::string, std::string>> kRgbAttributes = {
    {"renderview.bands",
     R"([{"name":"R","unit":"W m-2 sr-1 nm-1"},{"name":"G","unit":"W m-2 sr-1 nm-1"},)"
     R"({"name":"B","unit":"W m-2 sr-1 nm-1"}])"},
    {"renderview.metadata", "{}"}};
const std::vector<std::string> kMasks = {"mask.saturated", "mask.invalid"};

}  // namespace

TEST_CASE("an EXR round trip is exact: planes bit for bit, masks, bands, metadata") {
  const auto dir = fresh_dir("exr-round-trip");
  const auto image = sample_image();
  rv::image::write_exr(dir / "sky.exr", image);
  CHECK(entries(dir) == std::vector<std::string>{"sky.exr"});  // no temporary left

  const auto back = rv::image::read_exr(dir / "sky.exr");
  CHECK(back.width() == 5);
  CHECK(back.height() == 3);
  CHECK(back.bands() == image.bands());  // order, units and centres
  for (std::size_t b = 0; b < image.band_count(); ++b) {
    CHECK_MESSAGE(bit_identical(back.plane(b), image.plane(b)), image.bands()[b].name);
  }
  REQUIRE(back.extra_planes().size() == 1);
  CHECK(bit_identical(back.extra_plane("uncertainty.b550"), image.extra_plane("uncertainty.b550")));
  CHECK(back.saturated_mask() == image.saturated_mask());
  CHECK(back.invalid_mask() == image.invalid_mask());
  CHECK(back.metadata() == image.metadata());

  const auto header = rv::image::read_exr_header(dir / "sky.exr");
  CHECK(header.format_version == 1);
  CHECK(header.width == 5);
  CHECK(header.bands == image.bands());
  CHECK(header.extra_planes == std::vector<std::string>{"uncertainty.b550"});
  CHECK(header.has_masks);
  CHECK(header.metadata == image.metadata());
}

TEST_CASE("a band listed in renderview.bands without its channel is an error naming both") {
  const auto dir = fresh_dir("exr-missing-channel");
  const auto path = dir / "broken.exr";
  write_raw_exr(path, {"R", "G"}, kMasks, kRgbAttributes, 1);
  try {
    (void)rv::image::read_exr(path);
    FAIL("expected rv::Error");
  } catch (const rv::Error& error) {
    CHECK(error.context().file == path.string());
    CHECK(error.context().field == "B");
    CHECK(error.context().expected.find("FLOAT") != std::string::npos);
    MESSAGE(std::string(error.what()));
  }
  CHECK_THROWS_WITH_AS((void)rv::image::read_exr_header(path), doctest::Contains("'B'"), rv::Error);
}

TEST_CASE("a RenderView EXR without a mask channel is an error naming the mask") {
  const auto dir = fresh_dir("exr-missing-mask");
  const auto path = dir / "no-mask.exr";
  write_raw_exr(path, {"R", "G", "B"}, {"mask.saturated"}, kRgbAttributes, 1);
  CHECK_THROWS_WITH_AS((void)rv::image::read_exr(path), doctest::Contains("mask.invalid"),
                       rv::Error);
}

TEST_CASE("bad RenderView attributes are errors naming the attribute") {
  const auto dir = fresh_dir("exr-bad-attributes");
  SUBCASE("unsupported version") {
    write_raw_exr(dir / "v2.exr", {"R", "G", "B"}, kMasks, kRgbAttributes, 2);
    CHECK_THROWS_WITH_AS((void)rv::image::read_exr(dir / "v2.exr"),
                         doctest::Contains("renderview.format_version"), rv::Error);
  }
  SUBCASE("malformed band list") {
    write_raw_exr(dir / "bands.exr", {"R"}, kMasks,
                  {{"renderview.bands", "[{"}, {"renderview.metadata", "{}"}}, 1);
    CHECK_THROWS_WITH_AS((void)rv::image::read_exr(dir / "bands.exr"),
                         doctest::Contains("renderview.bands"), rv::Error);
  }
  SUBCASE("bands without a version") {
    write_raw_exr(dir / "noversion.exr", {"R", "G", "B"}, kMasks, kRgbAttributes, 0);
    CHECK_THROWS_WITH_AS((void)rv::image::read_exr(dir / "noversion.exr"),
                         doctest::Contains("renderview.format_version"), rv::Error);
  }
}

TEST_CASE("a plain EXR from another tool reads with its channels as bands of unknown unit") {
  const auto dir = fresh_dir("exr-plain");
  write_raw_exr(dir / "plain.exr", {"B", "G", "R"}, {}, {}, 0);
  const auto image = rv::image::read_exr(dir / "plain.exr");
  CHECK(image.band_names() == std::vector<std::string>{"B", "G", "R"});  // EXR order
  CHECK(image.band("R").unit == "unknown");
  CHECK(image.at(1, 1, "G") == 0.5F);
  CHECK(image.invalid_count() == 0);
  CHECK(rv::image::read_exr_header(dir / "plain.exr").format_version == 0);
}

TEST_CASE("a file that is not an EXR, or does not exist, is an error naming it") {
  const auto dir = fresh_dir("exr-not-exr");
  const auto path = dir / "notes.exr";
  std::ofstream(path) << "this is not an image\n";
  CHECK_THROWS_WITH_AS((void)rv::image::read_exr(path), doctest::Contains(path.string().c_str()),
                       rv::Error);
  CHECK_THROWS_WITH_AS((void)rv::image::read_exr_header(path),
                       doctest::Contains("not an OpenEXR file"), rv::Error);
  CHECK_THROWS_WITH_AS((void)rv::image::read_exr(dir / "absent.exr"),
                       doctest::Contains("absent.exr"), rv::Error);

  // A truncated EXR: the magic number is right but the rest is cut off.
  rv::image::write_exr(dir / "whole.exr", sample_image());
  const auto size = fs::file_size(dir / "whole.exr");
  fs::copy_file(dir / "whole.exr", dir / "cut.exr");
  fs::resize_file(dir / "cut.exr", size / 2);
  CHECK_THROWS_WITH_AS((void)rv::image::read_exr(dir / "cut.exr"), doctest::Contains("cut.exr"),
                       rv::Error);
}

TEST_CASE("a failed EXR write leaves no temporary file and keeps an earlier file") {
  const auto dir = fresh_dir("exr-failed-write");
  SUBCASE("missing directory") {
    CHECK_THROWS_WITH_AS(rv::image::write_exr(dir / "nowhere" / "sky.exr", sample_image()),
                         doctest::Contains("nowhere"), rv::Error);
    CHECK(entries(dir).empty());
  }
  SUBCASE("inconsistent plane sizes") {
    rv::image::write_exr(dir / "sky.exr", sample_image());
    const auto before = fs::file_size(dir / "sky.exr");
    auto image = sample_image();
    image.plane("b550").pop_back();
    CHECK_THROWS_WITH_AS(rv::image::write_exr(dir / "sky.exr", image), doctest::Contains("b550"),
                         rv::Error);
    CHECK(entries(dir) == std::vector<std::string>{"sky.exr"});
    CHECK(fs::file_size(dir / "sky.exr") == before);
  }
  SUBCASE("the final rename fails after the whole file was written") {
    fs::create_directories(dir / "taken.exr" / "child");  // a non-empty directory
    CHECK_THROWS_WITH_AS(rv::image::write_exr(dir / "taken.exr", sample_image()),
                         doctest::Contains("taken.exr"), rv::Error);
    CHECK(entries(dir) == std::vector<std::string>{"taken.exr"});
  }
}
