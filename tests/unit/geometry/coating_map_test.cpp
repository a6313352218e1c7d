// Coating maps: nearest-texel lookup with wrapping and the v = 0 bottom row, the PNG round
// trip, and refusals (colour images, indices beyond the coating list, missing files).
#include <doctest/doctest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <string>

#include "rv/core/error.hpp"
#include "rv/geometry/coating_map.hpp"
#include "scratch_dir.hpp"

namespace rv::geometry {
namespace {

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const rv::Error& e) {
    return e.what();
  }
  return "";
}

// 4 × 2 map, rows top first: top row 0 1 2 3, bottom row 4 5 6 7.
CoatingMap small_map() {
  return CoatingMap(4, 2, {0, 1, 2, 3, 4, 5, 6, 7});
}

TEST_CASE("lookup: nearest texel, v = 0 at the bottom row, wrapping in both directions") {
  const CoatingMap m = small_map();
  CHECK(m.index_at(0.1F, 0.1F) == 4);    // bottom-left
  CHECK(m.index_at(0.1F, 0.9F) == 0);    // top-left
  CHECK(m.index_at(0.9F, 0.9F) == 3);    // top-right
  CHECK(m.index_at(0.30F, 0.25F) == 5);  // column 1 (0.25 .. 0.5), bottom row
  CHECK(m.index_at(0.25F, 0.5F) == 1);   // texel edges belong to the texel above/right
  // Wrapping (repeat): +1 and −1 tiles land on the same texel; a tiny negative s is the last
  // column, not one past it.
  CHECK(m.index_at(1.1F, 0.1F) == 4);
  CHECK(m.index_at(-0.9F, -0.9F) == 4);
  CHECK(m.index_at(-1e-9F, 0.1F) == 7);
  CHECK(m.index_at(-0.1F, 1.9F) == 3);
  // Non-finite coordinates read as 0: the bottom-left texel.
  CHECK(m.index_at(NAN, INFINITY) == 4);
}

TEST_CASE("PNG round trip and index fractions") {
  const rv::test::TempDir dir("geometry-coating");
  const CoatingMap m = small_map();
  m.write_png(dir / "map.png");
  CHECK(rv::test::entries(dir) == std::vector<std::string>{"map.png"});
  const CoatingMap back = CoatingMap::load(dir / "map.png", 8);
  CHECK(back.width() == 4);
  CHECK(back.height() == 2);
  for (const float s : {0.1F, 0.4F, 0.6F, 0.9F})
    for (const float t : {0.2F, 0.8F})
      CHECK(back.index_at(s, t) == m.index_at(s, t));
  const std::vector<double> f = back.index_fractions();
  CHECK(f.size() == 256);
  CHECK(f[0] == 0.125);  // one texel in eight: exact in binary
  CHECK(f[7] == 0.125);
  CHECK(f[8] == 0.0);
}

TEST_CASE("refused: indices beyond the coating list, colour and 16-bit images, missing files") {
  const rv::test::TempDir dir("geometry-coating-bad");
  small_map().write_png(dir / "map.png");
  const std::string e = error_of([&] { (void)CoatingMap::load(dir / "map.png", 7); });
  CHECK(e.find("map.png") != std::string::npos);
  CHECK(e.find("out of range") != std::string::npos);
  CHECK(e.find("got 7") != std::string::npos);

  cv::Mat colour(2, 2, CV_8UC3, cv::Scalar(1, 1, 1));
  REQUIRE(cv::imwrite((dir / "colour.png").string(), colour));
  CHECK(error_of([&] { (void)CoatingMap::load(dir / "colour.png", 3); }).find("colour") !=
        std::string::npos);
  cv::Mat deep(2, 2, CV_16UC1, cv::Scalar(1));
  REQUIRE(cv::imwrite((dir / "deep.png").string(), deep));
  CHECK(error_of([&] { (void)CoatingMap::load(dir / "deep.png", 3); }).find("8-bit") !=
        std::string::npos);
  CHECK(error_of([&] { (void)CoatingMap::load(dir / "none.png", 3); }).find("none.png") !=
        std::string::npos);
  CHECK_THROWS_AS(CoatingMap(3, 2, {0, 1, 2}), rv::Error);
}

}  // namespace
}  // namespace rv::geometry
