// Embree 3 ray queries on a Mesh (rv/geometry/ray_scene.hpp).
//
// Buffers: Embree reads vertex (and index) buffers with 16-byte SSE loads and requires the
// buffer to be readable 16 bytes past the start of its last element (Embree 3 API manual,
// rtcSetSharedGeometryBuffer: "the buffer data must be padded to 16 bytes such that the last
// element can be accessed with a 16-byte SSE load instruction"). A std::vector of float
// triples gives no such guarantee, so sharing Mesh::positions_m would read past the end of
// its allocation. The vertices and indices are therefore copied into buffers that Embree
// allocates (rtcSetNewGeometryBuffer, padded by Embree): 12 bytes per vertex and 12 per
// triangle, about 180 MB more for the 10-million-triangle vehicle (whose Mesh holds ~300 MB),
// small against the high-quality BVH itself. The copy also lets degenerate triangles be left out of
// Embree's index: Embree's float intersection test can report a hit on a triangle whose
// double-precision area is zero (its float cross product need not vanish), and such a hit would
// have no normal. Those triangles are counted, kept in the Mesh, and never given to Embree, so they
// never hit; Embree's primitive IDs then map back to mesh triangles through `embree_to_mesh`.
#include "rv/geometry/ray_scene.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/geometry/mesh_checks.hpp"

namespace rv::geometry {
namespace {

const char* embree_error_name(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_UNKNOWN:
      return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
  }
  return "unrecognised error";
}

Vec3 vertex(const Mesh& mesh, std::uint32_t i) {
  const auto& p = mesh.positions_m[i];
  return {static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2])};
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

struct RayScene::State {
  const Mesh* mesh = nullptr;
  RigidTransform to_world{};
  Bounds local_bounds{};
  double vertex_spacing = 0;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<std::uint32_t> embree_to_mesh;  // empty when no triangle was left out
  std::size_t degenerate = 0;
  Bounds bounds{};
  // Embree calls the error function from inside its API calls; a C callback must not throw
  // through Embree, so the message is recorded here and thrown by check() afterwards.
  std::mutex error_mutex;
  std::string error_message;

  static void on_error(void* user, RTCError code, const char* message) {
    auto* self = static_cast<State*>(user);
    const std::lock_guard<std::mutex> lock(self->error_mutex);
    if (self->error_message.empty())
      self->error_message =
          std::string(embree_error_name(code)) + (message ? std::string(": ") + message : "");
  }
  void check(const char* step) {
    const RTCError code = rtcGetDeviceError(device);
    std::string message;
    {
      const std::lock_guard<std::mutex> lock(error_mutex);
      message.swap(error_message);
    }
    if (code != RTC_ERROR_NONE || !message.empty())
      throw rv::Error(std::string("Embree failed at ") + step + ": " +
                      (message.empty() ? std::string(embree_error_name(code)) : message));
  }
  ~State() {
    if (scene)
      rtcReleaseScene(scene);
    if (device)
      rtcReleaseDevice(device);
  }
};

