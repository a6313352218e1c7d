// Real data: the ten 1280×1024 parabolic-mirror chessboard images of Mei's toolbox and the
// 15 views of OpenCV's omnidir sample (../shared/data/omni, not in a fresh clone: the tests
// skip with a message when it is absent). Our calibration must reach an RMS at least as good
// as cv::omnidir::calibrate on exactly the same corners and views, run in the same test.
#include <doctest/doctest.h>
#include <opencv2/core.hpp>
#include <opencv2/core/persistence.hpp>

#include <spdlog/fmt/fmt.h>
#include <filesystem>
#include <string>

#include "omnidir_reference.hpp"
#include "rv/calib/mirror/chessboard_corners.hpp"
#include "rv/calib/mirror/mirror_calibration.hpp"
#include "rv/calib/mirror/rim_circle.hpp"

using namespace rv::calib::mirror;
namespace fs = std::filesystem;

namespace {

const fs::path kOmni = RV_SHARED_OMNI_DIR;
constexpr double kSquareM = 0.030;  // unknown for these images; pixel RMS does not depend on it
// OpenCV's LM and ours stop at slightly different points of the same minimum: allow 1e-6 px.
constexpr double kRmsEpsilonPx = 1e-6;

std::vector<fs::path> mei_images() {
  std::vector<fs::path> images;
  for (int i = 1; i <= 10; ++i)
    images.push_back(kOmni / fmt::format("mei-parabolic-{:03d}.jpg", i));
  return images;
}

std::vector<CalibrationView> views_at(const std::vector<CalibrationView>& views,
                                      const std::vector<int>& indices) {
  std::vector<CalibrationView> out;
  for (int i : indices)
    out.push_back(views[static_cast<std::size_t>(i)]);
  return out;
}

}  // namespace

TEST_CASE(
    "Mei parabolic-mirror images: our RMS is at least as good as cv::omnidir on the same corners") {
  if (!fs::exists(kOmni / "mei-parabolic-001.jpg")) {
    MESSAGE("skipped: " << kOmni << " is not here (it comes with ../shared/data)");
    return;
  }
  const PatternSize pattern{8, 6};
  std::vector<CalibrationView> views;
  int width = 0, height = 0;
  for (const fs::path& image : mei_images()) {
    const BoardView board = detect_chessboard(image, pattern);
    MESSAGE(image.filename().string() << ": " << std::string(board.found ? "found" : "FAILED")
                                      << " (" << board.reason << ")");
    width = board.width_px;
    height = board.height_px;
    if (!board.found)
      continue;
    views.push_back({image.filename().string(), board_points(pattern, kSquareM), board.corners});
  }
  CHECK(width == 1280);
  CHECK(height == 1024);
  // The detector must find the board in most of the ten images (all ten are good captures).
  REQUIRE(views.size() >= 8);

  const RimSearch rim = find_rim_circle(mei_images().front());
  MESSAGE("rim: " << rim.reason);
  CalibrationOptions options;
  if (rim.circle) {
    MESSAGE("rim circle centre (" << rim.circle->centre_u_px << ", " << rim.circle->centre_v_px
                                  << ") radius " << rim.circle->radius_px << " px, coverage "
                                  << rim.circle->coverage);
    options.principal_point_start = PixelUv{rim.circle->centre_u_px, rim.circle->centre_v_px};
  }
  const MirrorCalibration ours_all = calibrate_unified(views, width, height, options);
  MESSAGE(fmt::format(
      "ours, all {} detected views: RMS {:.4f} px, xi {:.4f}, gamma {:.2f} {:.2f}, pp ({:.2f}, "
      "{:.2f})",
      ours_all.views.size(), ours_all.rms_px, ours_all.intrinsics.xi, ours_all.intrinsics.gamma1_px,
      ours_all.intrinsics.gamma2_px, ours_all.intrinsics.u0_px, ours_all.intrinsics.v0_px));

  const rv::test::OmnidirResult cv_result =
      rv::test::run_omnidir(views, width, height, cv::omnidir::CALIB_FIX_SKEW);
  MESSAGE(
      fmt::format("cv::omnidir: {} of {} views kept, returned {:.4f}, recomputed RMS {:.4f} px, xi "
                  "{:.4f}, f {:.2f} {:.2f}, c ({:.2f}, {:.2f})",
                  cv_result.used.size(), views.size(), cv_result.returned_rms, cv_result.rms_px,
                  cv_result.xi, cv_result.fx, cv_result.fy, cv_result.cx, cv_result.cy));
  std::string kept;
  for (int i : cv_result.used)
    kept += views[static_cast<std::size_t>(i)].name + " ";
  MESSAGE("cv::omnidir kept: " << kept);
  // OpenCV drops views whose initial error (principal point at the image centre) exceeds 100 px.
  REQUIRE(cv_result.used.size() >= 3);
  // Same views as OpenCV kept.
  const MirrorCalibration ours =
      calibrate_unified(views_at(views, cv_result.used), width, height, options);
  MESSAGE(fmt::format("ours on OpenCV's {} views: RMS {:.9f} px vs OpenCV {:.9f} px",
                      ours.views.size(), ours.rms_px, cv_result.rms_px));
  CHECK(ours.views.size() == cv_result.used.size());
  CHECK(ours.rms_px <= cv_result.rms_px + kRmsEpsilonPx);
  // A sub-pixel fit: the corners are good to a few tenths of a pixel.
  CHECK(ours.rms_px < 1.0);
  CHECK(ours.covariance_ok);

  // The same corners moved 100 px right, as for a mirror imaged off the sensor centre, and no
  // rim to start from: the initialisation searches the principal point around the image centre
  // and reaches the same minimum (RMS unchanged to 1e-6 px, principal point moved by 100 px).
  std::vector<CalibrationView> shifted = views;
  for (CalibrationView& v : shifted)
    for (Corner& c : v.image)
      c.u_px += 100.0;
  const MirrorCalibration moved = calibrate_unified(shifted, width, height, CalibrationOptions{});
  MESSAGE(
      fmt::format("shifted 100 px, no rim: RMS {:.9f} px over {} views, pp ({:.2f}, {:.2f}), "
                  "initial pp ({:.2f}, {:.2f})",
                  moved.rms_px, moved.views.size(), moved.intrinsics.u0_px, moved.intrinsics.v0_px,
                  moved.principal_point_initial.u_px, moved.principal_point_initial.v_px));
  CHECK(moved.views.size() == ours_all.views.size());
  CHECK(moved.rms_px == doctest::Approx(ours_all.rms_px).epsilon(1e-6));
  CHECK(moved.intrinsics.u0_px - ours_all.intrinsics.u0_px == doctest::Approx(100.0).epsilon(1e-4));
  const rv::test::OmnidirResult cv_moved =
      rv::test::run_omnidir(shifted, width, height, cv::omnidir::CALIB_FIX_SKEW);
  MESSAGE(fmt::format("cv::omnidir on the shifted corners: {} of {} views kept, RMS {:.6f} px",
                      cv_moved.used.size(), shifted.size(), cv_moved.rms_px));
  if (cv_moved.used.size() >= 3) {
    const MirrorCalibration same =
        calibrate_unified(views_at(shifted, cv_moved.used), width, height, CalibrationOptions{});
    CHECK(same.rms_px <= cv_moved.rms_px + kRmsEpsilonPx);
  }
}

