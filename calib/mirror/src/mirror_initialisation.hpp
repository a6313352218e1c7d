#pragma once
// Initial intrinsics and view poses for the unified-model bundle adjustment
// (mirror_calibration.hpp, step 1). Private to rv_calib_mirror.
#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "rv/calib/mirror/mirror_calibration.hpp"

namespace rv::calib::mirror::detail {

// γ from the image of one straight board line under ξ = 1 (Mei & Rives 2007, §IV-B): the
// centred pixels (x, y) lift to (x, y, γ/2 − ρ²/(2γ)), which lie on a plane through the
// origin, n1 x + n2 y + a − b ρ² = 0 with a = n3 γ/2, b = n3/(2γ), so γ = √(a/b). nullopt for
// a line through the principal point (n3 ≈ 0: γ is not observable) or a/b ≤ 0.
std::optional<double> gamma_from_line(const std::vector<Eigen::Vector2d>& centred_px);

// The pose (board → camera) whose homography maps board points onto the given unit rays,
// by DLT on r × (H p) = 0. nullopt when degenerate.
struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
};
std::optional<Pose> pose_from_rays(const std::vector<BoardPoint>& board,
                                   const std::vector<Eigen::Vector3d>& rays);

// Lines of the board: indices of points sharing a board row (same y) or column (same x),
// each with at least 4 points.
std::vector<std::vector<std::size_t>> board_lines(const std::vector<BoardPoint>& board);

struct Initialisation {
  UnifiedIntrinsics intrinsics;
  std::vector<std::optional<Pose>> poses;  // per view
  std::vector<double> view_rms_px;         // per view (infinity where the pose failed)
  double median_rms_px = 0;
};

// Grid search over the principal point (coarse 5×5 around `start`, then fine 5×5 around the
// best) and over γ candidates (quantiles of the line estimates), ξ = xi_start, no distortion.
// nullopt when no candidate gives a pose for any view.
std::optional<Initialisation> initialise(const std::vector<CalibrationView>& views, PixelUv start,
                                         double search_half_width_px, double xi_start);

}  // namespace rv::calib::mirror::detail