RayScene::RayScene(const Mesh& mesh, const RigidTransform& to_world)
    : state_(std::make_unique<State>()) {
  validate_mesh(mesh, "ray scene");
  if (mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max() - 1U ||
      mesh.positions_m.size() > std::numeric_limits<std::uint32_t>::max() - 1U)
    throw rv::Error("ray scene: more than 2^32 - 2 triangles or vertices, Embree's index limit");
  State& s = *state_;
  s.mesh = &mesh;
  s.to_world = to_world;
  for (const Vec3& v :
       {to_world.translation_m, to_world.axes[0], to_world.axes[1], to_world.axes[2]})
    if (!finite(v))
      throw rv::Error(rv::ErrorContext{.field = "placement", .expected = "finite"},
                      "ray scene: bad placement");

  // Bounds in double (all vertices, as Bounds documents the mesh's extent), in both frames.
  const double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf}, hi = -lo, wlo = lo, whi = hi;
  for (std::uint32_t i = 0; i < mesh.positions_m.size(); ++i) {
    const Vec3 p = vertex(mesh, i);
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    const Vec3 w = to_world.point_to_world(p);
    wlo = {std::min(wlo.x, w.x), std::min(wlo.y, w.y), std::min(wlo.z, w.z)};
    whi = {std::max(whi.x, w.x), std::max(whi.y, w.y), std::max(whi.z, w.z)};
  }
  s.local_bounds = {lo, hi};
  s.bounds = {wlo, whi};
  s.vertex_spacing = float_spacing_m(std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z),
                                               std::abs(hi.x), std::abs(hi.y), std::abs(hi.z)}));

  // Degenerate: the cross product of the edges is exactly zero in double (the edges of float
  // vertices are exact in double, so this is zero area up to one rounding of the products).
  std::vector<bool> degenerate(mesh.triangles.size(), false);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 p0 = vertex(mesh, tri[0]);
    const Vec3 c = cross(vertex(mesh, tri[1]) - p0, vertex(mesh, tri[2]) - p0);
    if (dot(c, c) == 0.0) {
      degenerate[t] = true;
      ++s.degenerate;
    }
  }
  const std::size_t n_kept = mesh.triangles.size() - s.degenerate;
  if (n_kept == 0)
    throw rv::Error(rv::ErrorContext{.file = "ray scene",
                                     .field = "triangles",
                                     .expected = "at least one triangle of non-zero area",
                                     .got = std::to_string(s.degenerate) + " degenerate"},
                    "every triangle of the mesh is degenerate");
  if (s.degenerate > 0) {
    s.embree_to_mesh.reserve(n_kept);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      if (!degenerate[t])
        s.embree_to_mesh.push_back(static_cast<std::uint32_t>(t));
  }

  s.device = rtcNewDevice(nullptr);
  if (!s.device)
    throw rv::Error(std::string("Embree: cannot create a device: ") +
                    embree_error_name(rtcGetDeviceError(nullptr)));
  rtcSetDeviceErrorFunction(s.device, &State::on_error, &s);

  s.scene = rtcNewScene(s.device);
  s.check("rtcNewScene");
  rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_NONE);
  rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_HIGH);

  RTCGeometry geometry = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  s.check("rtcNewGeometry");
  // Released on every path: the scene holds its own reference once attached.
  struct GeometryRef {
    RTCGeometry g;
    ~GeometryRef() {
      if (g)
        rtcReleaseGeometry(g);
    }
  } geometry_ref{geometry};
  rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_HIGH);

  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               mesh.positions_m.size()));
  s.check("rtcSetNewGeometryBuffer(vertex)");
  std::memcpy(vertices, mesh.positions_m.data(), mesh.positions_m.size() * 3 * sizeof(float));

  auto* indices = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), n_kept));
  s.check("rtcSetNewGeometryBuffer(index)");
  if (s.embree_to_mesh.empty()) {
    std::memcpy(indices, mesh.triangles.data(), n_kept * 3 * sizeof(std::uint32_t));
  } else {
    for (std::size_t k = 0; k < n_kept; ++k)
      std::memcpy(indices + 3 * k, mesh.triangles[s.embree_to_mesh[k]].data(),
                  3 * sizeof(std::uint32_t));
  }

  rtcCommitGeometry(geometry);
  s.check("rtcCommitGeometry");
  rtcAttachGeometry(s.scene, geometry);
  s.check("rtcAttachGeometry");
  rtcCommitScene(s.scene);
  s.check("rtcCommitScene (BVH build)");
}

RayScene::~RayScene() = default;

namespace {

void check_ray(const Vec3& origin, const Vec3& direction, double t_near, double t_far) {
  // 1e-6 on |d|^2: Vec3 normalisation in double lands within a few 1e-16; anything further
  // off is a caller's bug that would scale every t.
  const double d2 = dot(direction, direction);
  if (!finite(origin) || !finite(direction) || !(std::abs(d2 - 1.0) <= 1e-6) || !(t_near >= 0.0) ||
      !(t_far >= t_near) || std::isnan(t_far))
    throw rv::Error(
        rv::ErrorContext{.field = "ray",
                         .expected = "finite origin, unit direction, 0 <= t_near <= t_far",
                         .got = "|d|^2 = " + std::to_string(d2) + ", t_near = " +
                                std::to_string(t_near) + ", t_far = " + std::to_string(t_far)},
        "invalid ray");
}

void fill_ray(RTCRay& ray, const Vec3& origin, const Vec3& direction, double t_near, double t_far) {
  ray.org_x = static_cast<float>(origin.x);
  ray.org_y = static_cast<float>(origin.y);
  ray.org_z = static_cast<float>(origin.z);
  ray.dir_x = static_cast<float>(direction.x);
  ray.dir_y = static_cast<float>(direction.y);
  ray.dir_z = static_cast<float>(direction.z);
  ray.tnear = static_cast<float>(t_near);
  // Infinity stays infinity; finite values that overflow float are clamped to its largest.
  ray.tfar = std::isinf(t_far)
                 ? std::numeric_limits<float>::infinity()
                 : static_cast<float>(
                       std::min(t_far, static_cast<double>(std::numeric_limits<float>::max())));
  ray.time = 0.0F;
  ray.mask = 0xFFFFFFFFU;
  ray.id = 0;
  ray.flags = 0;
}

}  // namespace

