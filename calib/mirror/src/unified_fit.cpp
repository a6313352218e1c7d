#include "rv/calib/mirror/unified_fit.hpp"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <cmath>
#include <string>
#include <vector>

#include "rv/core/error.hpp"

namespace rv::calib::mirror {
namespace {

// Residual in px: the unified projection of R S d minus the pixel that sees d.
// Blocks: xi[1], projection[4] (γ1, γ2, u0, v0), skew[1], distortion[4], rotation[3].
struct DirectionCost {
  double dx, dy, dz, u_px, v_px;
  template <class T>
  bool operator()(const T* xi, const T* projection, const T* skew, const T* distortion,
                  const T* rotation, T* residual) const {
    const T mirrored[3] = {T(dx), T(dy), T(-dz)};
    T point[3];
    ceres::AngleAxisRotatePoint(rotation, mirrored, point);
    T uv[2];
    if (!unified_project(xi, projection, skew, distortion, point, uv))
      return false;
    residual[0] = uv[0] - T(u_px);
    residual[1] = uv[1] - T(v_px);
    return true;
  }
};

struct Sample {
  Direction3 d;
  PixelUv pixel;
};

}  // namespace

UnifiedApproximation fit_unified_to_exact(const ExactMirrorModel& model, int width_px,
                                          int height_px, const UnifiedFitOptions& options) {
  validate(model);
  if (width_px <= 0 || height_px <= 0 || options.grid < 2)
    throw Error({.field = "image size",
                 .expected = "> 0 and a grid of at least 2",
                 .got = std::to_string(width_px)},
                "cannot fit the unified model");
  std::vector<Sample> samples;
  for (int i = 0; i < options.grid; ++i)
    for (int j = 0; j < options.grid; ++j) {
      const PixelUv pixel{(i + 0.5) * width_px / options.grid - 0.5,
                          (j + 0.5) * height_px / options.grid - 0.5};
      const ExactRay ray = back_project(model, pixel);
      if (ray.status == ExactStatus::ok)
        samples.push_back({ray.direction, pixel});
    }
  if (samples.size() < 20)
    throw Error({.field = "samples",
                 .expected = "at least 20 pixels that see the mirror",
                 .got = std::to_string(samples.size())},
                "cannot fit the unified model");
  // Start: ξ = 1, no distortion, principal point at the lens's, γ by linear least squares.
  double num = 0, den = 0;
  for (const Sample& s : samples) {
    const double zs = -s.d.z;
    if (zs < -0.9)
      continue;
    const double mx = s.d.x / (zs + 1.0), my = s.d.y / (zs + 1.0);
    num += (s.pixel.u_px - model.cu_px) * mx + (s.pixel.v_px - model.cv_px) * my;
    den += mx * mx + my * my;
  }
  double xi[1] = {1.0};
  double projection[4] = {num / den, num / den, model.cu_px, model.cv_px};
  double skew[1] = {0.0};
  double distortion[4] = {0, 0, 0, 0};
  double rotation[3] = {0, 0, 0};
  ceres::Problem problem;
  for (const Sample& s : samples)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<DirectionCost, 2, 1, 4, 1, 4, 3>(
            new DirectionCost{s.d.x, s.d.y, s.d.z, s.pixel.u_px, s.pixel.v_px}),
        nullptr, xi, projection, skew, distortion, rotation);
  problem.SetParameterBlockConstant(skew);
  problem.SetParameterLowerBound(xi, 0, 0.0);
  if (options.fix_xi)
    problem.SetParameterBlockConstant(xi);
  if (!options.fit_distortion)
    problem.SetParameterBlockConstant(distortion);
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = 200;
  solver.function_tolerance = 1e-14;
  solver.gradient_tolerance = 1e-14;
  solver.parameter_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  if (!summary.IsSolutionUsable())
    throw Error({.field = "fit", .expected = "a usable solution", .got = summary.message},
                "cannot fit the unified model");
  UnifiedApproximation out;
  out.intrinsics = {xi[0], projection[0], projection[1], projection[2], projection[3],
                    0.0,   distortion[0], distortion[1], distortion[2], distortion[3]};
  validate(out.intrinsics);
  for (int k = 0; k < 3; ++k)
    out.rotation[k] = rotation[k];
  double sum_px2 = 0, sum_angle2 = 0;
  for (const Sample& s : samples) {
    const double mirrored[3] = {s.d.x, s.d.y, -s.d.z};
    double point[3];
    ceres::AngleAxisRotatePoint(rotation, mirrored, point);
    const auto uv = project(out.intrinsics, {point[0], point[1], point[2]});
    const auto lifted = lift(out.intrinsics, s.pixel);
    if (!uv || !lifted)
      throw Error({.field = "fit",
                   .expected = "every sample inside the unified model's valid domain",
                   .got = "outside"},
                  "cannot fit the unified model");
    const double e_px = std::hypot(uv->u_px - s.pixel.u_px, uv->v_px - s.pixel.v_px);
    // Back to the exact model's frame: Sᵀ Rᵀ X_s.
    const double inverse[3] = {-rotation[0], -rotation[1], -rotation[2]};
    const double xs[3] = {lifted->x, lifted->y, lifted->z};
    double back[3];
    ceres::AngleAxisRotatePoint(inverse, xs, back);
    back[2] = -back[2];
    const double cross_x = back[1] * s.d.z - back[2] * s.d.y,
                 cross_y = back[2] * s.d.x - back[0] * s.d.z,
                 cross_z = back[0] * s.d.y - back[1] * s.d.x;
    const double dot = back[0] * s.d.x + back[1] * s.d.y + back[2] * s.d.z;
    const double angle_deg =
        std::atan2(std::sqrt(cross_x * cross_x + cross_y * cross_y + cross_z * cross_z), dot) *
        180.0 / M_PI;
    sum_px2 += e_px * e_px;
    sum_angle2 += angle_deg * angle_deg;
    out.max_px = std::fmax(out.max_px, e_px);
    out.max_angle_deg = std::fmax(out.max_angle_deg, angle_deg);
  }
  out.samples = samples.size();
  out.rms_px = std::sqrt(sum_px2 / static_cast<double>(samples.size()));
  out.rms_angle_deg = std::sqrt(sum_angle2 / static_cast<double>(samples.size()));
  return out;
}

}  // namespace rv::calib::mirror
