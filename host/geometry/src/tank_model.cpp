// The built-in procedural vehicle (rv/geometry/tank_model.hpp; dimensions in
// docs/formats/meshes.md, "The built-in tank").
//
// Every part is a convex solid given by two rings of m points (m even) joined by m side quads,
// each ring closed by a fan of (m - 2) / 2 quads. Every coarse quad is split into an n × n grid
// (2 n² triangles), so the triangle count is 2 Q n² for Q coarse quads. Neighbouring quads
// share whole edges, and points on an edge are computed from the edge's end points in one
// canonical order, so the two sides of every edge get bit-identical vertices: each part is
// closed (rv::geometry::edge_report) at every subdivision, with no T-junctions. Orientation
// needs no bookkeeping: a part is convex, so a quad faces outward exactly when its normal
// points away from the part's centroid, and quads are flipped to make it so.
#include "rv/geometry/tank_model.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/core/vec3.hpp"

namespace rv::geometry {
namespace {

// Texture space: a box projection on the plane across each face's dominant normal axis,
// s, t = coordinate / 12.8 m + 0.5, so one 256-texel tile spans 12.8 m (5 cm per texel) and
// covers the whole vehicle (9.3 m with the gun) once.
constexpr double kTextureTile_m = 12.8;

constexpr std::uint32_t kHull = 0, kTrack = 1, kBarrel = 2;

struct Quad {
  std::array<Vec3, 4> corners;  // counter-clockwise seen from outside
  std::uint32_t material;
};

using Ring = std::vector<Vec3>;

// One convex solid from two rings of equal, even size.
void add_solid(std::vector<Quad>& quads, const Ring& a, const Ring& b, std::uint32_t material) {
  const std::size_t m = a.size();
  Vec3 centroid{};
  for (std::size_t i = 0; i < m; ++i)
    centroid += a[i] + b[i];
  centroid = centroid / static_cast<double>(2 * m);
  std::vector<std::array<Vec3, 4>> faces;
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t j = (i + 1) % m;
    faces.push_back({a[i], a[j], b[j], b[i]});
  }
  for (const Ring* ring : {&a, &b})
    for (std::size_t k = 1; k + 2 < m; k += 2)
      faces.push_back({(*ring)[0], (*ring)[k], (*ring)[k + 1], (*ring)[k + 2]});
  for (auto& f : faces) {
    const Vec3 normal = cross(f[2] - f[0], f[3] - f[1]);
    const Vec3 middle = (f[0] + f[1] + f[2] + f[3]) / 4.0;
    if (dot(normal, middle - centroid) < 0.0)
      std::swap(f[1], f[3]);
    quads.push_back({f, material});
  }
}

// A prism: profile points (first, second coordinate) in a plane, extruded along `axis`
// (0 = x, 1 = y, 2 = z) from `from` to `to`.
Ring profile_ring(const std::vector<std::array<double, 2>>& profile, int axis, double at) {
  Ring r;
  for (const auto& p : profile) {
    if (axis == 1)
      r.push_back({p[0], at, p[1]});  // profile in (x, z)
    else if (axis == 0)
      r.push_back({at, p[0], p[1]});  // profile in (y, z)
    else
      r.push_back({p[0], p[1], at});  // profile in (x, y)
  }
  return r;
}

std::vector<std::array<double, 2>> octagon(double centre_a, double centre_b, double radius) {
  std::vector<std::array<double, 2>> p;
  for (int k = 0; k < 8; ++k) {
    const double phi =
        (static_cast<double>(k) + 0.5) * std::numbers::pi / 4.0;  // a flat at the bottom
    p.push_back({centre_a + radius * std::cos(phi), centre_b + radius * std::sin(phi)});
  }
  return p;
}

std::vector<Quad> coarse_quads() {
  std::vector<Quad> q;
  // Hull: hexagonal side profile (x, z) — rear plate, belly, lower front plate, glacis, deck.
  const std::vector<std::array<double, 2>> hull{{-3.30, 0.45}, {3.05, 0.45},  {3.75, 0.95},
                                                {2.35, 1.55},  {-3.55, 1.55}, {-3.70, 1.05}};
  add_solid(q, profile_ring(hull, 1, -1.15), profile_ring(hull, 1, 1.15), kHull);
  // Track runs (with their skirts) on each side: sloped front and rear.
  const std::vector<std::array<double, 2>> track{{-3.05, 0.00}, {3.05, 0.00},  {3.60, 0.55},
                                                 {3.35, 0.95},  {-3.45, 0.95}, {-3.65, 0.55}};
  for (const double side : {1.0, -1.0})
    add_solid(q, profile_ring(track, 1, side * 1.15), profile_ring(track, 1, side * 1.75), kTrack);
  // Six road-wheel hubs per side, standing 5 cm proud of the track's outer face.
  for (const double side : {1.0, -1.0})
    for (int w = 0; w < 6; ++w) {
      const auto wheel = octagon(-2.45 + 0.98 * static_cast<double>(w), 0.40, 0.34);
      add_solid(q, profile_ring(wheel, 1, side * 1.72), profile_ring(wheel, 1, side * 1.80),
                kTrack);
    }
  // Turret: an octagonal frustum (chamfered rectangle 3.10 m × 2.40 m, chamfers 0.45 m) from
  // the deck (z 1.55 m) to z 2.40 m, its top the base scaled by 0.75 about the centre.
  const double xc = -0.35, a = 1.55, b = 1.20, c = 0.45, s = 0.75;
  const std::vector<std::array<double, 2>> base{{a, -b + c},  {a, b - c},  {a - c, b},
                                                {-a + c, b},  {-a, b - c}, {-a, -b + c},
                                                {-a + c, -b}, {a - c, -b}};
  Ring bottom, top;
  for (const auto& p : base) {
    bottom.push_back({xc + p[0], p[1], 1.55});
    top.push_back({xc + s * p[0], s * p[1], 2.40});
  }
  add_solid(q, bottom, top, kHull);
  // Gun barrel: an octagonal prism (circumradius 9 cm) along x at z 1.95 m, from inside the
  // turret (x 0.9 m) to x 5.6 m, over the glacis.
  const auto barrel = octagon(0.0, 1.95, 0.09);
  add_solid(q, profile_ring(barrel, 0, 0.9), profile_ring(barrel, 0, 5.6), kBarrel);
  return q;
}

bool less(const Vec3& p, const Vec3& q) {
  return p.x != q.x ? p.x < q.x : (p.y != q.y ? p.y < q.y : p.z < q.z);
}

// Point k of n along edge (p, q), computed from the edge's end points in one fixed order so
// that both quads sharing the edge get the same bits.
Vec3 edge_point(const Vec3& p, const Vec3& q, std::size_t k, std::size_t n) {
  if (less(q, p))
    return edge_point(q, p, n - k, n);
  const double s = static_cast<double>(k) / static_cast<double>(n);
  return p * (1.0 - s) + q * s;
}

std::array<float, 3> to_float(const Vec3& p) {
  return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
}

void emit(Mesh& mesh, const Quad& quad, std::size_t n) {
  const auto& c = quad.corners;
  const Vec3 normal = cross(c[2] - c[0], c[3] - c[1]);
  const double ax = std::abs(normal.x), ay = std::abs(normal.y), az = std::abs(normal.z);
  const int dominant = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
  const auto base = static_cast<std::uint32_t>(mesh.positions_m.size());
  for (std::size_t j = 0; j <= n; ++j)
    for (std::size_t i = 0; i <= n; ++i) {
      Vec3 p;
      if (j == 0)
        p = edge_point(c[0], c[1], i, n);
      else if (j == n)
        p = edge_point(c[3], c[2], i, n);
      else if (i == 0)
        p = edge_point(c[0], c[3], j, n);
      else if (i == n)
        p = edge_point(c[1], c[2], j, n);
      else {
        const double s = static_cast<double>(i) / static_cast<double>(n);
        const double t = static_cast<double>(j) / static_cast<double>(n);
        p = c[0] * ((1 - s) * (1 - t)) + c[1] * (s * (1 - t)) + c[2] * (s * t) +
            c[3] * ((1 - s) * t);
      }
      mesh.positions_m.push_back(to_float(p));
      const double u = dominant == 0 ? p.y : p.x;
      const double v = dominant == 2 ? p.y : p.z;
      mesh.texcoords.push_back({static_cast<float>(u / kTextureTile_m + 0.5),
                                static_cast<float>(v / kTextureTile_m + 0.5)});
    }
  const auto row = static_cast<std::uint32_t>(n + 1);
  for (std::uint32_t j = 0; j < n; ++j)
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t v00 = base + j * row + i, v10 = v00 + 1, v01 = v00 + row, v11 = v01 + 1;
      mesh.triangles.push_back({v00, v10, v11});
      mesh.triangles.push_back({v00, v11, v01});
      mesh.triangle_material.push_back(quad.material);
      mesh.triangle_material.push_back(quad.material);
    }
}

}  // namespace

