#include "rv/report/line_plot.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "report_test_support.hpp"
#include "rv/core/error.hpp"

namespace {

using rv::report::PlotSpec;
using rv::report::Series;
using rv::report::test::ScratchDir;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Pixels within `tolerance` (per channel) of a BGR colour, inside `region`.
int count_colour(const cv::Mat& img, cv::Rect region, cv::Vec3b bgr, int tolerance = 40) {
  int count = 0;
  for (int y = region.y; y < region.br().y; ++y)
    for (int x = region.x; x < region.br().x; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      if (std::abs(p[0] - bgr[0]) <= tolerance && std::abs(p[1] - bgr[1]) <= tolerance &&
          std::abs(p[2] - bgr[2]) <= tolerance)
        ++count;
    }
  return count;
}

// Strongly coloured (not white, grey or black) pixels: those come from a series, never from
// the frame, grid or text.
int count_saturated(const cv::Mat& img, cv::Rect region) {
  int count = 0;
  for (int y = region.y; y < region.br().y; ++y)
    for (int x = region.x; x < region.br().x; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
      if (hi - lo > 60)
        ++count;
    }
  return count;
}

const cv::Vec3b kFirstColour(180, 119, 31);   // palette entry 0 (BGR)
const cv::Vec3b kSecondColour(14, 127, 255);  // palette entry 1

Series diagonal(std::string name, double scale) {
  return {.name = std::move(name),
          .x = {1e-3, 1e-2, 1e-1, 1.0, 10.0},
          .y = {scale, scale * 1e-2, scale * 1e-4, scale * 1e-6, scale * 1e-8},
          .point_labels = {}};
}

}  // namespace

TEST_CASE(
    "report: a log-log plot is written as a PNG of the requested size with data in the middle") {
  ScratchDir dir;
  const auto path = dir / "plot.png";
  const PlotSpec spec{.title = "error against run time",
                      .x_label = "run time (s)",
                      .y_label = "max relative error",
                      .log_x = true,
                      .log_y = true,
                      .width_px = 640,
                      .height_px = 420};
  const auto stats = rv::report::write_line_plot_png(path, spec, {diagonal("error", 1.0)});
  CHECK(stats.points_drawn == 5);
  CHECK(stats.points_skipped == 0);

  const cv::Mat img = cv::imread(path.string(), cv::IMREAD_COLOR);
  REQUIRE_FALSE(img.empty());
  CHECK(img.cols == 640);
  CHECK(img.rows == 420);
  // The corner is background, the middle is crossed by the series.
  CHECK(img.at<cv::Vec3b>(0, 0) == cv::Vec3b(255, 255, 255));
  const cv::Rect middle(img.cols / 4, img.rows / 4, img.cols / 2, img.rows / 2);
  CHECK(count_saturated(img, middle) > 100);
  CHECK(count_colour(img, middle, kFirstColour) > 100);
  // Text (title, labels) is drawn in black somewhere.
  CHECK(count_colour(img, cv::Rect(0, 0, img.cols, img.rows), cv::Vec3b(0, 0, 0), 10) > 200);
  CHECK(dir.temporaries().empty());
  CHECK(dir.entries().size() == 1);
}

TEST_CASE("report: each series gets its own colour") {
  ScratchDir dir;
  const auto path = dir / "two.png";
  rv::report::write_line_plot_png(path, {.title = "two", .log_x = true, .log_y = true},
                                  {diagonal("first", 1.0), diagonal("second", 1e3)});
  const cv::Mat img = cv::imread(path.string(), cv::IMREAD_COLOR);
  REQUIRE_FALSE(img.empty());
  CHECK(img.cols == 900);
  CHECK(img.rows == 600);
  const cv::Rect all(0, 0, img.cols, img.rows);
  CHECK(count_colour(img, all, kFirstColour) > 200);
  CHECK(count_colour(img, all, kSecondColour) > 200);
}

TEST_CASE("report: points that a log axis cannot show are skipped and counted") {
  const Series s{.name = "s",
                 .x = {1.0, 2.0, 3.0, 4.0, 5.0, 6.0, kInf},
                 .y = {1e-3, 0.0, -1.0, kNaN, 1e-1, 1e-2, 1.0},
                 .point_labels = {}};
  SUBCASE("log y") {
    const auto plot = rv::report::encode_line_plot_png({.log_y = true}, {s}, "t");
    CHECK(plot.stats.points_drawn == 3);
    CHECK(plot.stats.points_skipped == 4);  // 0, -1, NaN, and x = inf
    CHECK_FALSE(plot.png.empty());
  }
  SUBCASE("linear y keeps zero and negative values") {
    const auto plot = rv::report::encode_line_plot_png({}, {s}, "t");
    CHECK(plot.stats.points_drawn == 5);
    CHECK(plot.stats.points_skipped == 2);  // NaN, and x = inf
  }
  SUBCASE("log x skips non-positive x") {
    const Series t{.name = "t", .x = {0.0, -2.0, 1.0}, .y = {1.0, 2.0, 3.0}, .point_labels = {}};
    const auto plot = rv::report::encode_line_plot_png({.log_x = true}, {t}, "t");
    CHECK(plot.stats.points_drawn == 1);
    CHECK(plot.stats.points_skipped == 2);
  }
}

