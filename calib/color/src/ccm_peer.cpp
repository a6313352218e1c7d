#include "rv/calib/ccm_peer.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/mcc/ccm.hpp>

#include "rv/color/delta_e.hpp"
#include "rv/core/error.hpp"

namespace rv::calib {
namespace {

struct CcmRun {
  cv::Mat ccm;
  double loss = 0.0;
};

CcmRun run_ccm(const std::vector<std::array<double, 3>>& x, const std::vector<color::Lab>& lab) {
  cv::Mat src(static_cast<int>(x.size()), 1, CV_64FC3);
  cv::Mat dst(static_cast<int>(x.size()), 1, CV_64FC3);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const int r = static_cast<int>(i);
    src.at<cv::Vec3d>(r, 0) = {x[i][0], x[i][1], x[i][2]};
    dst.at<cv::Vec3d>(r, 0) = {lab[i].L, lab[i].a, lab[i].b};
  }
  cv::ccm::ColorCorrectionModel model(src, dst, cv::ccm::COLOR_SPACE_Lab_D65_2);
  model.setColorSpace(cv::ccm::COLOR_SPACE_sRGB);
  model.setCCM_TYPE(cv::ccm::CCM_3x3);
  model.setDistance(cv::ccm::DISTANCE_CIE2000);
  model.setLinear(cv::ccm::LINEARIZATION_IDENTITY);
  model.setInitialMethod(cv::ccm::INITIAL_METHOD_LEAST_SQUARE);
  model.run();
  return {model.getCCM().clone(), model.getLoss()};
}

// OpenCV's linear-sRGB output for x, back to XYZ relative to the chart's white (see header).
color::XYZ predict(const cv::Mat& ccm, const std::array<double, 3>& x, const color::XYZ& white) {
  std::array<double, 3> rgb{};
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i)
      rgb[static_cast<std::size_t>(j)] += x[static_cast<std::size_t>(i)] * ccm.at<double>(i, j);
  }
  const auto xyz65 = color::linear_srgb_to_xyz({rgb[0], rgb[1], rgb[2]});
  const auto w65 = color::srgb_white();
  const color::XYZ xyz{xyz65.X * white.X / w65.X, xyz65.Y * white.Y / w65.Y,
                       xyz65.Z * white.Z / w65.Z};
  if (!std::isfinite(xyz.X) || !std::isfinite(xyz.Y) || !std::isfinite(xyz.Z)) {
    throw Error("OpenCV ccm gave a non-finite colour");
  }
  return xyz;
}

}  // namespace

PeerFit fit_opencv_ccm(const std::vector<std::array<double, 3>>& measured,
                       const std::vector<color::XYZ>& reference, const color::XYZ& white,
                       const std::vector<bool>& used, bool leave_one_out) {
  std::vector<std::size_t> train;
  double scale = 0.0;
  for (std::size_t i = 0; i < measured.size(); ++i) {
    if (!used[i])
      continue;
    train.push_back(i);
    scale = std::max({scale, measured[i][0], measured[i][1], measured[i][2]});
  }
  if (train.size() < 3 || !(scale > 0)) {
    throw Error({.field = "opencv ccm", .expected = "at least 3 usable, non-black patches"},
                "cannot fit OpenCV's colour-correction model");
  }
  const double k = 0.9 / scale;
  std::vector<std::array<double, 3>> x(measured.size());
  std::vector<color::Lab> lab(measured.size());
  for (std::size_t i = 0; i < measured.size(); ++i) {
    x[i] = {measured[i][0] * k, measured[i][1] * k, measured[i][2] * k};
    lab[i] = color::xyz_to_lab(reference[i], white);
  }
  const auto subset = [&](const std::vector<std::size_t>& idx) {
    std::vector<std::array<double, 3>> xs;
    std::vector<color::Lab> ls;
    for (const std::size_t i : idx) {
      xs.push_back(x[i]);
      ls.push_back(lab[i]);
    }
    try {
      return run_ccm(xs, ls);
    } catch (const cv::Exception& e) {
      throw Error(std::string("OpenCV ccm failed: ") + e.what());
    }
  };
  PeerFit peer;
  const CcmRun all = subset(train);
  peer.opencv_loss = all.loss;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      peer.ccm[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = all.ccm.at<double>(i, j);
  }
  std::vector<double> ab, e00, loo_ab, loo_00;
  for (std::size_t i = 0; i < measured.size(); ++i) {
    PatchFitError e{.index = i, .used = used[i]};
    e.predicted = color::xyz_to_lab(predict(all.ccm, x[i], white), white);
    e.de_ab = color::delta_e_cie76(e.predicted, lab[i]);
    e.de_00 = color::delta_e_ciede2000(e.predicted, lab[i]);
    if (used[i]) {
      ab.push_back(e.de_ab);
      e00.push_back(e.de_00);
    }
    peer.patches.push_back(e);
  }
  peer.train_ab = summarise(ab);
  peer.train_00 = summarise(e00);
  if (leave_one_out && train.size() > 3) {
    for (const std::size_t left : train) {
      std::vector<std::size_t> rest;
      for (const std::size_t i : train) {
        if (i != left)
          rest.push_back(i);
      }
      const CcmRun run = subset(rest);
      const auto p = color::xyz_to_lab(predict(run.ccm, x[left], white), white);
      peer.patches[left].loo_de_ab = color::delta_e_cie76(p, lab[left]);
      peer.patches[left].loo_de_00 = color::delta_e_ciede2000(p, lab[left]);
      loo_ab.push_back(*peer.patches[left].loo_de_ab);
      loo_00.push_back(*peer.patches[left].loo_de_00);
    }
    peer.loo_ab = summarise(loo_ab);
    peer.loo_00 = summarise(loo_00);
  }
  return peer;
}

}  // namespace rv::calib
