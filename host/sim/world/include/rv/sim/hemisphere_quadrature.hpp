#pragma once
// Quadrature over the upper hemisphere for horizontal irradiance, E = ∫ L(ω) cos Z dω:
// Gauss–Legendre in μ = cos Z on [0, 1] times the uniform (trapezoidal, periodic) rule in
// azimuth. With dω = dμ dφ, E = ∫₀^{2π} ∫₀¹ L μ dμ dφ; for a uniform L the μ-integrand is
// linear, so any rule gives πL exactly (to rounding). For smooth periodic integrands the
// azimuth rule converges spectrally (Trefethen & Weideman 2014, SIAM Review 56(3), §3).
#include <cstddef>
#include <vector>

#include "rv/core/vec3.hpp"

namespace rv::sim {

class HemisphereQuadrature {
 public:
  struct Node {
    Vec3 direction;  // unit, ENU, z = cos Z > 0
    double weight;   // sr, including the cos Z factor: Σ w L(d) ≈ ∫ L cos Z dω
  };

  // rv::Error unless 1 ≤ polar_nodes ≤ 1000 and 1 ≤ azimuth_nodes ≤ 100000.
  HemisphereQuadrature(std::size_t polar_nodes, std::size_t azimuth_nodes);

  const std::vector<Node>& nodes() const noexcept { return nodes_; }
  std::size_t polar_nodes() const noexcept { return polar_nodes_; }
  std::size_t azimuth_nodes() const noexcept { return azimuth_nodes_; }

  template <class F>
  double integrate(F&& radiance_of_direction) const {
    double sum = 0.0;
    for (const auto& node : nodes_)
      sum += node.weight * radiance_of_direction(node.direction);
    return sum;
  }

 private:
  std::size_t polar_nodes_;
  std::size_t azimuth_nodes_;
  std::vector<Node> nodes_;
};

}  // namespace rv::sim
