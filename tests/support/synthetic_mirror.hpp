#pragma once
// Test support: the virtual rig's sky mirror at half a D100 frame and chessboard corners
// imaged through its exact ray tracer (rv_sim_optics, rv_sim_captures) with Gaussian noise:
// the ground truth the mirror calibration and the unwarping are tested against. Shared by
// tests/unit/calib_mirror and tests/unit/unwarp.
#include <spdlog/fmt/fmt.h>

#include <Eigen/Dense>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "rv/calib/mirror/mirror_calibration.hpp"
#include "rv/sim/chessboard_scene.hpp"
#include "rv/sim/mirror_inverse.hpp"
#include "rv/sim/mirror_view.hpp"

namespace rv::test_support {

using namespace rv::calib::mirror;

constexpr std::size_t kWidth = 1504, kHeight = 1000;  // half a D100 frame
constexpr double kNoisePx = 0.1;

// facing_up: the sky mirror (else the ground mirror); the misalignment of the mirror.
inline rv::sim::MirrorView rig_view(bool facing_up = true,
                                    const rv::sim::MirrorMisalignment& misalignment = {}) {
  rv::sim::MirrorAssemblySpec spec;  // rigs/sim.toml geometry
  spec.camera.pixel_pitch_m = 2 * 7.8e-6;
  spec.camera.width_px = kWidth;
  spec.camera.height_px = kHeight;
  spec.camera.principal_point_offset_x_px = 4.0;  // not at the image centre
  spec.camera.principal_point_offset_y_px = -3.0;
  spec.focal_parameter_m = 0.020;
  spec.rim_radius_m = 0.025;
  spec.camera_distance_m = 0.700;
  spec.camera.focal_length_m = rv::sim::focal_length_to_fit_rim_m(
      0.025, 0.020, 0.700, spec.camera.pixel_pitch_m, kWidth, kHeight, 0.95);
  spec.facing_up = facing_up;
  spec.misalignment = misalignment;
  return rv::sim::make_mirror_view(spec);
}

// The sensor position (simulator convention) whose exact traced ray passes through the rig
// point X: Gauss–Newton on the offset of X across the ray, started from the position that sees
// X's direction from the apex (an independent solve with the simulator's tracer only).
inline std::optional<rv::sim::Pixel> image_of_point(const rv::sim::MirrorView& view,
                                                    const rv::sim::MirrorTracer& tracer,
                                                    const rv::Vec3& x) {
  auto start = rv::sim::find_pixel_for_direction(view, x - view.mirror.apex_position_m);
  if (!start)
    return std::nullopt;
  double u = start->u_px, v = start->v_px;
  const auto residual = [&](double uu, double vv) -> std::optional<Eigen::Vector3d> {
    const rv::sim::TraceResult t = tracer.trace(uu, vv);
    if (t.status != rv::sim::TraceStatus::sky_or_ground_ray)
      return std::nullopt;
    const rv::Vec3 to = x - t.outgoing.origin_m;
    const Eigen::Vector3d d(t.outgoing.direction.x, t.outgoing.direction.y, t.outgoing.direction.z);
    return d.cross(Eigen::Vector3d(to.x, to.y, to.z).normalized());  // sine of the miss angle
  };
  for (int it = 0; it < 30; ++it) {
    const auto f = residual(u, v);
    if (!f)
      return std::nullopt;
    if (f->norm() < 1e-13)
      return rv::sim::Pixel{u, v};
    const double h = 1e-3;
    const auto fu1 = residual(u + h, v), fu0 = residual(u - h, v), fv1 = residual(u, v + h),
               fv0 = residual(u, v - h);
    if (!fu1 || !fu0 || !fv1 || !fv0)
      return std::nullopt;
    Eigen::Matrix<double, 3, 2> j;
    j.col(0) = (*fu1 - *fu0) / (2 * h);
    j.col(1) = (*fv1 - *fv0) / (2 * h);
    const Eigen::Vector2d step = j.colPivHouseholderQr().solve(-*f);
    u += step.x();
    v += step.y();
  }
  return std::nullopt;
}

struct Synthetic {
  std::vector<CalibrationView> views;
  std::size_t poses = 0;
};

inline Synthetic synthetic_views(const rv::sim::MirrorView& view, std::size_t count,
                                 std::uint64_t seed, double noise_px = kNoisePx,
                                 bool facing_up = true) {
  const rv::sim::MirrorTracer tracer(view);
  const rv::spectral::Spectrum flat("flat", {380.0, 780.0}, {1.0, 1.0});
  std::mt19937 random(static_cast<unsigned>(seed));
  std::normal_distribution<double> noise(0.0, 1.0);
  Synthetic out;
  for (const rv::sim::ChessboardPose& pose : rv::sim::chessboard_poses_around_mirror(
           view.mirror.apex_position_m, facing_up, count, seed)) {
    ++out.poses;
    const rv::sim::ChessboardScene scene({}, pose, flat);
    CalibrationView v;
    v.name = fmt::format("pose {}", out.poses);
    bool visible = true;
    for (const rv::Vec3& corner : scene.inner_corners_m()) {
      const auto pixel = image_of_point(view, tracer, corner);
      if (!pixel || !rv::sim::inside_sensor(view.camera, *pixel)) {
        visible = false;
        break;
      }
      const rv::Vec3 b = pose.orientation.apply_inverse(corner - pose.centre_m);  // board frame
      v.board.push_back({b.x, b.y});
      // OpenCV pixel convention: the simulator's pixel centres are at +0.5.
      v.image.push_back({pixel->u_px - 0.5 + noise_px * noise(random),
                         pixel->v_px - 0.5 + noise_px * noise(random)});
    }
    if (visible)
      out.views.push_back(v);
  }
  return out;
}

}  // namespace rv::test_support
