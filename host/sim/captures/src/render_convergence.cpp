#include "rv/sim/render_convergence.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rv/core/error.hpp"
#include "rv/report/convergence_report.hpp"
#include "rv/sim/scene_render.hpp"
#include "rv/sim/world.hpp"

namespace rv::sim {
namespace {

// RMS pixel error relative to the mean pixel value, over the pixels that see the world in
// the reference (above 1 % of its median there), leaving out any pixel that holds the sun
// disk in either image (above 100 × the median): the disk is sub-pixel, so whether a ray hits
// it is a coin toss that would swamp the sky's error.
double rms_relative_error(const std::vector<float>& test, const std::vector<float>& reference) {
  std::vector<float> positive;
  for (const float r : reference) {
    if (r > 0.0f)
      positive.push_back(r);
  }
  if (positive.empty())
    throw Error("render convergence: the reference image is black");
  std::nth_element(positive.begin(), positive.begin() + static_cast<long>(positive.size() / 2),
                   positive.end());
  const double median = positive[positive.size() / 2];
  double sum_squared = 0.0;
  double sum_reference = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    const double r = reference[i];
    const double t = test[i];
    if (r < 0.01 * median || r > 100.0 * median || t > 100.0 * median)
      continue;
    sum_squared += (t - r) * (t - r);
    sum_reference += r;
    ++count;
  }
  if (count == 0)
    throw Error("render convergence: no pixel to compare");
  const double n = static_cast<double>(count);
  return std::sqrt(sum_squared / n) / (sum_reference / n);
}

}  // namespace

nlohmann::json render_convergence(const VirtualRig& base_rig, const SimulationSettings& settings,
                                  const RenderConvergenceSettings& convergence,
                                  const std::filesystem::path& stem) {
  if (convergence.samples_per_axis.empty()) {
    throw Error({.field = "samples", .expected = "at least one sampling rate"},
                "nothing to measure");
  }
  if (stem.has_parent_path())
    std::filesystem::create_directories(stem.parent_path());
  const VirtualRig rig = scaled_rig(base_rig, settings.scale);
  const World world(world_for_instant(rig, settings.time, settings));
  RenderOptions options{.samples_per_axis = convergence.reference_samples_per_axis,
                        .seed = settings.seed + 1000,  // independent of the tested renders
                        .threads = settings.threads,
                        .incidence_table_size = 19};
  const ElectronRateImage reference =
      render_mirror_view(rig.up_view, world, rig.up.sensor, options);

  report::ConvergenceReport result{
      .tool = "rview simulate convergence",
      .error_measure = "RMS pixel error / mean pixel, sky mirror, vs " +
                       std::to_string(convergence.reference_samples_per_axis) + "² rays/pixel",
      .parameter_name = "rays per pixel",
      .points = {},
      .extra = {{"width_px", reference.width},
                {"height_px", reference.height},
                {"reference_rays_per_pixel",
                 convergence.reference_samples_per_axis * convergence.reference_samples_per_axis},
                {"reference_render_s", reference.stats.seconds},
                {"threads", settings.threads}}};
  for (const std::size_t n : convergence.samples_per_axis) {
    options.samples_per_axis = n;
    options.seed = settings.seed;
    const ElectronRateImage image = render_mirror_view(rig.up_view, world, rig.up.sensor, options);
    result.points.push_back(
        {std::to_string(n) + "x" + std::to_string(n), static_cast<double>(n * n),
         rms_relative_error(image.rate_e_per_s, reference.rate_e_per_s), image.stats.seconds});
  }
  const auto files = report::write_convergence_report(result, stem);
  nlohmann::json json = report::to_json(result);
  json["files"] = {
      {"json", files.json.string()}, {"csv", files.csv.string()}, {"png", files.png.string()}};
  return json;
}

}  // namespace rv::sim
