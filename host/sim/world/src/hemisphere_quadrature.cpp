#include "rv/sim/hemisphere_quadrature.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "rv/core/error.hpp"
#include "rv/sim/gauss_legendre.hpp"

namespace rv::sim {

HemisphereQuadrature::HemisphereQuadrature(std::size_t polar_nodes, std::size_t azimuth_nodes)
    : polar_nodes_(polar_nodes), azimuth_nodes_(azimuth_nodes) {
  if (azimuth_nodes == 0 || azimuth_nodes > 100000) {
    throw Error(
        {.field = "azimuth_nodes", .expected = "1 to 100000", .got = std::to_string(azimuth_nodes)},
        "hemisphere quadrature undefined");
  }
  const QuadratureRule polar = gauss_legendre_unit_interval(polar_nodes);
  const double azimuth_step = 2.0 * std::numbers::pi / static_cast<double>(azimuth_nodes);
  nodes_.reserve(polar_nodes * azimuth_nodes);
  for (std::size_t i = 0; i < polar_nodes; ++i) {
    const double mu = polar.nodes[i];
    const double sin_zenith = std::sqrt(1.0 - mu * mu);
    const double weight = polar.weights[i] * mu * azimuth_step;
    for (std::size_t j = 0; j < azimuth_nodes; ++j) {
      const double phi = (static_cast<double>(j) + 0.5) * azimuth_step;
      nodes_.push_back({Vec3{sin_zenith * std::cos(phi), sin_zenith * std::sin(phi), mu}, weight});
    }
  }
}

}  // namespace rv::sim
