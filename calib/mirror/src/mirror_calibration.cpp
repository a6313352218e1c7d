#include "rv/calib/mirror/mirror_calibration.hpp"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "mirror_initialisation.hpp"
#include "rv/core/error.hpp"
#include "rv/report/stopwatch.hpp"

namespace rv::calib::mirror {
namespace {

// Residual of one corner, in pixels: the projected board point minus the detected corner.
// Parameter blocks: xi[1], projection[4] (γ1, γ2, u0, v0 in px), skew[1], distortion[4]
// (k1, k2, p1, p2), rotation[3] (angle–axis, board → camera, rad), translation[3] (m).
struct ReprojectionCost {
  double x_m, y_m, u_px, v_px;

  template <class T>
  bool operator()(const T* xi, const T* projection, const T* skew, const T* distortion,
                  const T* rotation, const T* translation, T* residual) const {
    const T board[3] = {T(x_m), T(y_m), T(0)};
    T camera[3];
    ceres::AngleAxisRotatePoint(rotation, board, camera);
    for (int i = 0; i < 3; ++i)
      camera[i] += translation[i];
    T uv[2];
    if (!unified_project(xi, projection, skew, distortion, camera, uv))
      return false;  // outside the valid domain
    residual[0] = uv[0] - T(u_px);
    residual[1] = uv[1] - T(v_px);
    return true;
  }

  static ceres::CostFunction* Create(const BoardPoint& b, const Corner& c) {
    return new ceres::AutoDiffCostFunction<ReprojectionCost, 2, 1, 4, 1, 4, 3, 3>(
        new ReprojectionCost{b.x_m, b.y_m, c.u_px, c.v_px});
  }
};

class IterationRecorder : public ceres::IterationCallback {
 public:
  IterationRecorder(std::vector<IterationRecord>& out, std::size_t corners)
      : out_(out), corners_(corners) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    out_.push_back({s.iteration, s.cost, std::sqrt(2.0 * s.cost / static_cast<double>(corners_)),
                    s.cumulative_time_in_seconds, s.step_norm});
    return ceres::SOLVER_CONTINUE;
  }

 private:
  std::vector<IterationRecord>& out_;
  std::size_t corners_;
};

void check_input(const std::vector<CalibrationView>& views, int width_px, int height_px) {
  if (width_px <= 0 || height_px <= 0)
    throw Error({.field = "image size",
                 .expected = "> 0",
                 .got = fmt::format("{}x{}", width_px, height_px)},
                "cannot calibrate");
  for (const CalibrationView& v : views) {
    if (v.board.size() != v.image.size())
      throw Error({.file = v.name,
                   .field = "corners",
                   .expected = fmt::format("{} image points", v.board.size()),
                   .got = std::to_string(v.image.size())},
                  "board and image points differ in number");
    for (std::size_t i = 0; i < v.board.size(); ++i)
      if (!std::isfinite(v.board[i].x_m) || !std::isfinite(v.board[i].y_m) ||
          !std::isfinite(v.image[i].u_px) || !std::isfinite(v.image[i].v_px))
        throw Error({.file = v.name,
                     .field = fmt::format("corner {}", i),
                     .expected = "finite coordinates",
                     .got = "NaN/Inf"},
                    "cannot calibrate");
  }
}

// Two views whose corners all agree this closely show one board pose (detector noise on a
// still board is ~0.05 px; a moved board shifts its corners by many pixels).
constexpr double kSamePosePx = 0.5;

std::string rejected_list(const std::vector<RejectedView>& rejected) {
  std::string s;
  for (const RejectedView& r : rejected)
    s += fmt::format("; {}: {}", r.name, r.reason);
  return s;
}

void throw_too_few(std::size_t usable, const CalibrationOptions& options,
                   const std::vector<RejectedView>& rejected) {
  throw Error({.field = "views",
               .expected = fmt::format("at least {} usable chessboard views", options.min_views),
               .got = std::to_string(usable)},
              "too few views to calibrate the mirror" + rejected_list(rejected));
}

}  // namespace

std::optional<double> view_rms_px(const UnifiedIntrinsics& in, const ViewPose& pose,
                                  const CalibrationView& view) {
  double sum2 = 0;
  for (std::size_t i = 0; i < view.board.size(); ++i) {
    const double board[3] = {view.board[i].x_m, view.board[i].y_m, 0.0};
    double camera[3];
    ceres::AngleAxisRotatePoint(pose.rotation, board, camera);
    for (int k = 0; k < 3; ++k)
      camera[k] += pose.translation_m[k];
    const auto uv = project(in, {camera[0], camera[1], camera[2]});
    if (!uv)
      return std::nullopt;
    sum2 += std::pow(uv->u_px - view.image[i].u_px, 2) + std::pow(uv->v_px - view.image[i].v_px, 2);
  }
  return std::sqrt(sum2 / static_cast<double>(std::max<std::size_t>(1, view.board.size())));
}