std::size_t tank_triangle_count(std::size_t subdivisions) {
  static const std::size_t quads = coarse_quads().size();
  return 2 * quads * subdivisions * subdivisions;
}

Mesh make_tank_model(const TankModelOptions& options) {
  const std::size_t n = options.subdivisions;
  // 2^32 vertices is Embree's (and Mesh's uint32 indices') limit: (n + 1)² Q vertices.
  if (n < 1 || n > 4000)
    throw rv::Error(
        rv::ErrorContext{
            .field = "subdivisions", .expected = "1 .. 4000", .got = std::to_string(n)},
        "tank model subdivisions out of range");
  const std::vector<Quad> quads = coarse_quads();
  if (static_cast<double>(quads.size()) * static_cast<double>((n + 1) * (n + 1)) > 4.0e9)
    throw rv::Error(rv::ErrorContext{.field = "subdivisions",
                                     .expected = "fewer than 2^32 vertices",
                                     .got = std::to_string(n)},
                    "tank model too large for 32-bit indices");
  Mesh mesh;
  mesh.materials = {"hull", "track", "barrel"};
  const std::size_t vertices = quads.size() * (n + 1) * (n + 1);
  mesh.positions_m.reserve(vertices);
  mesh.texcoords.reserve(vertices);
  mesh.triangles.reserve(tank_triangle_count(n));
  mesh.triangle_material.reserve(tank_triangle_count(n));
  for (const Quad& q : quads)
    emit(mesh, q, n);
  return mesh;
}

std::size_t tank_subdivisions_for(std::size_t triangles) {
  std::size_t n = static_cast<std::size_t>(
      std::sqrt(static_cast<double>(triangles) / static_cast<double>(tank_triangle_count(1))));
  if (n < 1)
    n = 1;
  while (n > 1 && tank_triangle_count(n - 1) >= triangles)
    --n;
  while (tank_triangle_count(n) < triangles)
    ++n;
  return n;
}

}  // namespace rv::geometry