TEST_CASE("report: a plot with nothing drawable is an error naming the plot, and writes nothing") {
  ScratchDir dir;
  const auto path = dir / "empty.png";
  { std::ofstream(path) << "earlier"; }
  const Series zeros{.name = "z", .x = {1.0, 2.0}, .y = {0.0, kNaN}, .point_labels = {}};
  const PlotSpec spec{.title = "all zero", .log_y = true};
  try {
    rv::report::write_line_plot_png(path, spec, {zeros});
    FAIL("expected rv::Error");
  } catch (const rv::Error& e) {
    const std::string what = e.what();
    CHECK(what.find(path.string()) != std::string::npos);
    CHECK(what.find("'all zero'") != std::string::npos);
    CHECK(what.find("no drawable point") != std::string::npos);
  }
  CHECK_THROWS_AS(rv::report::write_line_plot_png(path, spec, {}), rv::Error);
  std::ifstream in(path);
  std::string content;
  in >> content;
  CHECK(content == "earlier");  // the earlier file is untouched
  CHECK(dir.temporaries().empty());
  CHECK(dir.entries().size() == 1);
}

TEST_CASE("report: malformed input is rejected") {
  const Series ragged{.name = "ragged", .x = {1.0, 2.0}, .y = {1.0}, .point_labels = {}};
  CHECK_THROWS_WITH_AS(rv::report::encode_line_plot_png({}, {ragged}, "p"),
                       doctest::Contains("series[0] 'ragged'"), rv::Error);
  const Series labels{.name = "l", .x = {1.0, 2.0}, .y = {1.0, 2.0}, .point_labels = {"a"}};
  CHECK_THROWS_AS(rv::report::encode_line_plot_png({}, {labels}, "p"), rv::Error);
  const Series ok{.name = "ok", .x = {1.0}, .y = {1.0}, .point_labels = {}};
  CHECK_THROWS_WITH_AS(rv::report::encode_line_plot_png({.width_px = 10}, {ok}, "p"),
                       doctest::Contains("width_px"), rv::Error);
  CHECK_THROWS_AS(rv::report::encode_line_plot_png({.height_px = 100000}, {ok}, "p"), rv::Error);
  ScratchDir dir;
  CHECK_THROWS_AS(rv::report::write_line_plot_png(dir / "missing" / "p.png", {}, {ok}), rv::Error);
  CHECK(dir.entries().empty());
}

TEST_CASE("report: extreme ranges still give a plot") {
  SUBCASE("a single point") {
    const Series one{.name = "one", .x = {3.0}, .y = {7.0}, .point_labels = {"only"}};
    CHECK(rv::report::encode_line_plot_png({}, {one}, "p").stats.points_drawn == 1);
    CHECK(rv::report::encode_line_plot_png({.log_x = true, .log_y = true}, {one}, "p")
              .stats.points_drawn == 1);
  }
  SUBCASE("constant zero on a linear axis") {
    const Series flat{.name = "flat", .x = {0.0, 0.0}, .y = {0.0, 0.0}, .point_labels = {}};
    CHECK(rv::report::encode_line_plot_png({}, {flat}, "p").stats.points_drawn == 2);
  }
  SUBCASE("a span far below the values' precision") {
    const Series tiny{
        .name = "tiny", .x = {1.0, 1.0 + 2e-16}, .y = {1.0, 1.0 + 4e-16}, .point_labels = {}};
    CHECK(rv::report::encode_line_plot_png({}, {tiny}, "p").stats.points_drawn == 2);
  }
  SUBCASE("six hundred decades on log axes") {
    const Series wide{
        .name = "wide", .x = {1e-300, 1e300}, .y = {5e-324, 1e308}, .point_labels = {}};
    CHECK(rv::report::encode_line_plot_png({.log_x = true, .log_y = true}, {wide}, "p")
              .stats.points_drawn == 2);
  }
  SUBCASE("a linear span that overflows a double is an error, not garbage") {
    const Series huge{.name = "huge", .x = {-1e308, 1e308}, .y = {1.0, 2.0}, .point_labels = {}};
    CHECK_THROWS_WITH_AS(rv::report::encode_line_plot_png({}, {huge}, "p"),
                         doctest::Contains("log axis"), rv::Error);
  }
  SUBCASE("a very large image") {
    const auto plot = rv::report::encode_line_plot_png(
        {.title = "big", .width_px = 4000, .height_px = 3000}, {diagonal("d", 1.0)}, "p");
    const cv::Mat img = cv::imdecode(plot.png, cv::IMREAD_COLOR);
    CHECK(img.cols == 4000);
    CHECK(img.rows == 3000);
  }
}

TEST_CASE("report: labels with symbols are spelt in the ASCII the plot's font draws") {
  CHECK(rv::report::plot_text("s²/n") == "s^2/n");
  CHECK(rv::report::plot_text("±2σ band, 35 μs, 90°") == "+/-2sigma band, 35 mus, 90 deg");
  CHECK(rv::report::plot_text("plain ASCII 1e-3") == "plain ASCII 1e-3");
  // A character with no spelling is one '?', whatever its length in UTF-8 (é, ℃, 🙂).
  CHECK(rv::report::plot_text("é℃🙂") == "???");
  // A truncated sequence ends the text rather than reading past it.
  CHECK(rv::report::plot_text(std::string("a\xCF", 2)) == "a?");
}
