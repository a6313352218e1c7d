// The calibration against known truth: chessboard corners placed by the virtual rig's
// chessboard poses (rv_sim_captures) and imaged through its exact mirror ray tracer
// (rv_sim_optics), with 0.1 px Gaussian noise; then the calibrated unified model's sky
// directions are compared with the tracer's. The extreme inputs: too few views, boards
// cut off at the image edge.
#include <doctest/doctest.h>
#include <spdlog/fmt/fmt.h>

#include <Eigen/Dense>
#include <cmath>
#include <optional>
#include <random>

#include "rv/calib/mirror/mirror_calibration.hpp"
#include "rv/core/error.hpp"
#include "rv/sim/chessboard_scene.hpp"
#include "rv/sim/mirror_inverse.hpp"
#include "rv/sim/mirror_view.hpp"
#include "synthetic_mirror.hpp"

using namespace rv::calib::mirror;

using namespace rv::test_support;

namespace {

struct SkyCheck {
  MirrorCalibration calibration;
  double noise_rms_px = 0;
  double rms_deg = 0, max_deg = 0;
  double q_determinant = 0;
  std::size_t pixels = 0;
};

// Calibrates from synthetic corners with the given noise and measures the sky-direction error.
SkyCheck calibrate_and_compare(double noise_px) {
  const rv::sim::MirrorView view = rig_view();
  const Synthetic data = synthetic_views(view, 12, 7, noise_px);
  MESSAGE(data.views.size() << " of " << data.poses << " boards fully visible");
  REQUIRE(data.views.size() >= 8);
  const MirrorCalibration c = calibrate_unified(data.views, kWidth, kHeight, CalibrationOptions{});
  const double n = static_cast<double>(c.corners);
  // With noise alone the RMS of 2-D residuals is σ √2 √((2N − P)/(2N)); the rest is the model's
  // failure to reproduce a non-central camera with boards 0.3–0.5 m away.
  const double noise_rms =
      noise_px * std::sqrt(2.0) *
      std::sqrt((2.0 * n - static_cast<double>(c.free_parameters)) / (2.0 * n));
  MESSAGE(fmt::format(
      "RMS {:.4f} px (noise alone {:.4f}); xi {:.5f} ± {:.5f}, gamma {:.3f} ± {:.3f}, pp ({:.3f}, "
      "{:.3f}) ± ({:.3f}, {:.3f})",
      c.rms_px, noise_rms, c.intrinsics.xi, c.sigma.xi, c.intrinsics.gamma1_px, c.sigma.gamma1_px,
      c.intrinsics.u0_px, c.intrinsics.v0_px, c.sigma.u0_px, c.sigma.v0_px));
  CHECK(c.rejected.empty());
  CHECK(c.covariance_ok);
  // The nominal assembly is symmetric about the lens axis: the unified principal point is the
  // lens's (simulator centre − 0.5), to within 4σ of the fit (σ from the covariance).
  const rv::sim::Pixel truth_pp = rv::sim::principal_point(view.camera);
  CHECK(std::abs(c.intrinsics.u0_px - (truth_pp.u_px - 0.5)) < 4.0 * c.sigma.u0_px + 0.05);
  CHECK(std::abs(c.intrinsics.v0_px - (truth_pp.v_px - 0.5)) < 4.0 * c.sigma.v0_px + 0.05);
  SkyCheck out;
  out.calibration = c;
  out.noise_rms_px = noise_rms;

  // Sky directions: lift a grid of mirror pixels through the calibrated model and compare with
  // the exact tracer's directions after the best orthogonal map between the two frames
  // (Kabsch / orthogonal Procrustes, reflection allowed: the mirror reverses handedness).
  const rv::sim::MirrorTracer tracer(view);
  std::vector<Eigen::Vector3d> lifted, truth;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) {
      const double u = (i + 0.5) * kWidth / 40.0, v = (j + 0.5) * kHeight / 40.0;
      const rv::sim::TraceResult t = tracer.trace(u, v);
      if (t.status != rv::sim::TraceStatus::sky_or_ground_ray)
        continue;
      const auto d = lift(c.intrinsics, {u - 0.5, v - 0.5});
      REQUIRE(d.has_value());
      lifted.emplace_back(d->x, d->y, d->z);
      truth.emplace_back(t.outgoing.direction.x, t.outgoing.direction.y, t.outgoing.direction.z);
    }
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < lifted.size(); ++k)
    h += truth[k] * lifted[k].transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d q = svd.matrixU() * svd.matrixV().transpose();
  double sum2 = 0, worst = 0;
  for (std::size_t k = 0; k < lifted.size(); ++k) {
    const Eigen::Vector3d e = q * lifted[k];
    const double a = std::atan2(e.cross(truth[k]).norm(), e.dot(truth[k])) * 180.0 / M_PI;
    sum2 += a * a;
    worst = std::fmax(worst, a);
  }
  const double rms_deg = std::sqrt(sum2 / static_cast<double>(lifted.size()));
  MESSAGE(
      fmt::format("noise {} px: sky direction error over {} pixels: RMS {:.4f} deg, max {:.4f} deg "
                  "(det Q = {:.0f})",
                  noise_px, lifted.size(), rms_deg, worst, q.determinant()));
  out.rms_deg = rms_deg;
  out.max_deg = worst;
  out.q_determinant = q.determinant();
  out.pixels = lifted.size();
  return out;
}

}  // namespace

