#include "rv/calib/mirror/sun_track_fit.hpp"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <spdlog/fmt/fmt.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"
#include "rv/report/stopwatch.hpp"
#include "rv/sun/solar_position.hpp"

namespace rv::calib::mirror {
namespace {

using Mat3 = Eigen::Matrix3d;

Mat3 to_eigen(const Matrix3& m) {
  Mat3 e;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      e(i, j) = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  return e;
}

Matrix3 from_eigen(const Mat3& e) {
  Matrix3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = e(i, j);
  return m;
}

Mat3 angle_axis_to_matrix(const double* aa) {
  double r[9];
  ceres::AngleAxisToRotationMatrix(aa, ceres::RowMajorAdapter3x3(r));
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r);
}

Eigen::Vector3d matrix_to_angle_axis(const Mat3& m) {
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> r = m;
  Eigen::Vector3d aa;
  ceres::RotationMatrixToAngleAxis(ceres::RowMajorAdapter3x3(r.data()), aa.data());
  return aa;
}

// The pixel of world direction d under R (angle–axis) and the intrinsics: π(S R d).
struct SunCost {
  double d[3];
  double u, v, inv_sigma;
  template <class T>
  bool operator()(const T* rotation, const T* xi, const T* projection, const T* skew,
                  const T* distortion, T* residual) const {
    const T world[3] = {T(d[0]), T(d[1]), T(d[2])};
    T camera[3];
    ceres::AngleAxisRotatePoint(rotation, world, camera);
    camera[2] = -camera[2];  // S = diag(1, 1, −1)
    T uv[2];
    if (!unified_project(xi, projection, skew, distortion, camera, uv))
      return false;
    residual[0] = (uv[0] - T(u)) * T(inv_sigma);
    residual[1] = (uv[1] - T(v)) * T(inv_sigma);
    return true;
  }
  static ceres::CostFunction* Create(const std::array<double, 3>& d, PixelUv c, double sigma) {
    return new ceres::AutoDiffCostFunction<SunCost, 2, 3, 1, 4, 1, 4>(
        new SunCost{{d[0], d[1], d[2]}, c.u_px, c.v_px, 1.0 / sigma});
  }
};

// Gaussian prior on the N parameters of a block: (p − p0) / σ for the entries with σ > 0.
template <std::size_t N>
struct PriorCost {
  double mean[N], inv_sigma[N];
  template <class T>
  bool operator()(const T* p, T* residual) const {
    for (std::size_t k = 0; k < N; ++k)
      residual[k] = (p[k] - T(mean[k])) * T(inv_sigma[k]);
    return true;
  }
};

// Cost and reprojection RMS in pixels at every iteration (the solver updates the parameter
// blocks before each callback: Solver::Options::update_state_every_iteration).
class IterationRecorder : public ceres::IterationCallback {
 public:
  IterationRecorder(std::vector<IterationRecord>& out, std::function<double()> rms_px)
      : out_(out), rms_px_(std::move(rms_px)) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    out_.push_back({s.iteration, s.cost, rms_px_(), s.cumulative_time_in_seconds, s.step_norm});
    return ceres::SOLVER_CONTINUE;
  }

 private:
  std::vector<IterationRecord>& out_;
  std::function<double()> rms_px_;
};

std::string rejected_list(const std::vector<RejectedView>& rejected) {
  std::string text;
  for (const RejectedView& r : rejected)
    text += fmt::format("; {}: {}", r.name, r.reason);
  return text;
}

void check_observation(const SunObservation& o) {
  if (!std::isfinite(o.centroid.u_px) || !std::isfinite(o.centroid.v_px))
    throw Error({.file = o.name, .field = "centroid", .expected = "finite pixel coordinates"},
                "bad sun observation");
  if (!std::isfinite(o.sigma_px) || !(o.sigma_px > 0))
    throw Error({.file = o.name,
                 .field = "sigma_px",
                 .expected = "a finite σ > 0",
                 .got = fmt::format("{}", o.sigma_px)},
                "bad sun observation");
}

