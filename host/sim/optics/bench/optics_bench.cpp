// Rays per second of the exact mirror trace, for the budget of a full capture: a 6-MP
// mirror image at 4 × 4 samples per pixel is about 96 M rays (issue 3, "Performance").
//   rv_bench_optics                      all cases
//   rv_bench_optics --benchmark_filter=Tracer
// items_per_second is rays per second on one core.
#include <benchmark/benchmark.h>

#include <cstddef>

#include "rv/sim/mirror_view.hpp"
#include "rv/sim/pixel_sampling.hpp"

namespace {

using rv::sim::MirrorAssemblySpec;
using rv::sim::MirrorTracer;
using rv::sim::MirrorView;

// The reference sky assembly of rigs/sim.toml on a Nikon D100-sized sensor (3008 × 2000,
// 7.8 µm), the rim filling 95 % of the short half-side, a 40 mm camera body and a mount arm.
MirrorView reference_view(double k1, double k2) {
  MirrorAssemblySpec spec;
  spec.camera.pixel_pitch_m = 7.8e-6;
  spec.camera.width_px = 3008;
  spec.camera.height_px = 2000;
  spec.camera.k1 = k1;
  spec.camera.k2 = k2;
  spec.focal_parameter_m = 0.020;
  spec.rim_radius_m = 0.025;
  spec.camera_distance_m = 0.700;
  spec.camera.focal_length_m = rv::sim::focal_length_to_fit_rim_m(
      spec.rim_radius_m, spec.focal_parameter_m, spec.camera_distance_m, spec.camera.pixel_pitch_m,
      spec.camera.width_px, spec.camera.height_px, 0.95);
  spec.occluder_radius_m = 0.040;
  spec.occluder_back_m = 0.15;
  spec.mount_arm = rv::sim::CylinderOccluder{{0.0, 0.0, 0.75}, {0.5, 0.0, 0.75}, 0.01};
  return rv::sim::make_mirror_view(spec);
}

// One benchmark iteration traces all 16 samples of one pixel, walking the image row by row.
template <typename TraceFn>
void trace_image(benchmark::State& state, const MirrorView& view, TraceFn&& trace) {
  const rv::sim::StratifiedPixelSampler sampler(4, 1234);
  const std::size_t width = view.camera.width_px;
  const std::size_t height = view.camera.height_px;
  std::size_t column = 0;
  std::size_t row = 0;
  double sink = 0.0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < sampler.samples_per_pixel(); ++k) {
      const rv::sim::Pixel p = sampler.sample(column, row, k);
      sink += trace(p.u_px, p.v_px).outgoing.direction.z;
    }
    if (++column == width) {
      column = 0;
      if (++row == height)
        row = 0;
    }
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations() *
                          static_cast<benchmark::IterationCount>(sampler.samples_per_pixel()));
}

void BM_MirrorTracer(benchmark::State& state) {
  const MirrorView view = reference_view(0.0, 0.0);
  const MirrorTracer tracer(view);
  trace_image(state, view, [&](double u, double v) { return tracer.trace(u, v); });
}
BENCHMARK(BM_MirrorTracer);

void BM_MirrorTracer_Distorted(benchmark::State& state) {
  const MirrorView view = reference_view(-0.5, 0.2);
  const MirrorTracer tracer(view);
  trace_image(state, view, [&](double u, double v) { return tracer.trace(u, v); });
}
BENCHMARK(BM_MirrorTracer_Distorted);

void BM_trace_mirror_pixel(benchmark::State& state) {
  const MirrorView view = reference_view(0.0, 0.0);
  trace_image(state, view,
              [&](double u, double v) { return rv::sim::trace_mirror_pixel(view, u, v); });
}
BENCHMARK(BM_trace_mirror_pixel);

}  // namespace

BENCHMARK_MAIN();
