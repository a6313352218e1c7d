#pragma once
// Everything one render integrates, resolved and loaded (issue 10): the vehicle's triangles
// in their own frame with their ray queries in the world frame (the RayScene's rigid
// placement, issue 21), the coating of every surface point, the bands
// and, per group of bands that share a light field, the environment, the sun and the
// thermal emission. Built from a scene file by scene_loader.hpp, or directly by tests and
// validations.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rv/brdf/brdf.hpp"
#include "rv/geometry/mesh.hpp"
#include "rv/geometry/ray_scene.hpp"
#include "rv/render/environment_light.hpp"
#include "rv/thermal/planck.hpp"

namespace rv::render {

// Thermal emission L_e = ε(θo) B_band(T) (Kirchhoff: ε = 1 − ρ_dh of the coating).
struct ThermalEmission {
  thermal::WavelengthBand band{};
  std::vector<double> triangle_temperature_k{};  // one per triangle, or empty
  std::vector<double> vertex_temperature_k{};    // one per vertex (interpolated), or empty
  double temperature_k(const geometry::Mesh& mesh, std::uint32_t triangle, float u, float v) const;
};

// Bands lit by the same field: the camera bands under the bundle's sky with the sun, or the
// LWIR band under an LWIR sphere with emission.
struct BandGroup {
  std::string name{};
  std::vector<std::size_t> bands{};  // indices into RenderScene::band_names (= the Brdf bands)
  const EnvironmentLight* environment = nullptr;  // its bands in the order of `bands`
  std::optional<SunDisk> sun{};                   // radiance in the order of `bands`
  const ThermalEmission* emission = nullptr;      // one band only
};

struct RenderScene {
  const geometry::Mesh* mesh =
      nullptr;  // the mesh's own frame; rays->to_world() places it (ENU, m)
  const geometry::RayScene* rays = nullptr;
  // The coating at a surface point: triangle and Embree barycentrics (u, v of vertices 1, 2).
  std::function<const brdf::Brdf&(std::uint32_t triangle, float u, float v)> coating_at{};
  std::vector<std::string> band_names{};
  std::vector<std::string> band_units{};
  std::vector<BandGroup> groups{};
  bool interreflection = false;  // one bounce between vehicle parts (off by default, as the seed)
  double ray_offset_m = 1e-4;    // secondary rays start this far off the surface
  // A vehicle sunk into the terrain (issue 11): surface below this height is hidden, so a
  // camera ray that meets it first sees the terrain (the photograph) instead.
  std::optional<double> clip_below_z_m{};
};

}  // namespace rv::render
