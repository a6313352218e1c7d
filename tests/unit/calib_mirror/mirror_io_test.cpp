// The calibration file (round trip, strict reading), the run report, the pattern parser and
// the rim circle on a synthetic image with a known circle.
#include <doctest/doctest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <fstream>
#include <random>

#include "rv/calib/mirror/chessboard_corners.hpp"
#include "rv/calib/mirror/mirror_calibration_json.hpp"
#include "rv/calib/mirror/mirror_orientation.hpp"
#include "rv/calib/mirror/rim_circle.hpp"
#include "rv/core/error.hpp"

using namespace rv::calib::mirror;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("rv_test_calib_mirror_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

MirrorCalibration example() {
  MirrorCalibration c;
  c.intrinsics = {0.99, 297.1, 297.4, 642.9, 521.5, 0.0, -0.067, 0.0053, 8.9e-4, -5.3e-6};
  c.sigma = {0.13, 20.7, 20.7, 0.63, 0.61, 0.0, 0.056, 0.0079, 2.6e-4, 1.7e-4};
  c.fixed = {"skew"};
  c.width_px = 1280;
  c.height_px = 1024;
  c.rms_px = 0.3775;
  c.corners = 480;
  c.views.push_back({"a.jpg", {0.1, 0.2, 0.3}, {0.01, 0.02, 0.2}, 0.3, 48});
  c.iterations = {
      {0, 8.0, 4.0, 0.001, 0.0}, {1, 0.5, 1.0, 0.002, 0.1}, {2, 0.03, 0.3775, 0.003, 0.01}};
  return c;
}

}  // namespace

TEST_CASE("the calibration file reads back what was written") {
  const nlohmann::json j = to_json(example(), {{"square_mm", 30}});
  CHECK(j["schema"] == "rv.calib.mirror");
  CHECK(j["schema_version"] == 1);
  CHECK(j["intrinsics"]["skew"]["fixed"] == true);
  const MirrorCalibrationFile back =
      mirror_calibration_from_json(nlohmann::json::parse(j.dump()), "m.json");
  CHECK(back.intrinsics.xi == 0.99);
  CHECK(back.intrinsics.gamma2_px == 297.4);
  CHECK(back.intrinsics.p2 == -5.3e-6);
  CHECK(back.sigma.u0_px == 0.63);
  CHECK(back.width_px == 1280);
  CHECK(back.rms_px == 0.3775);
}

TEST_CASE("a damaged calibration file is an error naming the field") {
  nlohmann::json j = to_json(example(), nlohmann::json::object());
  nlohmann::json wrong = j;
  wrong["schema"] = "rv.calib.ptc";
  CHECK_THROWS_WITH_AS(mirror_calibration_from_json(wrong, "m.json"),
                       doctest::Contains("m.json: field 'schema'"), rv::Error);
  wrong = j;
  wrong["schema_version"] = 2;
  CHECK_THROWS_WITH_AS(mirror_calibration_from_json(wrong, "m.json"),
                       doctest::Contains("schema_version"), rv::Error);
  wrong = j;
  wrong["intrinsics"].erase("k2");
  CHECK_THROWS_WITH_AS(mirror_calibration_from_json(wrong, "m.json"),
                       doctest::Contains("intrinsics.k2"), rv::Error);
  wrong = j;
  wrong["intrinsics"]["xi"]["value"] = "one";  // NaN is written as null by JSON writers: same path
  CHECK_THROWS_WITH_AS(mirror_calibration_from_json(wrong, "m.json"),
                       doctest::Contains("intrinsics.xi.value"), rv::Error);
  wrong = j;
  wrong["intrinsics"]["gamma1_px"]["value"] = -3.0;
  CHECK_THROWS_WITH_AS(mirror_calibration_from_json(wrong, "m.json"), doctest::Contains("gamma"),
                       rv::Error);
  CHECK_THROWS_WITH_AS(read_mirror_calibration("/nonexistent/m.json"),
                       doctest::Contains("cannot open"), rv::Error);
}

TEST_CASE("the report writes the convergence files and the view table") {
  const fs::path dir = scratch("report");
  const auto files = write_mirror_report(example(), dir);
  REQUIRE(files.size() == 4);
  for (const fs::path& f : files)
    CHECK(fs::file_size(f) > 0);
  CHECK(fs::exists(dir / "mirror-convergence.png"));
  CHECK_THROWS_WITH_AS(write_mirror_report(example(), dir / "missing"),
                       doctest::Contains("report directory"), rv::Error);
}

