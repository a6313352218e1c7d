// Rays per second on the built-in tank at about a million triangles (issue 10): closest-hit
// (RayScene::intersect) and occlusion (RayScene::occluded) rays, one thread, so the rates are
// per core. Rays start on a sphere of radius 10 m around the tank's bounding-box centre and
// aim at a random point of the box (uniform), so most of them hit, as camera and shadow rays
// in a render do; the BVH build of the same mesh is timed as well. Run:
//   build/release/host/geometry/rv_bench_geometry --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "rv/geometry/ray_scene.hpp"
#include "rv/geometry/tank_model.hpp"

namespace {

struct Ray {
  rv::Vec3 origin, direction;
};

struct Fixture {
  rv::geometry::Mesh mesh;
  std::unique_ptr<rv::geometry::RayScene> scene;
  std::vector<Ray> rays;
  Fixture() {
    mesh = rv::geometry::make_tank_model(
        {.subdivisions = rv::geometry::tank_subdivisions_for(1'000'000)});
    scene = std::make_unique<rv::geometry::RayScene>(mesh);
    const rv::geometry::Bounds b = scene->bounds_m();
    const rv::Vec3 centre = (b.lower_m + b.upper_m) * 0.5;
    std::mt19937_64 rng(10);
    auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    rays.reserve(1 << 16);
    for (int i = 0; i < (1 << 16); ++i) {
      const double z = 2.0 * uniform() - 1.0, phi = 2.0 * std::numbers::pi * uniform();
      const double r = std::sqrt(1.0 - z * z);
      const rv::Vec3 origin = centre + rv::Vec3{r * std::cos(phi), r * std::sin(phi), z} * 10.0;
      const rv::Vec3 target{b.lower_m.x + uniform() * (b.upper_m.x - b.lower_m.x),
                            b.lower_m.y + uniform() * (b.upper_m.y - b.lower_m.y),
                            b.lower_m.z + uniform() * (b.upper_m.z - b.lower_m.z)};
      rays.push_back({origin, rv::normalized(target - origin)});
    }
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_ClosestHit(benchmark::State& state) {
  Fixture& f = fixture();
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const Ray& r = f.rays[i++ & 0xFFFF];
    const rv::geometry::RayHit h = f.scene->intersect(r.origin, r.direction, 0.0, INFINITY);
    hits += h.hit ? 1 : 0;
    benchmark::DoNotOptimize(h);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["hit_fraction"] =
      static_cast<double>(hits) / static_cast<double>(state.iterations());
  state.counters["triangles"] = static_cast<double>(f.mesh.triangle_count());
}

void BM_Occluded(benchmark::State& state) {
  Fixture& f = fixture();
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const Ray& r = f.rays[i++ & 0xFFFF];
    const bool o = f.scene->occluded(r.origin, r.direction, 0.0, INFINITY);
    hits += o ? 1 : 0;
    benchmark::DoNotOptimize(o);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["hit_fraction"] =
      static_cast<double>(hits) / static_cast<double>(state.iterations());
}

// Generating the ~1M-triangle tank and building its high-quality BVH (Embree uses every
// core it is given for the build, so this one is not per core).
void BM_BuildScene(benchmark::State& state) {
  const rv::geometry::Mesh mesh = rv::geometry::make_tank_model(
      {.subdivisions = rv::geometry::tank_subdivisions_for(1'000'000)});
  for (auto _ : state) {
    const rv::geometry::RayScene scene(mesh);
    benchmark::DoNotOptimize(scene.degenerate_triangle_count());
  }
  state.counters["triangles_per_second"] = benchmark::Counter(
      static_cast<double>(mesh.triangle_count()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_ClosestHit);
BENCHMARK(BM_Occluded);
BENCHMARK(BM_BuildScene)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
