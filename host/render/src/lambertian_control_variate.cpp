#include "lambertian_control_variate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "rv/brdf/lambertian.hpp"
#include "rv/core/parallel_for.hpp"
#include "rv/render/exact_irradiance.hpp"

namespace rv::render::detail {
namespace {
constexpr double kQuantum = 8192.0;  // 2^13

struct Key {
  std::int32_t x, y, z;
  bool operator==(const Key&) const = default;
};
struct KeyHash {
  std::size_t operator()(const Key& k) const noexcept {
    std::uint64_t h = static_cast<std::uint32_t>(k.x);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.y);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.z);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};
Key key_of(const Vec3& n) noexcept {
  return {static_cast<std::int32_t>(std::lround(n.x * kQuantum)),
          static_cast<std::int32_t>(std::lround(n.y * kQuantum)),
          static_cast<std::int32_t>(std::lround(n.z * kQuantum))};
}
Vec3 vertex(const geometry::Mesh& mesh, std::uint32_t i) {
  const auto& v = mesh.positions_m[i];
  return {v[0], v[1], v[2]};
}
// Whether a triangle can show in the image: some vertex in front of the camera, and not all
// of them beyond the same edge of the image.
bool may_be_seen(const PinholeCamera& camera, const Vec3 (&corners)[3]) {
  int left = 0, right = 0, above = 0, below = 0, behind = 0;
  const double w = static_cast<double>(camera.width()), h = static_cast<double>(camera.height());
  for (const Vec3& c : corners) {
    const auto p = camera.project(c);
    if (!p) {
      ++behind;
      continue;
    }
    left += p->x<0.0, right += p->x> w, above += p->y<0.0, below += p->y> h;
  }
  if (behind == 3)
    return false;
  return behind > 0 || !(left == 3 || right == 3 || above == 3 || below == 3);
}
}  // namespace

