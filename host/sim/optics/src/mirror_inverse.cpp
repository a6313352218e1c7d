#include "rv/sim/mirror_inverse.hpp"

#include <cmath>
#include <string>

#include "rv/core/error.hpp"

namespace rv::sim {
namespace {

struct Residual {
  bool valid = false;
  double a = 0.0;      // component of the outgoing direction along e1
  double b = 0.0;      // along e2
  double angle = 0.0;  // angle between the outgoing direction and d
};

class DirectionResidual {
 public:
  DirectionResidual(const MirrorTracer& tracer, const Vec3& direction)
      : tracer_(tracer), d_(direction) {
    // e1 ⊥ d from the coordinate axis least aligned with d, e2 = d × e1.
    const Vec3 helper = std::abs(d_.x) < 0.6 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
    e1_ = normalized(cross(d_, helper));
    e2_ = cross(d_, e1_);
  }

  Residual at(double u_px, double v_px) const {
    const TraceResult r = tracer_.trace(u_px, v_px);
    if (r.status != TraceStatus::sky_or_ground_ray)
      return {};
    const Vec3& w = r.outgoing.direction;
    const double a = dot(w, e1_);
    const double b = dot(w, e2_);
    return {true, a, b, std::atan2(std::hypot(a, b), dot(w, d_))};
  }

 private:
  const MirrorTracer& tracer_;
  Vec3 d_;
  Vec3 e1_;
  Vec3 e2_;
};

}  // namespace

std::optional<Pixel> find_pixel_for_direction(const MirrorView& view, Vec3 direction,
                                              const DirectionSearchOptions& options) {
  validate(view);
  const double length = norm(direction);
  if (!(std::isfinite(length) && length > 0.0)) {
    throw Error(ErrorContext{.field = "direction", .expected = "a finite non-zero vector"},
                "cannot search for the image of a direction");
  }
  if (options.coarse_grid < 2 || options.max_iterations < 1 || !(options.tolerance_rad > 0.0) ||
      !(options.accept_rad >= options.tolerance_rad)) {
    throw Error(ErrorContext{.field = "DirectionSearchOptions",
                             .expected = "coarse_grid >= 2, max_iterations >= 1, "
                                         "0 < tolerance_rad <= accept_rad"},
                "invalid direction search options");
  }
  const MirrorTracer tracer(view);
  const DirectionResidual residual(tracer, direction / length);
  const double width = static_cast<double>(view.camera.width_px);
  const double height = static_cast<double>(view.camera.height_px);

  // Coarse start: the best traced cell centre.
  Pixel best{};
  Residual best_residual{};
  const double n = static_cast<double>(options.coarse_grid);
  for (std::size_t j = 0; j < options.coarse_grid; ++j) {
    for (std::size_t i = 0; i < options.coarse_grid; ++i) {
      const Pixel p{(static_cast<double>(i) + 0.5) * width / n,
                    (static_cast<double>(j) + 0.5) * height / n};
      const Residual r = residual.at(p.u_px, p.v_px);
      if (r.valid && (!best_residual.valid || r.angle < best_residual.angle)) {
        best = p;
        best_residual = r;
      }
    }
  }
  if (!best_residual.valid)
    return std::nullopt;

  // Newton on (a, b) = 0 with a central-difference Jacobian and step halving.
  Pixel x = best;
  Residual fx = best_residual;
  for (int iteration = 0; iteration < options.max_iterations && fx.angle > options.tolerance_rad;
       ++iteration) {
    const double h = 1e-3;  // px: differences of a smooth map, error O(h²) in the Jacobian
    const Residual up = residual.at(x.u_px + h, x.v_px);
    const Residual um = residual.at(x.u_px - h, x.v_px);
    const Residual vp = residual.at(x.u_px, x.v_px + h);
    const Residual vm = residual.at(x.u_px, x.v_px - h);
    if (!(up.valid && um.valid && vp.valid && vm.valid))
      break;  // at an edge of the image
    const double j11 = (up.a - um.a) / (2.0 * h);
    const double j12 = (vp.a - vm.a) / (2.0 * h);
    const double j21 = (up.b - um.b) / (2.0 * h);
    const double j22 = (vp.b - vm.b) / (2.0 * h);
    const double det = j11 * j22 - j12 * j21;
    if (!(std::abs(det) > 0.0) || !std::isfinite(det))
      break;
    const double du = -(j22 * fx.a - j12 * fx.b) / det;
    const double dv = -(-j21 * fx.a + j11 * fx.b) / det;
    double step = 1.0;
    bool improved = false;
    for (int halving = 0; halving < 40; ++halving, step *= 0.5) {
      const Pixel trial{x.u_px + step * du, x.v_px + step * dv};
      const Residual ft = residual.at(trial.u_px, trial.v_px);
      if (ft.valid && ft.angle < fx.angle) {
        x = trial;
        fx = ft;
        improved = true;
        break;
      }
    }
    if (!improved)
      break;
  }
  if (!(fx.angle <= options.accept_rad))
    return std::nullopt;
  if (!inside_sensor(view.camera, x))
    return std::nullopt;
  return x;
}

}  // namespace rv::sim
