#pragma once
// Calibration of the unified mirror model (unified_model.hpp) from planar chessboards seen
// through the mirror (Mei & Rives, ICRA 2007):
//   1. initialisation that does not assume the principal point at the image centre: the
//      principal point starts at the rim circle's centre (rim_circle.hpp) when one is given,
//      and a grid of principal points around it is searched; for each, the generalised focal
//      length γ comes from the images of the board's straight rows and columns (with ξ = 1
//      the lifted points of a line satisfy n1 x + n2 y + a − b ρ² = 0, γ² = a/b, Mei §IV-B),
//      and each view's pose from the planar homography between the board and the lifted
//      rays (DLT, Hartley & Zisserman 2nd ed. §4.1, with Hartley normalisation of the board
//      coordinates, then the nearest rotation by SVD, Zhang PAMI 2000 appendix C);
//      the candidate (principal point, γ) with the smallest median view RMS wins;
//   2. bundle adjustment with Ceres (Levenberg–Marquardt, automatic derivatives) over the
//      intrinsics and every view's pose, minimising the squared pixel reprojection error;
//   3. uncertainties from ceres::Covariance (J^T J)^-1 scaled by the reduced chi-square
//      s² = Σ r² / (2N − P), N corners, P free parameters (Bard, "Nonlinear parameter
//      estimation", 1974, §7-5).
#include <optional>
#include <string>
#include <vector>

#include "rv/calib/mirror/chessboard_corners.hpp"
#include "rv/calib/mirror/unified_model.hpp"

namespace rv::calib::mirror {

struct CalibrationView {
  std::string name;
  std::vector<BoardPoint> board;  // board frame, metres, z = 0
  std::vector<Corner> image;      // same length and order
};

struct CalibrationOptions {
  bool fix_skew = true;  // s = 0 (a digital sensor has square axes)
  bool fix_xi = false;   // keep ξ at xi_start (1 for a paraboloid with ξ known)
  double xi_start = 1.0;
  bool fix_tangential = false;  // p1 = p2 = 0
  bool huber_loss = false;      // Huber loss at huber_scale_px instead of plain squares
  double huber_scale_px = 1.0;
  int max_iterations = 200;
  std::optional<PixelUv> principal_point_start;  // e.g. the rim circle's centre
  double principal_point_search_fraction = 0.1;  // ± this × shorter image side, 5×5 grid
  // A view whose initial pose reprojects worse than this (RMS, px) is rejected before the
  // bundle adjustment (it is named, with the reason).
  double reject_initial_rms_px = 50.0;
  double edge_margin_px = 2.0;  // a view with a corner closer than this to the border is rejected
  int min_views = 3;
};

struct RejectedView {
  std::string name;
  std::string reason;
};

struct ViewPose {
  std::string name;
  double rotation[3] = {0, 0, 0};       // angle–axis, board → camera (radians)
  double translation_m[3] = {0, 0, 0};  // board origin in the camera frame
  double rms_px = 0;
  std::size_t corners = 0;
};

struct IterationRecord {
  int iteration = 0;
  double cost = 0;    // ½ Σ r², px²
  double rms_px = 0;  // √(2 cost / N)
  double time_s = 0;  // since the solver started
  double step_norm = 0;
};

struct MirrorCalibration {
  UnifiedIntrinsics intrinsics;
  UnifiedIntrinsics sigma;  // 1σ of each parameter (0 for a fixed one); xi, gamma…, k…, p…
  bool covariance_ok = false;
  std::string covariance_note;
  int width_px = 0, height_px = 0;
  std::vector<ViewPose> views;  // the views used, in input order
  std::vector<RejectedView> rejected;
  std::size_t corners = 0;
  std::size_t free_parameters = 0;
  std::vector<std::string> fixed;  // names of the parameters held fixed ("skew", "xi", "p1", "p2")
  double rms_px = 0;
  double reduced_chi_square_px2 = 0;
  // Initialisation
  std::string principal_point_source;  // "rim circle" or "image centre"
  PixelUv principal_point_start;
  PixelUv principal_point_initial;  // chosen by the grid search
  double gamma_initial_px = 0;
  double initial_rms_px = 0;  // median view RMS of the chosen candidate
  // Solver
  std::vector<IterationRecord> iterations;
  std::string solver_report;
  std::string termination;
  double solve_time_s = 0;
};

// rv::Error when fewer than options.min_views views are usable (the message names every
// rejected view and why), for inconsistent input (board and image lengths differ, fewer than
// 4 corners, non-finite numbers, image size ≤ 0), or when the solver does not reach a finite
// solution.
MirrorCalibration calibrate_unified(const std::vector<CalibrationView>& views, int width_px,
                                    int height_px, const CalibrationOptions& options);

// RMS pixel error of one view under given intrinsics and pose; nullopt if a point projects
// outside the valid domain.
std::optional<double> view_rms_px(const UnifiedIntrinsics& intrinsics, const ViewPose& pose,
                                  const CalibrationView& view);

}  // namespace rv::calib::mirror
