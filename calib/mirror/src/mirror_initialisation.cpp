#include "mirror_initialisation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace rv::calib::mirror::detail {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double median(std::vector<double> v) {
  if (v.empty())
    return kInfinity;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

UnifiedIntrinsics candidate(double gamma, PixelUv pp, double xi) {
  UnifiedIntrinsics in;
  in.xi = xi;
  in.gamma1_px = in.gamma2_px = gamma;
  in.u0_px = pp.u_px;
  in.v0_px = pp.v_px;
  return in;
}

double pose_rms(const UnifiedIntrinsics& in, const Pose& pose, const CalibrationView& view) {
  double sum2 = 0;
  for (std::size_t i = 0; i < view.board.size(); ++i) {
    const Eigen::Vector3d p =
        pose.rotation * Eigen::Vector3d(view.board[i].x_m, view.board[i].y_m, 0.0) +
        pose.translation_m;
    const auto uv = project(in, {p.x(), p.y(), p.z()});
    if (!uv)
      return kInfinity;
    sum2 += std::pow(uv->u_px - view.image[i].u_px, 2) + std::pow(uv->v_px - view.image[i].v_px, 2);
  }
  return std::sqrt(sum2 / static_cast<double>(view.board.size()));
}

struct Evaluation {
  std::vector<std::optional<Pose>> poses;
  std::vector<double> rms;
  double median_rms = kInfinity;
};

Evaluation evaluate(const std::vector<CalibrationView>& views, const UnifiedIntrinsics& in) {
  Evaluation e;
  for (const CalibrationView& view : views) {
    std::vector<Eigen::Vector3d> rays;
    bool ok = true;
    for (const Corner& c : view.image) {
      const auto d = lift(in, {c.u_px, c.v_px});
      if (!d) {
        ok = false;
        break;
      }
      rays.emplace_back(d->x, d->y, d->z);
    }
    std::optional<Pose> pose = ok ? pose_from_rays(view.board, rays) : std::nullopt;
    e.rms.push_back(pose ? pose_rms(in, *pose, view) : kInfinity);
    e.poses.push_back(pose);
  }
  e.median_rms = median(e.rms);
  return e;
}

std::vector<double> gamma_candidates(const std::vector<CalibrationView>& views, PixelUv pp) {
  std::vector<double> gammas;
  for (const CalibrationView& view : views)
    for (const auto& line : board_lines(view.board)) {
      std::vector<Eigen::Vector2d> centred;
      for (std::size_t i : line)
        centred.emplace_back(view.image[i].u_px - pp.u_px, view.image[i].v_px - pp.v_px);
      if (const auto g = gamma_from_line(centred))
        gammas.push_back(*g);
    }
  std::sort(gammas.begin(), gammas.end());
  std::vector<double> picked;
  if (gammas.empty())
    return picked;
  for (int q = 1; q <= 9; ++q)
    picked.push_back(
        gammas[std::min(gammas.size() - 1, gammas.size() * static_cast<std::size_t>(q) / 10)]);
  return picked;
}

}  // namespace

