#pragma once
// OpenCV's cv::omnidir::calibrate (opencv_contrib ccalib, Mei's model as implemented by
// Li Baisheng, GSoC 2015) run on given corners, for comparison with rv_calib_mirror in the
// same test. The RMS is recomputed here from OpenCV's own projection (cv::omnidir::projectPoints)
// with OpenCV's parameters, with the same definition as ours: √(Σ‖Δuv‖² / N) over the views
// OpenCV kept.
#include <opencv2/ccalib/omnidir.hpp>
#include <opencv2/core.hpp>

#include <cmath>
#include <vector>

#include "rv/calib/mirror/mirror_calibration.hpp"

namespace rv::test {

struct OmnidirResult {
  double returned_rms = 0;  // what cv::omnidir::calibrate returned
  double rms_px = 0;        // recomputed as above
  std::vector<int> used;    // indices (into the input) of the views OpenCV kept
  double xi = 0, fx = 0, fy = 0, cx = 0, cy = 0, skew = 0;
};

inline OmnidirResult run_omnidir(const std::vector<calib::mirror::CalibrationView>& views,
                                 int width, int height, int flags) {
  std::vector<cv::Mat> object_points, image_points;
  for (const auto& v : views) {
    cv::Mat obj(1, static_cast<int>(v.board.size()), CV_64FC3),
        img(1, static_cast<int>(v.image.size()), CV_64FC2);
    for (int i = 0; i < obj.cols; ++i) {
      const auto k = static_cast<std::size_t>(i);
      obj.at<cv::Vec3d>(0, i) = cv::Vec3d(v.board[k].x_m, v.board[k].y_m, 0.0);
      img.at<cv::Vec2d>(0, i) = cv::Vec2d(v.image[k].u_px, v.image[k].v_px);
    }
    object_points.push_back(obj);
    image_points.push_back(img);
  }
  cv::Mat k, d, xi, idx;
  std::vector<cv::Mat> rvecs, tvecs;
  OmnidirResult r;
  r.returned_rms = cv::omnidir::calibrate(
      object_points, image_points, cv::Size(width, height), k, xi, d, rvecs, tvecs, flags,
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 300, 1e-10), idx);
  r.xi = xi.at<double>(0);
  r.fx = k.at<double>(0, 0);
  r.fy = k.at<double>(1, 1);
  r.cx = k.at<double>(0, 2);
  r.cy = k.at<double>(1, 2);
  r.skew = k.at<double>(0, 1);
  double sum2 = 0;
  std::size_t n = 0;
  for (int j = 0; j < static_cast<int>(idx.total()); ++j) {
    const int view = idx.at<int>(j);
    r.used.push_back(view);
    cv::Mat projected;
    cv::omnidir::projectPoints(object_points[static_cast<std::size_t>(view)], projected,
                               rvecs[static_cast<std::size_t>(j)],
                               tvecs[static_cast<std::size_t>(j)], k, r.xi, d);
    const cv::Mat& observed = image_points[static_cast<std::size_t>(view)];
    for (int i = 0; i < observed.cols; ++i) {
      const cv::Vec2d e = projected.at<cv::Vec2d>(0, i) - observed.at<cv::Vec2d>(0, i);
      sum2 += e.dot(e);
      ++n;
    }
  }
  r.rms_px = n ? std::sqrt(sum2 / static_cast<double>(n)) : 0.0;
  return r;
}

}  // namespace rv::test