LambertianControlVariate::LambertianControlVariate(const RenderScene& scene,
                                                   const PinholeCamera* camera, unsigned threads,
                                                   const ControlVariateOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const geometry::Mesh& mesh = *scene.mesh;
  const geometry::RigidTransform& to_world = scene.rays->to_world();
  stats_.triangles = mesh.triangle_count();

  // The distinct normals in the mesh's own frame (as RayScene computes them: the winding
  // normal in double from the float vertices), and each side's weight.
  std::unordered_map<Key, std::uint32_t, KeyHash> index_of;
  normal_of_triangle_.assign(mesh.triangle_count(), kNone);
  std::vector<double> weight;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 p[3] = {vertex(mesh, tri[0]), vertex(mesh, tri[1]), vertex(mesh, tri[2])};
    const Vec3 c = cross(p[1] - p[0], p[2] - p[0]);
    const double length = norm(c);
    if (!(length > 0.0))
      continue;
    const Vec3 n_local = c / length;
    const auto [it, added] =
        index_of.try_emplace(key_of(n_local), static_cast<std::uint32_t>(normals_.size()));
    if (added) {
      normals_.push_back(to_world.direction_to_world(n_local));
      weight.resize(weight.size() + 2, 0.0);
    }
    const std::uint32_t k = it->second;
    normal_of_triangle_[t] = k;
    // Only Lambertian facets use the table (judged at the centroid: a facet whose other points
    // are Lambertian under a camouflage map then goes without it, unbiased).
    if (dynamic_cast<const brdf::LambertianBrdf*>(
            &scene.coating_at(static_cast<std::uint32_t>(t), 1.0f / 3, 1.0f / 3)) == nullptr)
      continue;
    const double area = 0.5 * length;
    if (camera == nullptr) {
      weight[2 * k] += area;
      weight[2 * k + 1] += area;
      continue;
    }
    const Vec3 world[3] = {to_world.point_to_world(p[0]), to_world.point_to_world(p[1]),
                           to_world.point_to_world(p[2])};
    if (!may_be_seen(*camera, world))
      continue;
    const Vec3 to_camera = camera->position_m() - (world[0] + world[1] + world[2]) / 3.0;
    const double d2 = dot(to_camera, to_camera);
    if (!(d2 > 0.0))
      continue;
    const double cos_view = dot(normals_[k], to_camera) / std::sqrt(d2);
    weight[2 * k + (cos_view >= 0.0 ? 0 : 1)] += area * std::abs(cos_view) / d2;  // solid angle
  }
  for (std::size_t i = 0; i < weight.size(); ++i)
    if (weight[i] > 0.0)
      ++stats_.distinct_normals;

  // The heaviest sides first (ties by index, so the table never depends on hashing order).
  std::vector<std::uint32_t> order(weight.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return weight[a] > weight[b]; });
  const double total = std::accumulate(weight.begin(), weight.end(), 0.0);
  entry_.assign(weight.size(), kNone);
  std::vector<Vec3> entry_normal;
  double covered = 0.0;
  // Solid angle to pixels: a pixel subtends 1 / f² sr at the image's centre.
  const double pixels_per_sr =
      camera != nullptr ? camera->focal_length_px() * camera->focal_length_px() : 0.0;
  for (const std::uint32_t side : order) {
    if (!(weight[side] > 0.0) || entry_normal.size() >= options.max_entries)
      break;
    if (total > 0.0 && covered >= (1.0 - options.uncovered) * total)
      break;
    if (camera != nullptr && weight[side] * pixels_per_sr < options.min_pixels_per_entry) {
      // The sides are in decreasing weight: every one left is below the threshold too.
      for (const std::uint32_t rest : order)
        if (weight[rest] > 0.0 && weight[rest] * pixels_per_sr < options.min_pixels_per_entry)
          ++stats_.below_pixel_threshold;
      break;
    }
    entry_[side] = static_cast<std::uint32_t>(entry_normal.size());
    entry_normal.push_back(side % 2 == 0 ? normals_[side / 2] : -normals_[side / 2]);
    covered += weight[side];
  }
  stats_.table_entries = entry_normal.size();
  stats_.covered_weight = total > 0.0 ? covered / total : 1.0;

  // E per entry and group, the entries shared out over the threads.
  groups_ = scene.groups.size();
  group_has_field_.assign(groups_, false);
  group_offset_.assign(groups_, 0);
  for (std::size_t g = 0; g < groups_; ++g) {
    group_offset_[g] = values_per_entry_;
    if (const EnvironmentLight* field = scene.groups[g].environment) {
      group_has_field_[g] = true;
      values_per_entry_ += field->band_count();
    }
  }
  values_.assign(entry_normal.size() * values_per_entry_, 0.0);
  for (std::size_t g = 0; g < groups_; ++g) {
    if (!group_has_field_[g] || entry_normal.empty())
      continue;
    const ExactIrradiance exact(*scene.groups[g].environment);
    const std::size_t bands = exact.band_count();
    parallel_for(entry_normal.size(), threads, [&](std::size_t e) {
      exact.irradiance(
          entry_normal[e],
          std::span<double>(values_.data() + e * values_per_entry_ + group_offset_[g], bands));
    });
  }
  stats_.setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

const double* LambertianControlVariate::irradiance(std::size_t group, std::uint32_t triangle,
                                                   const Vec3& facing_normal) const noexcept {
  if (group >= groups_ || !group_has_field_[group] || triangle >= normal_of_triangle_.size())
    return nullptr;
  const std::uint32_t k = normal_of_triangle_[triangle];
  if (k == kNone)
    return nullptr;
  const std::uint32_t e = entry_[2 * k + (dot(facing_normal, normals_[k]) >= 0.0 ? 0 : 1)];
  return e == kNone ? nullptr : values_.data() + e * values_per_entry_ + group_offset_[group];
}

}  // namespace rv::render::detail