TEST_CASE("pattern sizes parse strictly") {
  const PatternSize p = parse_pattern_size("8x6", "--pattern");
  CHECK(p.columns == 8);
  CHECK(p.rows == 6);
  CHECK(parse_pattern_size("9X7", "--pattern").rows == 7);
  for (const char* bad : {"8", "x6", "8x", "8x6x2", "1x6", "8x-6", "8 x6", "65x6", "axb", ""})
    CHECK_THROWS_WITH_AS(parse_pattern_size(bad, "--pattern"),
                         doctest::Contains("field '--pattern'"), rv::Error);
  CHECK_THROWS_AS(board_points({8, 6}, 0.0), rv::Error);
  CHECK(board_points({8, 6}, 0.03).size() == 48);
  CHECK(board_points({8, 6}, 0.03)[9].x_m == doctest::Approx(0.03));
}

TEST_CASE("the rim circle of a synthetic mirror image is found to a fraction of a pixel") {
  const fs::path dir = scratch("rim");
  // A bright disc off the image centre on a dark background, with a dark chessboard-like
  // clutter of edges inside it (8× sub-pixel drawing via the shift argument).
  cv::Mat image(1024, 1280, CV_8UC1, cv::Scalar(20));
  const double cu = 700.25, cv_ = 480.75, radius = 330.5;
  constexpr int kShift = 3;
  cv::circle(image, cv::Point(static_cast<int>(cu * 8), static_cast<int>(cv_ * 8)),
             static_cast<int>(radius * 8), cv::Scalar(200), cv::FILLED, cv::LINE_AA, kShift);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> offset(-150.0, 150.0);
  for (int i = 0; i < 12; ++i) {
    const cv::Point a(static_cast<int>(cu + offset(random)),
                      static_cast<int>(cv_ + offset(random)));
    cv::rectangle(image, a, a + cv::Point(30, 30), cv::Scalar(40), cv::FILLED);
  }
  const fs::path file = dir / "mirror.png";
  REQUIRE(cv::imwrite(file.string(), image));
  const RimSearch rim = find_rim_circle(file);
  REQUIRE(rim.circle.has_value());
  // Canny localises an anti-aliased step edge to ~0.1 px; the Kåsa fit averages thousands of
  // edge points: 0.3 px bounds both centre and radius.
  CHECK(rim.circle->centre_u_px == doctest::Approx(cu).epsilon(0.3 / cu));
  CHECK(rim.circle->centre_v_px == doctest::Approx(cv_).epsilon(0.3 / cv_));
  CHECK(std::abs(rim.circle->radius_px - radius) <
        1.0);  // Canny's edge sits half a pixel inside or out
  CHECK(rim.circle->coverage > 0.95);

  const fs::path blank = dir / "blank.png";
  REQUIRE(cv::imwrite(blank.string(), cv::Mat(200, 300, CV_8UC1, cv::Scalar(90))));
  const RimSearch none = find_rim_circle(blank);
  CHECK_FALSE(none.circle.has_value());
  CHECK(none.reason == "too few edges in the image");
  CHECK_THROWS_WITH_AS(find_rim_circle(dir / "nope.png"), doctest::Contains("cannot read image"),
                       rv::Error);
}

TEST_CASE("the orientation to unwarp with: the file's for its role, else the nominal one") {
  using namespace rv::calib::mirror;
  const fs::path dir = scratch("orientation");
  const fs::path down = dir / "down.json";
  {
    std::ofstream out(down);
    out << to_json(nominal_orientation(MirrorRole::down), nullptr).dump();
  }
  CHECK(orientation_or_nominal(down, MirrorRole::down).role == MirrorRole::down);
  CHECK(orientation_or_nominal(down, std::nullopt).role == MirrorRole::down);
  CHECK_THROWS_WITH_AS(orientation_or_nominal(down, MirrorRole::up),
                       doctest::Contains("orientation file for the other mirror"), rv::Error);
  const MirrorOrientation nominal = orientation_or_nominal(std::nullopt, MirrorRole::up);
  CHECK(nominal.role == MirrorRole::up);
  CHECK(nominal.world_to_camera[2][2] == -1.0);  // the sky camera looks down into its mirror
  CHECK_THROWS_WITH_AS(orientation_or_nominal(std::nullopt, std::nullopt),
                       doctest::Contains("field 'orientation'"), rv::Error);
}