TEST_CASE(
    "OpenCV omnidir sample corners: our RMS is at least as good as cv::omnidir on the same views") {
  const fs::path file = kOmni / "opencv-omni-calib-data.xml";
  if (!fs::exists(file)) {
    MESSAGE("skipped: " << file << " is not here (it comes with ../shared/data)");
    return;
  }
  cv::FileStorage storage(file.string(), cv::FileStorage::READ);
  REQUIRE(storage.isOpened());
  std::vector<cv::Mat> object_points, image_points;
  storage["objectPoints"] >> object_points;
  storage["imagePoints"] >> image_points;
  cv::Size image_size;
  storage["imageSize"] >> image_size;
  REQUIRE(object_points.size() == 15);
  REQUIRE(image_points.size() == 15);
  const int width = image_size.width, height = image_size.height;
  CHECK(width == 1280);
  CHECK(height == 960);
  std::vector<CalibrationView> views;
  bool planar = true;
  for (std::size_t v = 0; v < object_points.size(); ++v) {
    cv::Mat obj, img;
    object_points[v].convertTo(obj, CV_64F);
    image_points[v].convertTo(img, CV_64F);
    obj = obj.reshape(1,
                      static_cast<int>(obj.total() * static_cast<std::size_t>(obj.channels()) / 3));
    img = img.reshape(1,
                      static_cast<int>(img.total() * static_cast<std::size_t>(img.channels()) / 2));
    CalibrationView view;
    view.name = fmt::format("view {}", v);
    for (int i = 0; i < obj.rows; ++i) {
      planar = planar && obj.at<double>(i, 2) == 0.0;
      view.board.push_back({obj.at<double>(i, 0), obj.at<double>(i, 1)});
      view.image.push_back({img.at<double>(i, 0), img.at<double>(i, 1)});
    }
    views.push_back(view);
  }
  REQUIRE(planar);  // every object point has z = 0
  const rv::test::OmnidirResult cv_result =
      rv::test::run_omnidir(views, width, height, cv::omnidir::CALIB_FIX_SKEW);
  MESSAGE(fmt::format(
      "cv::omnidir: {} of {} views kept, returned {:.4f}, recomputed RMS {:.6f} px, xi {:.4f}",
      cv_result.used.size(), views.size(), cv_result.returned_rms, cv_result.rms_px, cv_result.xi));
  REQUIRE(cv_result.used.size() >= 3);
  // No rim image here: the initialisation starts at the image centre and searches around it.
  const MirrorCalibration ours_all = calibrate_unified(views, width, height, CalibrationOptions{});
  MESSAGE(fmt::format("ours, all {} views: RMS {:.6f} px, xi {:.4f}, {} rejected",
                      ours_all.views.size(), ours_all.rms_px, ours_all.intrinsics.xi,
                      ours_all.rejected.size()));
  const MirrorCalibration ours =
      calibrate_unified(views_at(views, cv_result.used), width, height, CalibrationOptions{});
  MESSAGE(fmt::format("ours on OpenCV's {} views: RMS {:.9f} px vs OpenCV {:.9f} px",
                      ours.views.size(), ours.rms_px, cv_result.rms_px));
  CHECK(ours.views.size() == cv_result.used.size());
  CHECK(ours.rms_px <= cv_result.rms_px + kRmsEpsilonPx);
  CHECK(ours.rms_px < 1.0);
}