namespace {
// The ray's entry into the (slightly enlarged) local box, as a distance along it: Embree then
// starts there, so a camera 3 km away does not put its float rounding (~2e-4 m) into the
// hit. Empty when the ray misses the box within [t_near, t_far] (slab test, Kay & Kajiya
// 1986).
std::optional<double> box_entry(const Vec3& o, const Vec3& d, const Bounds& box, double t_near,
                                double t_far) {
  const Vec3 margin = (box.upper_m - box.lower_m) * 1e-6 + Vec3{1e-6, 1e-6, 1e-6};
  const double ov[3] = {o.x, o.y, o.z}, dv[3] = {d.x, d.y, d.z};
  const double lo[3] = {box.lower_m.x - margin.x, box.lower_m.y - margin.y,
                        box.lower_m.z - margin.z};
  const double hi[3] = {box.upper_m.x + margin.x, box.upper_m.y + margin.y,
                        box.upper_m.z + margin.z};
  double t0 = t_near, t1 = t_far;
  for (int a = 0; a < 3; ++a) {
    if (dv[a] == 0.0) {
      if (ov[a] < lo[a] || ov[a] > hi[a])
        return std::nullopt;
      continue;
    }
    double ta = (lo[a] - ov[a]) / dv[a], tb = (hi[a] - ov[a]) / dv[a];
    if (ta > tb)
      std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1)
      return std::nullopt;
  }
  return t0;
}

// Where Embree's float ray starts: at the box entry, backed off by a little more than the
// box's float rounding so the entry face itself is never skipped.
struct LocalRay {
  Vec3 origin, direction;
  double shift = 0;  // world t = shift + local t
  double t_near = 0, t_far = 0;
};
std::optional<LocalRay> local_ray(const RigidTransform& to_world, const Bounds& box,
                                  const Vec3& origin, const Vec3& direction, double t_near,
                                  double t_far) {
  LocalRay r{to_world.point_to_local(origin), to_world.direction_to_local(direction)};
  const auto entry = box_entry(r.origin, r.direction, box, t_near, t_far);
  if (!entry)
    return std::nullopt;
  const double size = norm(box.upper_m - box.lower_m);
  r.shift = std::max(0.0, *entry - (1e-3 * size + 1e-3));
  r.origin = r.origin + r.direction * r.shift;
  r.t_near = std::max(0.0, t_near - r.shift);
  r.t_far = t_far - r.shift;
  return r;
}
}  // namespace

RayHit RayScene::intersect(const Vec3& origin, const Vec3& direction, double t_near,
                           double t_far) const {
  check_ray(origin, direction, t_near, t_far);
  RayHit hit;
  const auto ray =
      local_ray(state_->to_world, state_->local_bounds, origin, direction, t_near, t_far);
  if (!ray)
    return hit;
  RTCRayHit rh{};
  fill_ray(rh.ray, ray->origin, ray->direction, ray->t_near, ray->t_far);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcIntersect1(state_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
    return hit;
  const Mesh& mesh = *state_->mesh;
  hit.hit = true;
  hit.triangle =
      state_->embree_to_mesh.empty() ? rh.hit.primID : state_->embree_to_mesh[rh.hit.primID];
  hit.u = rh.hit.u;
  hit.v = rh.hit.v;
  const auto& tri = mesh.triangles[hit.triangle];
  const Vec3 p0 = vertex(mesh, tri[0]);
  const Vec3 n = normalized(cross(vertex(mesh, tri[1]) - p0, vertex(mesh, tri[2]) - p0));
  hit.geometric_normal = state_->to_world.direction_to_world(n);
  // Embree's t is float (relative error ~6e-8 of the distance from its origin, which is the
  // box entry); the ray-plane distance in double, t = (p0 − o)·n / (d·n) in the mesh's frame
  // from the ray's own origin, is exact to ~1e-15 relative and keeps shadow-ray offsets
  // small. Near grazing incidence (|d·n| < 1e-3) the plane solve loses more than float
  // does, so Embree's value is kept there.
  const Vec3 o = state_->to_world.point_to_local(origin);
  const double dn = dot(ray->direction, n);
  hit.t =
      std::abs(dn) >= 1e-3 ? dot(p0 - o, n) / dn : ray->shift + static_cast<double>(rh.ray.tfar);
  return hit;
}

bool RayScene::occluded(const Vec3& origin, const Vec3& direction, double t_near,
                        double t_far) const {
  check_ray(origin, direction, t_near, t_far);
  const auto local =
      local_ray(state_->to_world, state_->local_bounds, origin, direction, t_near, t_far);
  if (!local)
    return false;
  RTCRay ray{};
  fill_ray(ray, local->origin, local->direction, local->t_near, local->t_far);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcOccluded1(state_->scene, &context, &ray);
  // Embree sets tfar to -inf when the ray is occluded (Embree 3 API manual, rtcOccluded1).
  return ray.tfar < 0.0F && std::isinf(ray.tfar);
}

const Mesh& RayScene::mesh() const noexcept {
  return *state_->mesh;
}
const RigidTransform& RayScene::to_world() const noexcept {
  return state_->to_world;
}
Bounds RayScene::bounds_m() const noexcept {
  return state_->bounds;
}
Bounds RayScene::local_bounds_m() const noexcept {
  return state_->local_bounds;
}
double RayScene::vertex_spacing_m() const noexcept {
  return state_->vertex_spacing;
}
std::size_t RayScene::degenerate_triangle_count() const noexcept {
  return state_->degenerate;
}

}  // namespace rv::geometry
