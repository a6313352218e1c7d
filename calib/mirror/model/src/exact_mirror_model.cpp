#include "rv/calib/mirror/exact_mirror_model.hpp"

#include <Eigen/Dense>

#include <cmath>

#include "rv/core/error.hpp"

namespace rv::calib::mirror {
namespace {

struct Prepared {
  Eigen::Matrix3d mirror_to_camera;
  Eigen::Vector3d apex_in_camera_m;
  Eigen::Vector3d camera_in_mirror_m;
  double p = 0;
};

Prepared prepare(const ExactMirrorModel& m) {
  Prepared q;
  q.mirror_to_camera = (Eigen::AngleAxisd(m.tilt_x_rad, Eigen::Vector3d::UnitX()) *
                        Eigen::AngleAxisd(m.tilt_y_rad, Eigen::Vector3d::UnitY()))
                           .toRotationMatrix();
  q.apex_in_camera_m = {m.decentre_x_m, m.decentre_y_m, m.camera_distance_m};
  q.camera_in_mirror_m = q.mirror_to_camera.transpose() * (-q.apex_in_camera_m);
  q.p = m.focal_parameter_m;
  return q;
}

// c = x² + y² − 2 p z of a point in M: > 0 on the convex (camera) side of the surface.
double outside_measure(const Eigen::Vector3d& o, double p) {
  return o.x() * o.x() + o.y() * o.y() - 2.0 * p * o.z();
}

Eigen::Vector3d surface_point(double x, double y, double p) {
  return {x, y, (x * x + y * y) / (2.0 * p)};
}

// Unit normal out of the convex side: ∇(x² + y² − 2 p z) ∝ (x, y, −p).
Eigen::Vector3d outward_normal(const Eigen::Vector3d& point, double p) {
  return Eigen::Vector3d(point.x(), point.y(), -p).normalized();
}

// Law of reflection, r = i − 2 (i·n) n (Hecht, "Optics", 4th ed., §4.3).
Eigen::Vector3d reflect(const Eigen::Vector3d& incoming, const Eigen::Vector3d& normal) {
  return incoming - 2.0 * incoming.dot(normal) * normal;
}

// Radial undistortion: r (1 + k1 r² + k2 r⁴) = r_d by Newton from r = r_d; nullopt where the
// derivative 1 + 3 k1 r² + 5 k2 r⁴ is not positive (the fold of the distortion) or no convergence.
std::optional<double> undistort_radius(double k1, double k2, double rd) {
  double r = rd;
  for (int it = 0; it < 60; ++it) {
    const double r2 = r * r;
    const double f = r * (1.0 + k1 * r2 + k2 * r2 * r2) - rd;
    const double df = 1.0 + 3.0 * k1 * r2 + 5.0 * k2 * r2 * r2;
    if (!(df > 0.0))
      return std::nullopt;
    const double step = f / df;
    r -= step;
    if (!std::isfinite(r) || r < 0.0)
      return std::nullopt;
    if (std::abs(step) <= 1e-15 * (1.0 + rd))
      return r;
  }
  return std::nullopt;
}

Direction3 to_direction(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

// The reflected direction (in M) of the camera ray to the surface point above (x, y).
Eigen::Vector3d reflected_at(const Prepared& q, double x, double y) {
  const Eigen::Vector3d point = surface_point(x, y, q.p);
  const Eigen::Vector3d incoming = (point - q.camera_in_mirror_m).normalized();
  return reflect(incoming, outward_normal(point, q.p));
}

}  // namespace

const char* to_string(ExactStatus status) {
  switch (status) {
    case ExactStatus::ok:
      return "ok";
    case ExactStatus::missed_mirror:
      return "missed the mirror";
    case ExactStatus::outside_rim:
      return "beyond the mirror rim";
    case ExactStatus::undistortion_failed:
      return "beyond the fold of the lens distortion";
    case ExactStatus::no_convergence:
      return "no convergence of the reflection-law solver";
    case ExactStatus::behind_camera:
      return "behind the camera";
  }
  return "unknown";
}

void validate(const ExactMirrorModel& m) {
  const auto check = [](double v, const char* field, bool positive) {
    if (!std::isfinite(v) || (positive && !(v > 0.0)))
      throw Error({.field = field,
                   .expected = positive ? "a finite number > 0" : "a finite number",
                   .got = std::to_string(v)},
                  "invalid exact mirror model");
  };
  check(m.fu_px, "fu_px", true);
  check(m.fv_px, "fv_px", true);
  check(m.cu_px, "cu_px", false);
  check(m.cv_px, "cv_px", false);
  check(m.k1, "k1", false);
  check(m.k2, "k2", false);
  check(m.focal_parameter_m, "focal_parameter_m", true);
  check(m.camera_distance_m, "camera_distance_m", true);
  check(m.decentre_x_m, "decentre_x_m", false);
  check(m.decentre_y_m, "decentre_y_m", false);
  check(m.tilt_x_rad, "tilt_x_rad", false);
  check(m.tilt_y_rad, "tilt_y_rad", false);
  check(m.rim_radius_m, "rim_radius_m", false);
  if (m.rim_radius_m < 0.0)
    throw Error(
        {.field = "rim_radius_m", .expected = ">= 0", .got = std::to_string(m.rim_radius_m)},
        "invalid exact mirror model");
  const Prepared q = prepare(m);
  if (!(outside_measure(q.camera_in_mirror_m, q.p) > 0.0))
    throw Error({.field = "camera_distance_m",
                 .expected = "the camera outside the paraboloid (on its convex side)",
                 .got = "inside"},
                "invalid exact mirror model");
}

ExactRay back_project(const ExactMirrorModel& m, PixelUv pixel) {
  ExactRay out;
  if (!std::isfinite(pixel.u_px) || !std::isfinite(pixel.v_px)) {
    out.status = ExactStatus::undistortion_failed;
    return out;
  }
  const Prepared q = prepare(m);
  const double xd = (pixel.u_px - m.cu_px) / m.fu_px, yd = (pixel.v_px - m.cv_px) / m.fv_px;
  const double rd = std::hypot(xd, yd);
  double scale = 1.0;  // r / r_d
  if (rd > 0.0) {
    const auto r = undistort_radius(m.k1, m.k2, rd);
    if (!r) {
      out.status = ExactStatus::undistortion_failed;
      return out;
    }
    scale = *r / rd;
  }
  const Eigen::Vector3d d_camera = Eigen::Vector3d(xd * scale, yd * scale, 1.0).normalized();
  const Eigen::Vector3d o = q.camera_in_mirror_m;
  const Eigen::Vector3d d = q.mirror_to_camera.transpose() * d_camera;
  // o + t d on x² + y² = 2 p z: a t² + 2 β t + c = 0. With c > 0 (camera outside) both roots
  // have the sign of −β; the near one is t = c / (−β + √(β² − a c)), the form without
  // cancellation that stays exact for a → 0 (axial rays) (Press et al., Numerical Recipes
  // 3rd ed., §5.6, eq. 5.6.4–5.6.5).
  const double a = d.x() * d.x() + d.y() * d.y();
  const double beta = o.x() * d.x() + o.y() * d.y() - q.p * d.z();
  const double c = outside_measure(o, q.p);
  const double discriminant = beta * beta - a * c;
  if (!(beta < 0.0) || discriminant < 0.0) {
    out.status = ExactStatus::missed_mirror;
    return out;
  }
  const double t = c / (std::sqrt(discriminant) - beta);
  const Eigen::Vector3d point = o + t * d;
  const Eigen::Vector3d reflected = reflect(d, outward_normal(point, q.p));
  out.mirror_point_m = to_direction(q.mirror_to_camera * point + q.apex_in_camera_m);
  out.direction = to_direction((q.mirror_to_camera * reflected).normalized());
  out.hit_radius_m = std::hypot(point.x(), point.y());
  out.status = (m.rim_radius_m > 0.0 && out.hit_radius_m > m.rim_radius_m)
                   ? ExactStatus::outside_rim
                   : ExactStatus::ok;
  return out;
}

namespace {

ExactProjection solve(const ExactMirrorModel& m, const Eigen::Vector3d& target_camera,
                      bool finite_point, const ExactProjectionOptions& options) {
  ExactProjection out;
  const Prepared q = prepare(m);
  const Eigen::Matrix3d to_mirror = q.mirror_to_camera.transpose();
  // Target in M: a direction, or a point (its direction from the mirror point is updated).
  const Eigen::Vector3d target_m =
      finite_point ? Eigen::Vector3d(to_mirror * (target_camera - q.apex_in_camera_m))
                   : Eigen::Vector3d((to_mirror * target_camera).normalized());
  const auto target_direction = [&](double x, double y) -> Eigen::Vector3d {
    if (!finite_point)
      return target_m;
    return (target_m - surface_point(x, y, q.p)).normalized();
  };
  // Residual r × T: its norm is the sine of the angle between the reflected ray and the target.
  const auto residual = [&](double x, double y) -> Eigen::Vector3d {
    return reflected_at(q, x, y).cross(target_direction(x, y));
  };
  const auto angle = [&](double x, double y) {
    const Eigen::Vector3d r = reflected_at(q, x, y), t = target_direction(x, y);
    return std::atan2(r.cross(t).norm(), r.dot(t));
  };
  // Seed: the orthographic-camera solution (unified model, ξ = 1) for the target direction.
  const Eigen::Vector3d seed_direction = target_direction(0.0, 0.0);
  if (!(1.0 - seed_direction.z() > 1e-9)) {
    out.status = ExactStatus::missed_mirror;  // straight away from the camera, behind the mirror
    return out;
  }
  double x = q.p * seed_direction.x() / (1.0 - seed_direction.z());
  double y = q.p * seed_direction.y() / (1.0 - seed_direction.z());
  const double h = 1e-7 * q.p;
  Eigen::Vector3d f = residual(x, y);
  for (out.iterations = 0; out.iterations < options.max_iterations; ++out.iterations) {
    out.residual_rad = angle(x, y);
    if (out.residual_rad < options.tolerance_rad)
      break;
    Eigen::Matrix<double, 3, 2> jacobian;
    jacobian.col(0) = (residual(x + h, y) - residual(x - h, y)) / (2.0 * h);
    jacobian.col(1) = (residual(x, y + h) - residual(x, y - h)) / (2.0 * h);
    const Eigen::Vector2d step = jacobian.colPivHouseholderQr().solve(-f);
    if (!step.allFinite())
      break;
    double lambda = 1.0;
    bool improved = false;
    for (int halving = 0; halving < 30; ++halving, lambda *= 0.5) {
      const Eigen::Vector3d trial = residual(x + lambda * step.x(), y + lambda * step.y());
      if (trial.norm() < f.norm()) {
        x += lambda * step.x();
        y += lambda * step.y();
        f = trial;
        improved = true;
        break;
      }
    }
    if (!improved) {
      out.residual_rad = angle(x, y);
      break;
    }
  }
  if (!(out.residual_rad < options.tolerance_rad)) {
    out.status = ExactStatus::no_convergence;
    return out;
  }
  const Eigen::Vector3d point_camera =
      q.mirror_to_camera * surface_point(x, y, q.p) + q.apex_in_camera_m;
  if (!(point_camera.z() > 0.0)) {
    out.status = ExactStatus::behind_camera;
    return out;
  }
  const double xu = point_camera.x() / point_camera.z(), yu = point_camera.y() / point_camera.z();
  const double r2 = xu * xu + yu * yu;
  const double radial = 1.0 + m.k1 * r2 + m.k2 * r2 * r2;
  out.pixel = {m.fu_px * xu * radial + m.cu_px, m.fv_px * yu * radial + m.cv_px};
  if (!std::isfinite(out.pixel.u_px) || !std::isfinite(out.pixel.v_px)) {
    out.status = ExactStatus::behind_camera;
    return out;
  }
  // The pixel must see this mirror point first (and not lie beyond the fold of the distortion).
  const ExactRay back = back_project(m, out.pixel);
  const Eigen::Vector3d seen(back.mirror_point_m.x, back.mirror_point_m.y, back.mirror_point_m.z);
  if (back.status == ExactStatus::undistortion_failed ||
      back.status == ExactStatus::missed_mirror || (seen - point_camera).norm() > 1e-7 * q.p) {
    out.status =
        back.status == ExactStatus::undistortion_failed ? back.status : ExactStatus::missed_mirror;
    return out;
  }
  out.status = (m.rim_radius_m > 0.0 && std::hypot(x, y) > m.rim_radius_m)
                   ? ExactStatus::outside_rim
                   : ExactStatus::ok;
  return out;
}

}  // namespace

ExactProjection project_direction(const ExactMirrorModel& m, Direction3 direction,
                                  const ExactProjectionOptions& options) {
  const Eigen::Vector3d d(direction.x, direction.y, direction.z);
  if (!d.allFinite() || !(d.norm() > 0.0))
    return ExactProjection{};
  return solve(m, d, false, options);
}

ExactProjection project_point(const ExactMirrorModel& m, Direction3 point_m,
                              const ExactProjectionOptions& options) {
  const Eigen::Vector3d p(point_m.x, point_m.y, point_m.z);
  if (!p.allFinite())
    return ExactProjection{};
  return solve(m, p, true, options);
}

}  // namespace rv::calib::mirror