std::optional<double> gamma_from_line(const std::vector<Eigen::Vector2d>& centred_px) {
  if (centred_px.size() < 4)
    return std::nullopt;
  // Scale the pixels to order 1 so the four columns are balanced.
  double scale = 0;
  for (const auto& p : centred_px)
    scale = std::max(scale, p.norm());
  if (!(scale > 0))
    return std::nullopt;
  Eigen::MatrixXd a(static_cast<Eigen::Index>(centred_px.size()), 4);
  for (std::size_t i = 0; i < centred_px.size(); ++i) {
    const Eigen::Vector2d p = centred_px[i] / scale;
    a.row(static_cast<Eigen::Index>(i)) << p.x(), p.y(), 1.0, -p.squaredNorm();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::Vector4d c = svd.matrixV().col(3);
  if (!(c(2) * c(3) > 0))
    return std::nullopt;
  const double gamma_scaled = std::sqrt(c(2) / c(3));
  const double n3 = c(2) * 2.0 / gamma_scaled;  // a = n3 γ/2
  const double n_norm = std::sqrt(c(0) * c(0) + c(1) * c(1) + n3 * n3);
  if (!(std::abs(n3) > 0.1 * n_norm))
    return std::nullopt;  // nearly radial line
  const double gamma = gamma_scaled * scale;
  if (!std::isfinite(gamma) || gamma <= 0)
    return std::nullopt;
  return gamma;
}

std::optional<Pose> pose_from_rays(const std::vector<BoardPoint>& board,
                                   const std::vector<Eigen::Vector3d>& rays) {
  const std::size_t n = board.size();
  if (n < 4 || rays.size() != n)
    return std::nullopt;
  // Hartley normalisation of the board coordinates: centroid at 0, mean distance √2.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const BoardPoint& b : board)
    mean += Eigen::Vector2d(b.x_m, b.y_m);
  mean /= static_cast<double>(n);
  double spread = 0;
  for (const BoardPoint& b : board)
    spread += (Eigen::Vector2d(b.x_m, b.y_m) - mean).norm();
  spread /= static_cast<double>(n);
  if (!(spread > 0))
    return std::nullopt;
  const double s = std::sqrt(2.0) / spread;
  Eigen::Matrix3d t;
  t << s, 0, -s * mean.x(), 0, s, -s * mean.y(), 0, 0, 1;
  Eigen::MatrixXd a(static_cast<Eigen::Index>(3 * n), 9);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = t * Eigen::Vector3d(board[i].x_m, board[i].y_m, 1.0);
    const Eigen::Vector3d& r = rays[i];
    // r × (H p) = 0, H row-major in h: rows (r_y h3 − r_z h2), (r_z h1 − r_x h3), (r_x h2 − r_y
    // h1).
    const auto row = static_cast<Eigen::Index>(3 * i);
    a.row(row) << 0, 0, 0, -r.z() * p.transpose(), r.y() * p.transpose();
    a.row(row + 1) << r.z() * p.transpose(), 0, 0, 0, -r.x() * p.transpose();
    a.row(row + 2) << -r.y() * p.transpose(), r.x() * p.transpose(), 0, 0, 0;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::Matrix<double, 9, 1> h = svd.matrixV().col(8);
  Eigen::Matrix3d hn;
  hn << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  Eigen::Matrix3d hm = hn * t;  // maps unnormalised board points
  double agreement = 0;
  for (std::size_t i = 0; i < n; ++i)
    agreement += rays[i].dot(hm * Eigen::Vector3d(board[i].x_m, board[i].y_m, 1.0));
  if (agreement < 0)
    hm = -hm;
  const double norm = 0.5 * (hm.col(0).norm() + hm.col(1).norm());
  if (!(norm > 0) || !std::isfinite(norm))
    return std::nullopt;
  hm /= norm;
  Eigen::Matrix3d r;
  r.col(0) = hm.col(0);
  r.col(1) = hm.col(1);
  r.col(2) = hm.col(0).cross(hm.col(1));
  const Eigen::JacobiSVD<Eigen::Matrix3d> rs(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (rs.matrixU() * rs.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  Pose pose;
  pose.rotation = rs.matrixU() * d * rs.matrixV().transpose();
  pose.translation_m = hm.col(2);
  if (!pose.rotation.allFinite() || !pose.translation_m.allFinite())
    return std::nullopt;
  return pose;
}

std::vector<std::vector<std::size_t>> board_lines(const std::vector<BoardPoint>& board) {
  std::map<long long, std::vector<std::size_t>> rows, columns;
  // Group by coordinates rounded to 1 µm.
  for (std::size_t i = 0; i < board.size(); ++i) {
    rows[std::llround(board[i].y_m * 1e6)].push_back(i);
    columns[std::llround(board[i].x_m * 1e6)].push_back(i);
  }
  std::vector<std::vector<std::size_t>> lines;
  for (auto* group : {&rows, &columns})
    for (auto& [key, indices] : *group)
      if (indices.size() >= 4)
        lines.push_back(indices);
  return lines;
}

std::optional<Initialisation> initialise(const std::vector<CalibrationView>& views, PixelUv start,
                                         double search_half_width_px, double xi_start) {
  Evaluation best;
  UnifiedIntrinsics best_in;
  PixelUv centre = start;
  double step = search_half_width_px / 2.0;
  for (int level = 0; level < 2; ++level) {
    const PixelUv level_centre = centre;
    for (int i = -2; i <= 2; ++i)
      for (int j = -2; j <= 2; ++j) {
        const PixelUv pp{level_centre.u_px + i * step, level_centre.v_px + j * step};
        for (double gamma : gamma_candidates(views, pp)) {
          const UnifiedIntrinsics in = candidate(gamma, pp, xi_start);
          Evaluation e = evaluate(views, in);
          if (e.median_rms < best.median_rms) {
            best = std::move(e);
            best_in = in;
            centre = pp;
          }
        }
      }
    step /= 4.0;
  }
  if (!std::isfinite(best.median_rms))
    return std::nullopt;
  return Initialisation{best_in, best.poses, best.rms, best.median_rms};
}

}  // namespace rv::calib::mirror::detail
