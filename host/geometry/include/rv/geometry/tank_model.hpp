#pragma once
// The built-in vehicle (issue 11's demo, issue 10's benchmark): a main-battle-tank-like
// closed mesh generated procedurally — hull with sloped glacis, tracks and road wheels,
// turret and gun barrel — in the vehicle frame (x forward, y left, z up, origin on the
// ground under the hull centre), about 7.5 m × 3.6 m × 2.4 m (9.3 m long with the gun), with
// texture coordinates (a box projection: texture space 0..1 spans 12.8 m, so a 256² map has
// 5 cm texels) and materials "hull" (hull and turret), "track" (tracks, road wheels),
// "barrel". Every part is closed on its own and wound counter-clockwise seen from outside.
// `subdivisions` refines every face (triangle count grows as its square) so that the same
// shape can hold from a few thousand to tens of millions of triangles.
#include <cstddef>
#include <cstdint>

#include "rv/geometry/coating_map.hpp"
#include "rv/geometry/mesh.hpp"

namespace rv::geometry {

struct TankModelOptions {
  std::size_t subdivisions = 1;  // >= 1
};
Mesh make_tank_model(const TankModelOptions& options);
// Triangles of the tank at `subdivisions` (2 Q n² for the Q coarse quads, Q = 226).
std::size_t tank_triangle_count(std::size_t subdivisions);
// The smallest subdivision whose tank has at least `triangles` triangles.
std::size_t tank_subdivisions_for(std::size_t triangles);

// A three-colour woodland camouflage pattern (smooth random blobs, reproducible from the
// seed) for the tank's texture space: texel values 0, 1, 2.
CoatingMap make_camouflage_map(std::size_t size_px, std::uint64_t seed);

}  // namespace rv::geometry