TEST_CASE(
    "virtual rig: exact corners show the unified model bias for the sky from boards 0.35-0.5 m "
    "away") {
  const SkyCheck s = calibrate_and_compare(0.0);
  CHECK(s.pixels > 500);
  CHECK(s.q_determinant < 0.0);  // the mirror image is reversed
  // No noise: the residual is the central model's failure to reproduce the non-central camera
  // (measured 0.002 px), and the sky error its bias from calibrating on near boards (measured
  // 0.033°), within the 0.05° that issue 8 asks for the unwarped map.
  CHECK(s.calibration.rms_px < 0.01);
  CHECK(s.rms_deg < 0.05);
}

TEST_CASE(
    "virtual rig: with 0.1 px corner noise the fit is noise-limited and the sky error follows") {
  const SkyCheck s = calibrate_and_compare(kNoisePx);
  CHECK(s.pixels > 500);
  // The RMS matches the noise (a model error would add to it): within 10 %.
  CHECK(s.calibration.rms_px == doctest::Approx(s.noise_rms_px).epsilon(0.10));
  // ξ, γ and k1 are strongly correlated (Mei 2007, §V): with 12 boards and 0.1 px noise the
  // sky error measured 0.10° RMS; 0.15° bounds it. Reaching 0.05° needs more distant boards
  // or the sun track (docs/guides/calibration-engineer.md).
  CHECK(s.rms_deg < 0.15);
  // The reduced chi-square estimates the noise variance per coordinate (σ² = 0.01 px²).
  CHECK(s.calibration.reduced_chi_square_px2 / 2.0 ==
        doctest::Approx(kNoisePx * kNoisePx).epsilon(0.15));
}

TEST_CASE("too few usable views is a clear error naming the rejected views") {
  const rv::sim::MirrorView view = rig_view();
  Synthetic data = synthetic_views(view, 12, 7);
  REQUIRE(data.views.size() >= 3);
  std::vector<CalibrationView> two(data.views.begin(), data.views.begin() + 2);
  CHECK_THROWS_WITH_AS(calibrate_unified(two, kWidth, kHeight, CalibrationOptions{}),
                       doctest::Contains("at least 3 usable chessboard views"), rv::Error);
  // A third view whose board runs off the image is rejected with its reason, and named.
  CalibrationView cut = data.views[2];
  cut.name = "cut-off board";
  cut.image[5].u_px = 0.5;
  two.push_back(cut);
  CHECK_THROWS_WITH_AS(
      calibrate_unified(two, kWidth, kHeight, CalibrationOptions{}),
      doctest::Contains("cut-off board: a corner lies within 2 px of the image border"), rv::Error);
  CalibrationView empty;
  empty.name = "empty";
  two.back() = empty;
  CHECK_THROWS_WITH_AS(calibrate_unified(two, kWidth, kHeight, CalibrationOptions{}),
                       doctest::Contains("empty: 0 corners"), rv::Error);
  // Inconsistent input is an error, not a rejected view.
  CalibrationView odd = data.views[0];
  odd.image.pop_back();
  CHECK_THROWS_WITH_AS(
      calibrate_unified({odd, data.views[1], data.views[2]}, kWidth, kHeight, CalibrationOptions{}),
      doctest::Contains("differ in number"), rv::Error);
}

TEST_CASE("a view rejected at the edge leaves the others to calibrate and says so") {
  const rv::sim::MirrorView view = rig_view();
  Synthetic data = synthetic_views(view, 12, 7);
  REQUIRE(data.views.size() >= 6);
  data.views[0].image[0].v_px = static_cast<double>(kHeight) - 1.5;  // at the bottom edge
  const MirrorCalibration c = calibrate_unified(data.views, kWidth, kHeight, CalibrationOptions{});
  REQUIRE(c.rejected.size() == 1);
  CHECK(c.rejected[0].name == data.views[0].name);
  CHECK(c.views.size() == data.views.size() - 1);
  CHECK(c.rms_px < 0.2);
}

TEST_CASE("degenerate views: one board pose repeated cannot determine the intrinsics") {
  // Degeneracy suite (issue 22): three or six copies of one view hold the information of a
  // single pose, which cannot separate ξ, γ and the distortion; the fit must not return
  // them with a small (or zero) σ.
  const rv::sim::MirrorView view = rig_view();
  const Synthetic data = synthetic_views(view, 12, 7, 0.1);
  REQUIRE(data.views.size() >= 3);
  for (const std::size_t copies : {std::size_t{3}, std::size_t{6}}) {
    CAPTURE(copies);
    std::vector<CalibrationView> same(copies, data.views[0]);
    for (std::size_t k = 0; k < copies; ++k)
      same[k].name = fmt::format("copy-{}", k);
    try {
      const MirrorCalibration c = calibrate_unified(same, kWidth, kHeight, CalibrationOptions{});
      MESSAGE(fmt::format("{} copies: ok {} xi {} ± {}, gamma {} ± {}, note {}", copies,
                          c.covariance_ok, c.intrinsics.xi, c.sigma.xi, c.intrinsics.gamma1_px,
                          c.sigma.gamma1_px, c.covariance_note));
      FAIL("a repeated view was calibrated");
    } catch (const rv::Error& e) {
      const std::string message = e.what();
      CHECK(message.find("too few views to calibrate the mirror") != std::string::npos);
      CHECK(message.find("copy-1: one board pose with copy-0") != std::string::npos);
    }
  }
}
