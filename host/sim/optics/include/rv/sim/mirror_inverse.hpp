#pragma once
// The inverse of the exact mirror trace: where on the sensor a distant direction is seen.
// Used by tests (point sources, the sun) and by the captures to place features; it solves
// the forward trace, so it inherits its exactness.
#include <optional>

#include "rv/core/vec3.hpp"
#include "rv/sim/mirror_view.hpp"
#include "rv/sim/ray.hpp"

namespace rv::sim {

struct DirectionSearchOptions {
  std::size_t coarse_grid = 48;  // coarse samples per sensor side for the start
  int max_iterations = 60;       // Newton iterations
  double tolerance_rad = 1e-12;  // stop when the outgoing ray is this close to d
  double accept_rad = 1e-9;      // accept the answer only within this angle
};

// The sensor position whose traced outgoing ray (status sky_or_ground_ray) has direction
// `direction` (rig frame, any length > 0), or nullopt when no position on the sensor sees it
// (in the blind spot, beyond the rim, behind the mirror, off the sensor).
//
// Method: the best of a coarse grid of traced positions starts a Newton iteration on the
// two components of the outgoing direction across d (an orthonormal pair e1, e2 ⊥ d), with
// the 2×2 Jacobian from central differences of the trace and a step-halving line search
// (Dennis & Schnabel, "Numerical Methods for Unconstrained Optimization and Nonlinear
// Equations", 1983, §6.3). A far-field direction is seen from a mirror point that depends
// on the parallax of the mirror only, so this is the exact point-source image in the limit
// of an infinitely distant source.
std::optional<Pixel> find_pixel_for_direction(const MirrorView& view, Vec3 direction,
                                              const DirectionSearchOptions& options = {});

}  // namespace rv::sim
