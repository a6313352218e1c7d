// `rview validate error-estimate` (rv/render/validation.hpp): the render's stated error
// against the scatter of independent seeds. The scatter is measured with the same renderer
// but needs no model of its error: it is what a user would see rendering twice.
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>

#include <spdlog/fmt/fmt.h>

#include "rv/brdf/lambertian.hpp"
#include "rv/brdf/microfacet_ggx.hpp"
#include "rv/brdf/sandford_robertson.hpp"
#include "rv/core/angles.hpp"
#include "rv/geometry/rigid_transform.hpp"
#include "rv/geometry/tank_model.hpp"
#include "rv/render/integrator.hpp"
#include "rv/render/validation.hpp"
#include "rv/sphere/lat_long_grid.hpp"
#include "rv/thermal/planck.hpp"
#include "validation_scenes.hpp"

namespace rv::render {
namespace {
constexpr std::size_t kFieldHeight = 64;

// A sky brightening towards the horizon over a darker ground: enough structure that neither
// the map's sampling nor the control variate is trivially exact.
std::unique_ptr<EnvironmentLight> sky_and_ground(double zenith, double horizon, double ground,
                                                 const char* band, const char* unit) {
  const auto grid = sphere::LatLongGrid::with_height(kFieldHeight);
  image::RadianceImage map(grid.width(), grid.height(), {{.name = band, .unit = unit}});
  auto& plane = map.plane(std::size_t{0});
  for (std::size_t y = 0; y < grid.height(); ++y) {
    const double e = grid.elevation_rad(y);
    const double v = e > 0 ? horizon + (zenith - horizon) * std::sin(e) : ground;
    for (std::size_t x = 0; x < grid.width(); ++x)
      plane[y * grid.width() + x] = static_cast<float>(
          v * (1.0 + 0.2 * std::cos(2.0 * std::numbers::pi * double(x) / double(grid.width()))));
  }
  return std::make_unique<EnvironmentLight>(map, std::vector<std::string>{band});
}

Vec3 sun_direction() {
  const double z = 40 * kRadiansPerDegree, a = 200 * kRadiansPerDegree;
  return {std::sin(z) * std::sin(a), std::sin(z) * std::cos(a), std::cos(z)};
}

struct Scene {
  std::string name;
  std::unique_ptr<detail::OwnedScene> owned;
};

std::vector<Scene> scenes() {
  const auto placement = geometry::RigidTransform::heading_placement({0, 25, 0}, 250);
  const auto tank = [] {
    return geometry::make_tank_model({.subdivisions = geometry::tank_subdivisions_for(2000)});
  };
  const char* unit = "W m-2 sr-1 nm-1";
  std::vector<Scene> out;
  const auto visible = [&](std::string name, std::shared_ptr<const brdf::Brdf> coating,
                           double sun_radiance) {
    auto owned = detail::make_owned_scene(tank(), std::move(coating),
                                          sky_and_ground(0.03, 0.08, 0.02, "R", unit), {"R"},
                                          {unit}, nullptr, placement);
    owned->scene.groups.front().sun =
        SunDisk{sun_direction(), 0.2666 * kRadiansPerDegree, {sun_radiance}};
    owned->scene.ray_offset_m = 1e-5;
    out.push_back({std::move(name), std::move(owned)});
  };
  visible("diffuse", std::make_shared<brdf::LambertianBrdf>(std::vector<double>{0.3}), 2000.0);
  visible("sandford-robertson",
          std::make_shared<brdf::SandfordRobertsonBrdf>(brdf::SandfordRobertsonParameters{
              .rho_d = {0.07}, .epsilon = {0.90}, .b = {0.13}, .e = {0.3}}),
          2000.0);
  visible("ggx alpha 0.005",
          std::make_shared<brdf::MicrofacetGgxBrdf>(
              brdf::GgxParameters{.alpha = {0.005}, .n = {1.5}, .rho_d = {0.05}}),
          2.0e4);
  // LWIR: camouflage paint at 300 K (ε 0.9, a narrower lobe) under a 240 K sky over 290 K ground.
  const thermal::WavelengthBand band{8000, 12000};
  const auto sky = thermal::band_radiance_w_m2_sr(band, 240),
             ground = thermal::band_radiance_w_m2_sr(band, 290);
  auto emission = std::make_unique<ThermalEmission>();
  emission->band = band;
  auto mesh = tank();
  emission->triangle_temperature_k.assign(mesh.triangle_count(), 300.0);
  auto owned = detail::make_owned_scene(
      std::move(mesh),
      std::make_shared<brdf::SandfordRobertsonBrdf>(brdf::SandfordRobertsonParameters{
          .rho_d = {0.03}, .epsilon = {0.90}, .b = {0.13}, .e = {0.1}}),
      sky_and_ground(sky, 1.3 * sky, ground, "LWIR", "W m-2 sr-1"), {"LWIR"}, {"W m-2 sr-1"},
      std::move(emission), placement);
  owned->scene.ray_offset_m = 1e-5;
  out.push_back({"lwir", std::move(owned)});
  return out;
}

ErrorCalibrationRow calibrate(const Scene& scene, std::size_t spp,
                              const ErrorCalibrationOptions& o) {
  const PinholeCamera camera({-6, 0, 3}, {0, 25, 1.2}, {0, 0, 1}, 28, o.width_px, o.height_px);
  RenderSettings settings;
  settings.max_spp = spp;
  settings.threads = o.threads;
  std::vector<std::vector<float>> images;
  ErrorCalibrationRow row{.scene = scene.name, .spp = spp, .seeds = o.seeds};
  double predicted2 = 0, independent2 = 0, seconds = 0;
  std::vector<float> coverage;
  for (std::size_t s = 0; s < o.seeds; ++s) {
    settings.seed = 1000 + s;
    const auto t0 = std::chrono::steady_clock::now();
    const RenderResult r = render(scene.owned->scene, camera, settings);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    images.push_back(r.image.plane(std::size_t{0}));
    if (coverage.empty())
      coverage = r.image.extra_plane("coverage");
    const double e = r.convergence.back().relative_error[0],
                 i = r.convergence.back().independent_relative_error[0];
    predicted2 += e * e;
    independent2 += i * i;
  }
  const double k = static_cast<double>(o.seeds);
  row.predicted = std::sqrt(predicted2 / k);
  row.independent_predicted = std::sqrt(independent2 / k);
  row.seconds = seconds / k;
  for (const float c : coverage)
    row.covered_pixels += static_cast<double>(c);
  // The scatter, and its jackknife over the seeds (Efron & Tibshirani 1993, §11.2).
  const std::size_t pixels = images.front().size();
  const auto scatter = [&](std::size_t left_out) {
    double variance = 0, signal = 0;
    const double n = k - (left_out < o.seeds ? 1.0 : 0.0);
    for (std::size_t p = 0; p < pixels; ++p) {
      double sum = 0, sum2 = 0;
      for (std::size_t s = 0; s < o.seeds; ++s) {
        if (s == left_out)
          continue;
        const double v = images[s][p];
        sum += v;
        sum2 += v * v;
      }
      const double mean = sum / n;
      variance += std::max(0.0, (sum2 - n * mean * mean) / (n - 1.0));
      signal += mean * mean;
    }
    return signal > 0 ? std::sqrt(variance / signal) : 0.0;
  };
  row.measured = scatter(o.seeds);
  double jack_mean = 0;
  std::vector<double> jack(o.seeds);
  for (std::size_t s = 0; s < o.seeds; ++s)
    jack_mean += (jack[s] = scatter(s)) / k;
  double jack_var = 0;
  for (const double j : jack)
    jack_var += (j - jack_mean) * (j - jack_mean);
  row.measured_sigma = std::sqrt((k - 1.0) / k * jack_var);
  row.ratio = row.measured > 0 ? row.predicted / row.measured : 0.0;
  row.passed = row.measured > 0 && std::abs(row.ratio - 1.0) <= o.tolerance;
  return row;
}
}  // namespace

ErrorCalibration validate_error_estimate(const ErrorCalibrationOptions& options) {
  if (options.seeds < 3)
    throw Error({.field = "seeds", .expected = ">= 3", .got = std::to_string(options.seeds)},
                "too few seeds");
  for (const std::size_t spp : options.spp)
    if (spp < 4)
      throw Error({.field = "spp",
                   .expected = ">= 4 (two samples in each half)",
                   .got = std::to_string(spp)},
                  "bad sample count");
  ErrorCalibration v;
  v.tolerance = options.tolerance;
  const std::vector<Scene> all = scenes();
  for (const Scene& scene : all)
    for (const std::size_t spp : options.spp)
      v.rows.push_back(calibrate(scene, spp, options));
  v.passed = std::all_of(v.rows.begin(), v.rows.end(), [](const auto& r) { return r.passed; });
  return v;
}

nlohmann::json ErrorCalibration::to_json() const {
  nlohmann::json rows_json = nlohmann::json::array();
  for (const auto& r : rows)
    rows_json.push_back({{"scene", r.scene},
                         {"spp", r.spp},
                         {"seeds", r.seeds},
                         {"covered_pixels", r.covered_pixels},
                         {"predicted_relative_error", r.predicted},
                         {"independent_samples_prediction", r.independent_predicted},
                         {"measured_relative_error", r.measured},
                         {"measured_sigma", r.measured_sigma},
                         {"ratio", r.ratio},
                         {"seconds_per_render", r.seconds},
                         {"passed", r.passed}});
  return {{"validation", "error-estimate"},
          {"criterion", "|predicted / measured − 1| <= tolerance"},
          {"tolerance", tolerance},
          {"measured", "sqrt(Σ_p s_p² / Σ_p m̄_p²) over independent seeds"},
          {"rows", rows_json},
          {"passed", passed}};
}

std::string ErrorCalibration::to_table() const {
  std::ostringstream out;
  out << "Error estimate against independent seeds (issue 21): predicted / measured within ±"
      << fmt::format("{:.0f} %\n", 100 * tolerance);
  out << fmt::format("{:<20} {:>5} {:>6} {:>10} {:>10} {:>10} {:>8} {:>12} {}\n", "scene", "spp",
                     "seeds", "predicted", "measured", "± (jack.)", "ratio", "s²/n said", "ok");
  for (const auto& r : rows)
    out << fmt::format("{:<20} {:>5} {:>6} {:>10.3e} {:>10.3e} {:>10.1e} {:>8.3f} {:>12.3e} {}\n",
                       r.scene, r.spp, r.seeds, r.predicted, r.measured, r.measured_sigma, r.ratio,
                       r.independent_predicted, r.passed ? "pass" : "FAIL");
  out << (passed ? "error estimate: passed\n" : "error estimate: FAILED\n");
  return out.str();
}

std::string ErrorCalibration::to_csv() const {
  std::ostringstream out;
  out << "scene,spp,seeds,predicted,measured,measured_sigma,ratio,independent_samples_prediction\n";
  for (const auto& r : rows)
    out << fmt::format("{},{},{},{:.6e},{:.6e},{:.3e},{:.6f},{:.6e}\n", r.scene, r.spp, r.seeds,
                       r.predicted, r.measured, r.measured_sigma, r.ratio, r.independent_predicted);
  return out.str();
}

}  // namespace rv::render