MirrorCalibration calibrate_unified(const std::vector<CalibrationView>& all_views, int width_px,
                                    int height_px, const CalibrationOptions& options) {
  check_input(all_views, width_px, height_px);
  MirrorCalibration result;
  result.width_px = width_px;
  result.height_px = height_px;
  // 1. Views that cannot be used at all.
  std::vector<CalibrationView> views;
  for (const CalibrationView& v : all_views) {
    if (v.board.size() < 4) {
      result.rejected.push_back(
          {v.name, fmt::format("{} corners (at least 4 needed)", v.board.size())});
      continue;
    }
    const bool at_edge = std::any_of(v.image.begin(), v.image.end(), [&](const Corner& c) {
      return c.u_px < options.edge_margin_px || c.v_px < options.edge_margin_px ||
             c.u_px > width_px - 1 - options.edge_margin_px ||
             c.v_px > height_px - 1 - options.edge_margin_px;
    });
    if (at_edge) {
      result.rejected.push_back(
          {v.name, fmt::format("a corner lies within {} px of the image border (board cut off)",
                               options.edge_margin_px)});
      continue;
    }
    // The same board pose twice (a repeated file, a board that did not move) adds residuals
    // but no information: counted as a view it would let one pose pass for the three a fit
    // needs (one pose thrice gave ξ 0.82 ± 0.07 and a σ that shrinks as √copies, against
    // 0.90 ± 0.04 from twelve poses: virtual_rig_test.cpp, "degenerate views").
    const auto same_pose = std::find_if(views.begin(), views.end(), [&](const CalibrationView& u) {
      if (u.image.size() != v.image.size())
        return false;
      for (std::size_t i = 0; i < v.image.size(); ++i)
        if (std::hypot(u.image[i].u_px - v.image[i].u_px, u.image[i].v_px - v.image[i].v_px) >
            kSamePosePx)
          return false;
      return true;
    });
    if (same_pose != views.end()) {
      result.rejected.push_back(
          {v.name,
           fmt::format("one board pose with {} (every corner within {} px): it adds no information",
                       same_pose->name, kSamePosePx)});
      continue;
    }
    views.push_back(v);
  }
  if (views.size() < static_cast<std::size_t>(options.min_views))
    throw_too_few(views.size(), options, result.rejected);
  // 2. Initialisation.
  result.principal_point_source = options.principal_point_start ? "rim circle" : "image centre";
  result.principal_point_start =
      options.principal_point_start.value_or(PixelUv{(width_px - 1) / 2.0, (height_px - 1) / 2.0});
  const double search = options.principal_point_search_fraction * std::min(width_px, height_px);
  const auto init =
      detail::initialise(views, result.principal_point_start, search, options.xi_start);
  if (!init)
    throw Error(
        {.field = "initialisation", .expected = "a pose for at least one view", .got = "none"},
        "cannot initialise the mirror calibration (no straight board line gave a focal length)");
  result.principal_point_initial = {init->intrinsics.u0_px, init->intrinsics.v0_px};
  result.gamma_initial_px = init->intrinsics.gamma1_px;
  result.initial_rms_px = init->median_rms_px;
  std::vector<CalibrationView> used;
  std::vector<ViewPose> poses;
  for (std::size_t i = 0; i < views.size(); ++i) {
    if (!init->poses[i] || !(init->view_rms_px[i] <= options.reject_initial_rms_px)) {
      result.rejected.push_back(
          {views[i].name, init->poses[i]
                              ? fmt::format("initial pose reprojects with RMS {:.1f} px (> {} px)",
                                            init->view_rms_px[i], options.reject_initial_rms_px)
                              : "no pose from the homography of the lifted corners"});
      continue;
    }
    ViewPose pose;
    pose.name = views[i].name;
    ceres::RotationMatrixToAngleAxis(init->poses[i]->rotation.data(), pose.rotation);
    for (int k = 0; k < 3; ++k)
      pose.translation_m[k] = init->poses[i]->translation_m(k);
    pose.corners = views[i].board.size();
    used.push_back(views[i]);
    poses.push_back(pose);
  }
  if (used.size() < static_cast<std::size_t>(options.min_views))
    throw_too_few(used.size(), options, result.rejected);
  // 3. Bundle adjustment.
  UnifiedIntrinsics in = init->intrinsics;
  double xi[1] = {in.xi};
  double projection[4] = {in.gamma1_px, in.gamma2_px, in.u0_px, in.v0_px};
  double skew[1] = {0.0};
  double distortion[4] = {0, 0, 0, 0};
  ceres::Problem problem;
  for (std::size_t v = 0; v < used.size(); ++v)
    for (std::size_t i = 0; i < used[v].board.size(); ++i) {
      ceres::LossFunction* loss =
          options.huber_loss ? new ceres::HuberLoss(options.huber_scale_px) : nullptr;
      problem.AddResidualBlock(ReprojectionCost::Create(used[v].board[i], used[v].image[i]), loss,
                               xi, projection, skew, distortion, poses[v].rotation,
                               poses[v].translation_m);
      ++result.corners;
    }
  problem.SetParameterLowerBound(xi, 0, 0.0);
  if (options.fix_xi)
    result.fixed.push_back("xi");
  if (options.fix_skew)
    result.fixed.push_back("skew");
  if (options.fix_tangential)
    result.fixed.insert(result.fixed.end(), {"p1", "p2"});
  if (options.fix_xi)
    problem.SetParameterBlockConstant(xi);
  if (options.fix_skew)
    problem.SetParameterBlockConstant(skew);
  if (options.fix_tangential)
    problem.SetManifold(distortion, new ceres::SubsetManifold(4, {2, 3}));
  result.free_parameters = (options.fix_xi ? 0u : 1u) + 4u + (options.fix_skew ? 0u : 1u) +
                           (options.fix_tangential ? 2u : 4u) + 6u * used.size();
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_SCHUR;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = 1e-14;
  solver.gradient_tolerance = 1e-14;
  solver.parameter_tolerance = 1e-14;
  solver.num_threads = 1;
  IterationRecorder recorder(result.iterations, result.corners);
  solver.callbacks.push_back(&recorder);
  ceres::Solver::Summary summary;
  const report::Stopwatch watch;
  ceres::Solve(solver, &problem, &summary);
  result.solve_time_s = watch.elapsed_s();
  result.solver_report = summary.BriefReport();
  result.termination = ceres::TerminationTypeToString(summary.termination_type);
  if (!summary.IsSolutionUsable() || !std::isfinite(summary.final_cost))
    throw Error(
        {.field = "bundle adjustment", .expected = "a usable solution", .got = summary.message},
        "mirror calibration failed");
  in.xi = xi[0];
  in.gamma1_px = projection[0];
  in.gamma2_px = projection[1];
  in.u0_px = projection[2];
  in.v0_px = projection[3];
  in.skew = skew[0];
  in.k1 = distortion[0];
  in.k2 = distortion[1];
  in.p1 = distortion[2];
  in.p2 = distortion[3];
  validate(in);
  result.intrinsics = in;
  double sum2 = 0;
  for (std::size_t v = 0; v < used.size(); ++v) {
    const auto rms = view_rms_px(in, poses[v], used[v]);
    if (!rms)
      throw Error({.file = used[v].name,
                   .field = "pose",
                   .expected = "all corners in the valid domain",
                   .got = "not"},
                  "mirror calibration failed");
    poses[v].rms_px = *rms;
    sum2 += *rms * *rms * static_cast<double>(used[v].board.size());
  }
  result.views = poses;
  result.rms_px = std::sqrt(sum2 / static_cast<double>(result.corners));
  const double dof =
      2.0 * static_cast<double>(result.corners) - static_cast<double>(result.free_parameters);
  result.reduced_chi_square_px2 = dof > 0 ? sum2 / dof : std::numeric_limits<double>::infinity();
  // 4. Uncertainties of the intrinsics.
  ceres::Covariance::Options covariance_options;
  // QR of the Jacobian itself (not of JᵀJ, whose condition number is the square): the
  // intrinsics in pixels next to translations in metres make JᵀJ look near singular.
  covariance_options.algorithm_type = ceres::SPARSE_QR;
  ceres::Covariance covariance(covariance_options);
  std::vector<const double*> blocks = {projection, distortion};
  if (!options.fix_xi)
    blocks.push_back(xi);
  if (!options.fix_skew)
    blocks.push_back(skew);
  std::vector<std::pair<const double*, const double*>> pairs;
  for (const double* b : blocks)
    pairs.emplace_back(b, b);
  if (dof > 0 && covariance.Compute(pairs, &problem)) {
    const double s2 = result.reduced_chi_square_px2;
    const auto sigma = [&](const double* block, int size, int index) {
      std::vector<double> c(static_cast<std::size_t>(size * size));
      covariance.GetCovarianceBlock(block, block, c.data());
      return std::sqrt(std::max(0.0, c[static_cast<std::size_t>(index * size + index)] * s2));
    };
    result.sigma.gamma1_px = sigma(projection, 4, 0);
    result.sigma.gamma2_px = sigma(projection, 4, 1);
    result.sigma.u0_px = sigma(projection, 4, 2);
    result.sigma.v0_px = sigma(projection, 4, 3);
    result.sigma.k1 = sigma(distortion, 4, 0);
    result.sigma.k2 = sigma(distortion, 4, 1);
    result.sigma.p1 = sigma(distortion, 4, 2);
    result.sigma.p2 = sigma(distortion, 4, 3);
    result.sigma.xi = options.fix_xi ? 0.0 : sigma(xi, 1, 0);
    result.sigma.skew = options.fix_skew ? 0.0 : sigma(skew, 1, 0);
    result.covariance_ok = true;
    result.covariance_note = "ceres::Covariance (sparse QR), scaled by the reduced chi-square";
  } else {
    result.sigma = UnifiedIntrinsics{0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    result.covariance_note =
        dof > 0 ? "the Jacobian is rank deficient: parameters not all identifiable from these views"
                : "no degrees of freedom left";
  }
  return result;
}

}  // namespace rv::calib::mirror
