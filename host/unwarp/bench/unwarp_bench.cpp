// Unwarping speed against OpenCV's cv::remap (issue 8, docs/benchmarks.md): one 6-MP band
// plane (3008 x 2000, float) of a mirror image to the 2048 x 1024 sphere map through the
// same precomputed map (one bilinear sample per output pixel), both single-threaded; and,
// for the record, the full resampling of an apply-calib radiance image (four CFA channels
// with uncertainty and masks, 2 x 2 samples per pixel), building the map and reading it
// from the cache. Run through tools/bench/unwarp_bench.sh.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "rv/calib/mirror/mirror_orientation.hpp"
#include "rv/unwarp/resample.hpp"
#include "rv/unwarp/unwarp_map.hpp"
#include "rv/unwarp/unwarp_map_cache.hpp"

namespace {

constexpr int kWidth = 3008, kHeight = 2000;  // a D100 frame

rv::calib::mirror::UnifiedIntrinsics intrinsics() {
  rv::calib::mirror::UnifiedIntrinsics i;  // the rim (102.7° from the axis) at 935 px
  i.xi = 1.0;
  i.gamma1_px = i.gamma2_px = 748.0;
  i.u0_px = 1503.7;
  i.v0_px = 999.2;
  i.k1 = -0.02;
  return i;
}

const rv::unwarp::UnwarpMap& map_with(int n) {
  static std::map<int, rv::unwarp::UnwarpMap> maps;
  auto it = maps.find(n);
  if (it == maps.end()) {
    rv::unwarp::UnwarpMapOptions o;
    o.height = 1024;
    o.supersample = n;
    it = maps.emplace(n, rv::unwarp::build_unwarp_map(intrinsics(),
                                                      rv::calib::mirror::nominal_orientation(
                                                          rv::calib::mirror::MirrorRole::up),
                                                      kWidth, kHeight, o))
             .first;
  }
  return it->second;
}

std::vector<float> random_plane(std::size_t n, unsigned seed) {
  std::mt19937 r(seed);
  std::uniform_real_distribution<float> u(0.001F, 0.02F);
  std::vector<float> p(n);
  for (float& v : p)
    v = u(r);
  return p;
}

void BM_CvRemap(benchmark::State& state) {
  cv::setNumThreads(1);
  const auto& map = map_with(1);
  const std::vector<float> plane = random_plane(static_cast<std::size_t>(kWidth) * kHeight, 1);
  const cv::Mat src(kHeight, kWidth, CV_32FC1, const_cast<float*>(plane.data()));
  // The same map as cv::remap wants it: one position per output pixel, outside for
  // pixels that are not measured (they come out 0 with BORDER_CONSTANT, as ours do).
  cv::Mat mx(static_cast<int>(map.grid.height()), static_cast<int>(map.grid.width()), CV_32FC1);
  cv::Mat my = mx.clone();
  for (std::size_t i = 0; i < map.category.size(); ++i) {
    const bool m = map.category[i] == 0;
    mx.at<float>(static_cast<int>(i)) = m ? map.sample_u_px[i] : -10.0F;
    my.at<float>(static_cast<int>(i)) = m ? map.sample_v_px[i] : -10.0F;
  }
  cv::Mat dst;
  for (auto _ : state) {
    cv::remap(src, dst, mx, my, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    benchmark::DoNotOptimize(dst.data);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(map.category.size()));
}
BENCHMARK(BM_CvRemap)->Unit(benchmark::kMillisecond);

void BM_RvRemapPlane(benchmark::State& state) {
  const auto& map = map_with(1);
  const std::vector<float> plane = random_plane(static_cast<std::size_t>(kWidth) * kHeight, 1);
  std::vector<float> out(map.category.size());
  const rv::unwarp::ChannelSampling s{.channel = "G", .output_band = "G", .scale = 1.0};
  for (auto _ : state) {
    rv::unwarp::remap_plane(map, plane.data(), kWidth, kHeight, s, out.data(), 1);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(map.category.size()));
}
BENCHMARK(BM_RvRemapPlane)->Unit(benchmark::kMillisecond);

// The whole job of rview unwarp after decoding: an apply-calib image (R, G1, G2, B at half
// resolution, with uncertainty, saturated and invalid planes) through the 2 x 2 map.
void BM_ResampleHemisphere(benchmark::State& state) {
  const auto& map = map_with(2);
  const std::size_t w = kWidth / 2, h = kHeight / 2;
  std::vector<rv::image::BandInfo> bands;
  for (const char* n : {"R", "G1", "G2", "B"})
    bands.push_back({.name = n});
  rv::image::RadianceImage img(w, h, bands);
  img.metadata()["raw"] = {{"cfa", "GBRG"}};
  unsigned seed = 2;
  for (const char* n : {"R", "G1", "G2", "B"}) {
    img.plane(n) = random_plane(w * h, seed++);
    img.set_extra_plane(std::string("uncertainty.") + n, random_plane(w * h, seed++));
    img.set_extra_plane(std::string("saturated.") + n);
    img.set_extra_plane(std::string("invalid.") + n);
  }
  const auto sampling = rv::unwarp::channel_sampling_of(img, "bench");
  for (auto _ : state) {
    auto sphere =
        rv::unwarp::resample_hemisphere(map, img, sampling, {rv::unwarp::MirrorReflectance{}},
                                        "bench", static_cast<unsigned>(state.range(0)));
    benchmark::DoNotOptimize(sphere.plane(0).data());
  }
}
BENCHMARK(BM_ResampleHemisphere)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_BuildMap(benchmark::State& state) {
  rv::unwarp::UnwarpMapOptions o;
  o.height = 1024;
  o.supersample = 2;
  for (auto _ : state) {
    auto map = rv::unwarp::build_unwarp_map(
        intrinsics(), rv::calib::mirror::nominal_orientation(rv::calib::mirror::MirrorRole::up),
        kWidth, kHeight, o, 2);
    benchmark::DoNotOptimize(map.category.data());
  }
}
BENCHMARK(BM_BuildMap)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ReadCachedMap(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "rv-unwarp-bench-cache";
  const auto& map = map_with(2);
  rv::unwarp::write_cached_unwarp_map(dir, map);
  for (auto _ : state) {
    auto m = rv::unwarp::read_cached_unwarp_map(dir, map.key);
    if (!m)
      state.SkipWithError("cache not read back");
    benchmark::DoNotOptimize(m);
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_ReadCachedMap)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