// √(1 − λmax) of the mean outer product of unit vectors, as an angle: how far they spread
// from the one direction they share best.
double spread_deg(const std::vector<Eigen::Vector3d>& d) {
  Mat3 m = Mat3::Zero();
  for (const auto& v : d)
    m += v * v.transpose() / static_cast<double>(d.size());
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(m);
  return std::asin(std::sqrt(std::clamp(1.0 - eig.eigenvalues()(2), 0.0, 1.0))) / kRadiansPerDegree;
}

}  // namespace

RigAngles rig_angles(const Matrix3& world_to_camera, MirrorRole role) {
  // R = R_nominal Aᵀ ⇒ A = Rᵀ R_nominal; A = Rz(−ψ) Rx(θ) Ry(φ) has third row
  // (−cθ sφ, sθ, cθ cφ) and second column (sψ cθ, cψ cθ, sθ).
  const Mat3 a =
      to_eigen(world_to_camera).transpose() * to_eigen(nominal_orientation(role).world_to_camera);
  RigAngles out;
  out.pitch_deg = std::asin(std::clamp(a(2, 1), -1.0, 1.0)) / kRadiansPerDegree;
  out.roll_deg = std::atan2(-a(2, 0), a(2, 2)) / kRadiansPerDegree;
  out.heading_deg = std::atan2(a(0, 1), a(1, 1)) / kRadiansPerDegree;
  return out;
}

