#include "rv/composite/sensor_noise.hpp"

#include <cmath>
#include <random>
#include <vector>

#include "rv/core/error.hpp"

namespace rv::composite {

double blur_decimate_noise_gain(double sigma_px) {
  // 1-D taps of the Gaussian (sampled, normalised, ±4σ) convolved with the [½, ½] of the 2:1
  // mean; decimation keeps every second output, which leaves Σh² unchanged. 2-D = (1-D)².
  std::vector<double> g{1.0};
  if (sigma_px > 0) {
    const int radius = std::max(1, static_cast<int>(std::ceil(4 * sigma_px)));
    g.assign(static_cast<std::size_t>(2 * radius + 1), 0.0);
    double sum = 0;
    for (int i = -radius; i <= radius; ++i)
      sum += g[static_cast<std::size_t>(i + radius)] =
          std::exp(-0.5 * i * i / (sigma_px * sigma_px));
    for (double& v : g)
      v /= sum;
  }
  std::vector<double> h(g.size() + 1, 0.0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    h[i] += 0.5 * g[i];
    h[i + 1] += 0.5 * g[i];
  }
  double s2 = 0;
  for (double v : h)
    s2 += v * v;
  return s2;  // (√Σh²)² for the separable 2-D filter
}

nlohmann::json NoiseReport::to_json() const {
  return {{"scale", scale},
          {"pixels_with_added_noise", pixels},
          {"mean_added_sigma",
           {{"R", mean_added_sigma[0]}, {"G", mean_added_sigma[1]}, {"B", mean_added_sigma[2]}}}};
}

NoiseReport add_missing_noise(image::RadianceImage& img, const image::RadianceImage& background,
                              const std::vector<float>& weight,
                              const std::array<BandNoise, 3>& noise, double scale,
                              std::uint64_t seed) {
  if (img.band_count() < 3 || background.width() != img.width() ||
      background.height() != img.height() || weight.size() != img.pixel_count())
    throw Error("sensor noise: the composite, the photograph and the weights differ in size");
  if (!(scale > 0) || !std::isfinite(scale))
    throw Error("sensor noise: bad resampling scale");
  NoiseReport report{.scale = scale};
  std::mt19937_64 random(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::array<double, 3> sum{};
  for (std::size_t p = 0; p < img.pixel_count(); ++p) {
    const double w = weight[p];
    if (w >= 1.0 - 1e-6)
      continue;  // the photograph as it was: its own noise is right
    ++report.pixels;
    for (std::size_t b = 0; b < 3; ++b) {
      const double o = img.plane(b)[p], bgv = background.plane(b)[p];
      const double target = noise[b].sigma(o), kept = w * noise[b].sigma(bgv);
      const double add = scale * std::sqrt(std::max(0.0, target * target - kept * kept));
      sum[b] += add;
      img.plane(b)[p] = static_cast<float>(o + add * normal(random));
    }
  }
  for (std::size_t b = 0; b < 3; ++b)
    report.mean_added_sigma[b] = report.pixels ? sum[b] / double(report.pixels) : 0.0;
  return report;
}

}  // namespace rv::composite