Matrix3 world_to_camera_from_angles(const RigAngles& angles, MirrorRole role) {
  const Mat3 a =
      (Eigen::AngleAxisd(-angles.heading_deg * kRadiansPerDegree, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(angles.pitch_deg * kRadiansPerDegree, Eigen::Vector3d::UnitX()) *
       Eigen::AngleAxisd(angles.roll_deg * kRadiansPerDegree, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  return from_eigen(to_eigen(nominal_orientation(role).world_to_camera) * a.transpose());
}

SunTrackResult fit_sun_track(const std::vector<SunObservation>& observations,
                             const UnifiedIntrinsics& intrinsics,
                             const UnifiedIntrinsics& intrinsics_sigma, const Site& site,
                             const SunTrackOptions& options,
                             const std::vector<RejectedView>& rejected_before) {
  validate(intrinsics);
  SunTrackResult result;
  result.rejected = rejected_before;
  result.intrinsics = intrinsics;
  result.sigma = intrinsics_sigma;
  // 1. Solar directions; the frames that cannot be used are named with the reason.
  std::vector<Eigen::Vector3d> world, lifted;
  for (const SunObservation& o : observations) {
    check_observation(o);
    sun::SolarPositionInput input =
        sun::solar_position_input(o.time, site.latitude_deg, site.longitude_deg, site.elevation_m);
    input.pressure_hpa = site.pressure_hpa;
    input.temperature_c = site.temperature_c;
    const sun::SolarPosition position = sun::solar_position(input);
    const double elevation_deg = 90.0 - position.zenith_deg;
    if (elevation_deg < options.min_elevation_deg) {
      result.rejected.push_back(
          {o.name, fmt::format("the sun is {:.2f}° above the horizon, below the {:.1f}° limit",
                               elevation_deg, options.min_elevation_deg)});
      continue;
    }
    const auto l = lift(intrinsics, o.centroid);
    if (!l) {
      result.rejected.push_back(
          {o.name, fmt::format("the centroid ({:.2f}, {:.2f}) px lies outside the mirror model's "
                               "valid image",
                               o.centroid.u_px, o.centroid.v_px)});
      continue;
    }
    const Vec3 d = sun::sun_direction_enu(position);
    SunFrame f;
    f.name = o.name;
    f.time = sun::format_iso8601_local(o.time,
                                       o.time.hour + o.time.minute / 60.0 + o.time.second / 3600.0);
    f.sun_zenith_deg = position.zenith_deg;
    f.sun_azimuth_deg = position.azimuth_deg;
    f.sun_enu = {d.x, d.y, d.z};
    f.centroid = o.centroid;
    f.sigma_px = o.sigma_px;
    result.used.push_back(f);
    world.emplace_back(d.x, d.y, d.z);
    lifted.emplace_back(l->x, l->y, -l->z);  // b = S l
  }
  const std::size_t n = result.used.size();
  if (n < options.min_frames)
    throw Error(
        {.field = "frames",
         .expected = fmt::format("at least {} frames with a usable sun", options.min_frames),
         .got = std::to_string(n)},
        "too few sun observations to orient the mirror" + rejected_list(result.rejected));
  result.spread_deg = spread_deg(world);
  if (result.spread_deg < options.min_spread_deg)
    throw Error({.field = "frames",
                 .expected = fmt::format("sun directions spread at least {:.1f}° (a longer part "
                                         "of the day)",
                                         options.min_spread_deg),
                 .got = fmt::format("{:.2f}° over {} frames", result.spread_deg, n)},
                "the sun track is too short to fix the rotation about the sun's mean direction" +
                    rejected_list(result.rejected));
  // 2. Wahba's problem by SVD (Markley 1988): R0 maximises Σ w b·(R d), here w_i = 1/σ_i².
  Mat3 b = Mat3::Zero();
  for (std::size_t i = 0; i < n; ++i)
    b += lifted[i] * world[i].transpose() / (result.used[i].sigma_px * result.used[i].sigma_px);
  const Eigen::JacobiSVD<Mat3> svd(b, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const double sign = svd.matrixU().determinant() * svd.matrixV().determinant() < 0 ? -1.0 : 1.0;
  const Mat3 r0 =
      svd.matrixU() * Eigen::Vector3d(1.0, 1.0, sign).asDiagonal() * svd.matrixV().transpose();
  double wahba2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = r0 * world[i];
    const double angle = std::atan2(p.cross(lifted[i]).norm(), p.dot(lifted[i]));
    wahba2 += angle * angle;
  }
  result.wahba_rms_deg = std::sqrt(wahba2 / static_cast<double>(n)) / kRadiansPerDegree;

  // 3. Ceres over the rotation (and the intrinsics under priors).
  Eigen::Vector3d rotation = matrix_to_angle_axis(r0);
  UnifiedIntrinsics& in = result.intrinsics;
  double xi[1] = {in.xi}, projection[4] = {in.gamma1_px, in.gamma2_px, in.u0_px, in.v0_px},
         skew[1] = {in.skew}, distortion[4] = {in.k1, in.k2, in.p1, in.p2};
  ceres::Problem problem;
  for (std::size_t i = 0; i < n; ++i) {
    problem.AddResidualBlock(
        SunCost::Create(result.used[i].sun_enu, result.used[i].centroid, result.used[i].sigma_px),
        nullptr, rotation.data(), xi, projection, skew, distortion);
  }
  problem.SetParameterBlockConstant(xi);
  problem.SetParameterBlockConstant(skew);
  result.free_parameters = 3;
  const auto evaluate_rms = [&](double* max_px) {
    double sum2 = 0, worst = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double r[2];
      const double* blocks[] = {rotation.data(), xi, projection, skew, distortion};
      SunCost cost{{world[i].x(), world[i].y(), world[i].z()},
                   result.used[i].centroid.u_px,
                   result.used[i].centroid.v_px,
                   1.0};
      if (!cost(blocks[0], blocks[1], blocks[2], blocks[3], blocks[4], r))
        return std::numeric_limits<double>::infinity();
      sum2 += r[0] * r[0] + r[1] * r[1];
      worst = std::fmax(worst, std::hypot(r[0], r[1]));
      result.used[i].predicted = {result.used[i].centroid.u_px + r[0],
                                  result.used[i].centroid.v_px + r[1]};
      result.used[i].residual_px = std::hypot(r[0], r[1]);
    }
    if (max_px)
      *max_px = worst;
    return std::sqrt(sum2 / static_cast<double>(n));  // RMS of the 2-D residual
  };
  result.initial_rms_px = evaluate_rms(nullptr);
  if (!std::isfinite(result.initial_rms_px))
    throw Error({.field = "frames", .expected = "every sun direction in front of the mirror"},
                "the Wahba start puts a sun direction outside the mirror model's valid domain");
  const bool refine = options.refine_intrinsics;
  if (refine) {
    // Every prior σ is checked before anything is handed to the problem.
    const double ps[5] = {intrinsics_sigma.gamma1_px, intrinsics_sigma.gamma2_px,
                          intrinsics_sigma.u0_px, intrinsics_sigma.v0_px, intrinsics_sigma.k1};
    const char* names[5] = {"gamma1_px", "gamma2_px", "u0_px", "v0_px", "k1"};
    for (std::size_t k = 0; k < 5; ++k)
      if (!(std::isfinite(ps[k]) && ps[k] > 0))
        throw Error({.field = std::string("mirror calibration sigma.") + names[k],
                     .expected = "σ > 0 of gamma1, gamma2, u0, v0 and k1 (the priors)",
                     .got = fmt::format("{}", ps[k])},
                    "cannot refine the mirror intrinsics without their uncertainties");
    auto* p = new PriorCost<4>{};
    for (std::size_t k = 0; k < 4; ++k) {
      p->mean[k] = projection[k];
      p->inv_sigma[k] = 1.0 / ps[k];
    }
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PriorCost<4>, 4, 4>(p), nullptr,
                             projection);
    // k1 is the first entry of the distortion block: the prior reads only p[0].
    auto* k = new PriorCost<1>{{distortion[0]}, {1.0 / intrinsics_sigma.k1}};
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PriorCost<1>, 1, 4>(k), nullptr,
                             distortion);
    problem.SetManifold(distortion, new ceres::SubsetManifold(4, {1, 2, 3}));
    result.free_parameters += 5;
  } else {
    problem.SetParameterBlockConstant(projection);
    problem.SetParameterBlockConstant(distortion);
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = 1e-14;
  solver.gradient_tolerance = 1e-14;
  solver.parameter_tolerance = 1e-14;
  solver.num_threads = 1;
  IterationRecorder recorder(result.iterations, [&] { return evaluate_rms(nullptr); });
  solver.update_state_every_iteration = true;
  solver.callbacks.push_back(&recorder);
  ceres::Solver::Summary summary;
  const report::Stopwatch watch;
  ceres::Solve(solver, &problem, &summary);
  result.solve_time_s = watch.elapsed_s();
  result.solver_report = summary.BriefReport();
  result.termination = ceres::TerminationTypeToString(summary.termination_type);
  if (!summary.IsSolutionUsable() || !std::isfinite(summary.final_cost) || !rotation.allFinite())
    throw Error({.field = "sun track fit", .expected = "a usable solution", .got = summary.message},
                "mirror orientation failed");
  in.gamma1_px = projection[0];
  in.gamma2_px = projection[1];
  in.u0_px = projection[2];
  in.v0_px = projection[3];
  in.k1 = distortion[0];
  validate(in);
  result.intrinsics_refined = refine;
  result.rms_px = evaluate_rms(&result.max_px);
  if (!std::isfinite(result.rms_px))
    throw Error({.field = "sun track fit", .expected = "every sun direction in the valid domain"},
                "mirror orientation failed");
  const double dof = 2.0 * static_cast<double>(n) + (refine ? 5.0 : 0.0) -
                     static_cast<double>(result.free_parameters);
  result.reduced_chi_square =
      dof > 0 ? 2.0 * summary.final_cost / dof : std::numeric_limits<double>::infinity();

  const Mat3 r = angle_axis_to_matrix(rotation.data());
  result.orientation.role = options.role;
  result.orientation.world_to_camera = from_eigen(r);
  result.orientation.source = "sun track";
  const RigAngles angles = rig_angles(result.orientation.world_to_camera, options.role);
  result.heading_deg = angles.heading_deg;
  result.pitch_deg = angles.pitch_deg;
  result.roll_deg = angles.roll_deg;

  // 4. Covariance: of the angle–axis (and the refined intrinsics), then propagated.
  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(covariance_options);
  std::vector<std::pair<const double*, const double*>> pairs = {{rotation.data(), rotation.data()}};
  if (refine) {
    pairs.push_back({projection, projection});
    pairs.push_back({distortion, distortion});
  }
  if (dof > 0 && covariance.Compute(pairs, &problem)) {
    const double s2 = std::max(1.0, result.reduced_chi_square);
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> c_aa;
    covariance.GetCovarianceBlock(rotation.data(), rotation.data(), c_aa.data());
    const Mat3 caa = c_aa * s2;
    // Jacobians by central differences of the world-frame small angles δ (R = R̂ Exp(δ),
    // δ = Log(R̂ᵀ R(aa))) and of (ψ, θ, φ).
    const double h = 1e-7;
    Eigen::Matrix3d j_small, j_angles;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d plus = rotation, minus = rotation;
      plus(k) += h;
      minus(k) -= h;
      const Mat3 rp = angle_axis_to_matrix(plus.data()), rm = angle_axis_to_matrix(minus.data());
      j_small.col(k) =
          (matrix_to_angle_axis(r.transpose() * rp) - matrix_to_angle_axis(r.transpose() * rm)) /
          (2 * h);
      const RigAngles ap = rig_angles(from_eigen(rp), options.role);
      const RigAngles am = rig_angles(from_eigen(rm), options.role);
      j_angles.col(k) = Eigen::Vector3d(ap.heading_deg - am.heading_deg,
                                        ap.pitch_deg - am.pitch_deg, ap.roll_deg - am.roll_deg) /
                        (2 * h);
    }
    const Mat3 c_small = j_small * caa * j_small.transpose();
    const Mat3 c_angles = j_angles * caa * j_angles.transpose();
    for (std::size_t k = 0; k < 3; ++k)
      result.orientation.sigma_rad[k] =
          std::sqrt(std::max(0.0, c_small(static_cast<int>(k), static_cast<int>(k))));
    result.heading_sigma_deg = std::sqrt(std::max(0.0, c_angles(0, 0)));
    result.pitch_sigma_deg = std::sqrt(std::max(0.0, c_angles(1, 1)));
    result.roll_sigma_deg = std::sqrt(std::max(0.0, c_angles(2, 2)));
    if (refine) {
      Eigen::Matrix<double, 4, 4, Eigen::RowMajor> cp;
      covariance.GetCovarianceBlock(projection, projection, cp.data());
      Eigen::Matrix<double, 4, 4, Eigen::RowMajor> cd;
      covariance.GetCovarianceBlock(distortion, distortion, cd.data());
      result.sigma.gamma1_px = std::sqrt(std::max(0.0, cp(0, 0) * s2));
      result.sigma.gamma2_px = std::sqrt(std::max(0.0, cp(1, 1) * s2));
      result.sigma.u0_px = std::sqrt(std::max(0.0, cp(2, 2) * s2));
      result.sigma.v0_px = std::sqrt(std::max(0.0, cp(3, 3) * s2));
      result.sigma.k1 = std::sqrt(std::max(0.0, cd(0, 0) * s2));
    }
    result.covariance_ok = result.heading_sigma_deg > 0 && std::isfinite(result.heading_sigma_deg);
    result.covariance_note = result.covariance_ok
                                 ? "ceres::Covariance (dense SVD), scaled by max(1, reduced "
                                   "chi-square)"
                                 : "the covariance is degenerate";
  } else {
    result.covariance_note = dof > 0 ? "ceres::Covariance failed (rank-deficient Jacobian)"
                                     : "no degrees of freedom left for a covariance";
  }
  if (!result.covariance_ok)
    throw Error(
        {.field = "frames",
         .expected = "a rotation determined by the frames (full-rank Jacobian)",
         .got = result.covariance_note},
        "the sun track does not determine the mirror orientation" + rejected_list(result.rejected));
  validate(result.orientation, "sun track fit");
  return result;
}

}  // namespace rv::calib::mirror
