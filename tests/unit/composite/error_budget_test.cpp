// The composite's error budget (issue 21), against answers that do not use its adjoint: each
// systematic term against re-compositing with the parameter moved by its σ (finite
// differences through composite_layers, blur_and_decimate and the metrics), the render-noise
// term against Monte Carlo draws of the render's pixels, and end to end against the scatter
// of independently seeded renders.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include "../../support/scratch_dir.hpp"
#include "../render/test_bundle.hpp"
#include "composite_metrics.hpp"
#include "rv/composite/composite_job.hpp"
#include "rv/composite/compositor.hpp"
#include "rv/composite/error_budget.hpp"
#include "rv/composite/eye_sampling.hpp"
#include "rv/render/scene_file.hpp"
#include "rv/render/scene_loader.hpp"

namespace {
using namespace rv;
using composite::BandUncertainty;
namespace fs = std::filesystem;
double dbl(float x) {
  return static_cast<double>(x);
}

// A synthetic composite: a textured background of 96 × 64 eye pixels, a vehicle window of
// 24 × 12 with soft edges, a shadow under it, a vegetation strip, air in front.
struct Synthetic {
  image::RadianceImage background{96, 64, {{.name = "R"}, {.name = "G"}, {.name = "B"}}};
  image::RadianceImage vehicle{24, 12, {{.name = "R"}, {.name = "G"}, {.name = "B"}}};
  std::size_t x0 = 36, y0 = 26;
  composite::ShadowField shadow;
  std::vector<float> vegetation = std::vector<float>(96 * 64, 0.0f);
  composite::AirToVehicle air{{0.9, 0.85, 0.8}, {0.004, 0.006, 0.009}};
  double blur = 1.2;

  Synthetic() {
    std::mt19937 g(5);
    std::uniform_real_distribution<float> u(0.8f, 1.2f);
    for (std::size_t b = 0; b < 3; ++b)
      for (float& v : background.plane(b))
        v = (0.04f + 0.01f * float(b)) * u(g);
    std::vector<float> coverage(vehicle.pixel_count());
    for (std::size_t y = 0; y < vehicle.height(); ++y)
      for (std::size_t x = 0; x < vehicle.width(); ++x) {
        const double ex = std::min({double(x) + 0.5, double(vehicle.width() - x) - 0.5}) / 2.0;
        const double ey = std::min({double(y) + 0.5, double(vehicle.height() - y) - 0.5}) / 2.0;
        const double a = std::clamp(std::min(ex, ey), 0.0, 1.0);
        coverage[y * vehicle.width() + x] = float(a);
        for (std::size_t b = 0; b < 3; ++b)
          vehicle.plane(b)[y * vehicle.width() + x] =
              float(a * (0.015 + 0.003 * double(b)) * double(u(g)));
      }
    vehicle.set_extra_plane("coverage", coverage);
    std::vector<float> sigma_c(vehicle.pixel_count());
    for (std::size_t p = 0; p < sigma_c.size(); ++p)
      sigma_c[p] = float(0.05 * std::sqrt(dbl(coverage[p]) * (1 - dbl(coverage[p]))));
    vehicle.set_extra_plane("sigma.coverage", sigma_c);
    for (std::size_t b = 0; b < 3; ++b) {
      std::vector<float> s(vehicle.pixel_count()), c(vehicle.pixel_count());
      for (std::size_t p = 0; p < s.size(); ++p) {
        s[p] = 0.05f * vehicle.plane(b)[p] + 1e-4f;
        c[p] = 0.5f * s[p] * sigma_c[p];  // correlation 0.5
      }
      vehicle.set_extra_plane("sigma." + std::string(1, "RGB"[b]), s);
      vehicle.set_extra_plane("covariance." + std::string(1, "RGB"[b]), c);
    }
    shadow.x0 = 30, shadow.y0 = 34, shadow.width = 40, shadow.height = 10;
    shadow.ratio.assign(3, std::vector<float>(shadow.width * shadow.height));
    shadow.sun_visible.assign(shadow.width * shadow.height, 1.0f);
    for (std::size_t y = 0; y < shadow.height; ++y)
      for (std::size_t x = 0; x < shadow.width; ++x) {
        const double d = std::abs(double(x) - 20.0) / 20.0;
        for (std::size_t b = 0; b < 3; ++b)
          shadow.ratio[b][y * shadow.width + x] = float(0.4 + 0.6 * d);
        shadow.sun_visible[y * shadow.width + x] = float(d);
      }
    for (std::size_t y = 20; y < 30; ++y)
      vegetation[y * 96 + 40] = 0.7f;  // a stem in front
  }

  struct Final {
    image::RadianceImage image;
    std::vector<float> coverage;
  };
  Final compose(const composite::AirToVehicle& a, const image::RadianceImage& bg,
                const image::RadianceImage& v, const composite::ShadowField& s) const {
    const auto fine = composite::composite_layers({.background = &bg,
                                                   .vehicle = &v,
                                                   .vehicle_x0 = x0,
                                                   .vehicle_y0 = y0,
                                                   .shadow = &s,
                                                   .empirical_ratio = {},
                                                   .air = a,
                                                   .vegetation = &vegetation});
    image::RadianceImage cov(fine.image.width(), fine.image.height(), {{.name = "coverage"}});
    cov.plane(std::size_t{0}) = fine.image.extra_plane("coverage");
    image::RadianceImage bands(fine.image.width(), fine.image.height(), fine.image.bands());
    for (std::size_t b = 0; b < 3; ++b)
      bands.plane(b) = fine.image.plane(b);
    return {composite::blur_and_decimate(bands, blur),
            composite::blur_and_decimate(cov, blur).plane(std::size_t{0})};
  }
  double contrast(const Final& f, std::size_t band) const {
    return composite::composite_metrics(
               f.image, f.coverage, 60,
               1000)["contrast"][std::string(1, "RGB"[band])]["weber_contrast"]
        .get<double>();
  }
  nlohmann::json budget(const std::vector<BandUncertainty>& u, const Final& f) const {
    return composite::error_budget({.background = &background,
                                    .vehicle = &vehicle,
                                    .vehicle_x0 = x0,
                                    .vehicle_y0 = y0,
                                    .shadow = &shadow,
                                    .empirical_ratio = {},
                                    .vegetation = &vegetation,
                                    .air = air,
                                    .bands = u,
                                    .blur_sigma_px = blur,
                                    .final_image = &f.image,
                                    .final_coverage = &f.coverage,
                                    .luminance = std::nullopt});
  }
};

double term(const nlohmann::json& budget, std::size_t band, const char* name) {
  return budget[std::string(1, "RGB"[band])]["contrast"]["terms"][name].get<double>();
}
}  // namespace

TEST_CASE(
    "error budget: each systematic term is the re-composited contrast's change (finite "
    "differences)") {
  const Synthetic s;
  const auto base = s.compose(s.air, s.background, s.vehicle, s.shadow);
  const std::vector<BandUncertainty> zero(3);
  for (std::size_t b = 0; b < 3; ++b) {
    INFO("band " << std::string(1, "RGB"[b]));
    const double h = 1e-3;  // a small step: the contrast is nearly linear over it
    // τ and P.
    for (const bool tau : {true, false}) {
      auto up = s.air, down = s.air;
      auto& p_up = tau ? up.transmittance : up.path_radiance;
      auto& p_down = tau ? down.transmittance : down.path_radiance;
      const double sigma = (tau ? s.air.transmittance[b] : s.air.path_radiance[b]) * h;
      p_up[b] += sigma, p_down[b] -= sigma;
      const double fd = (s.contrast(s.compose(up, s.background, s.vehicle, s.shadow), b) -
                         s.contrast(s.compose(down, s.background, s.vehicle, s.shadow), b)) /
                        2;
      auto u = zero;
      (tau ? u[b].variance_transmittance : u[b].variance_path_radiance) = sigma * sigma;
      CHECK(term(s.budget(u, base), b, "atmosphere") ==
            doctest::Approx(std::abs(fd)).epsilon(0.01));
    }
    // The lighting scale multiplies the render, the photograph's the background (and P).
    for (const bool lighting : {true, false}) {
      image::RadianceImage v_up = s.vehicle, v_down = s.vehicle, bg_up = s.background,
                           bg_down = s.background;
      auto air_up = s.air, air_down = s.air;
      if (lighting) {
        for (float& x : v_up.plane(b))
          x *= float(1 + h);
        for (float& x : v_down.plane(b))
          x *= float(1 - h);
      } else {
        for (float& x : bg_up.plane(b))
          x *= float(1 + h);
        for (float& x : bg_down.plane(b))
          x *= float(1 - h);
        air_up.path_radiance[b] *= 1 + h, air_down.path_radiance[b] *= 1 - h;
      }
      const double fd = (s.contrast(s.compose(air_up, bg_up, v_up, s.shadow), b) -
                         s.contrast(s.compose(air_down, bg_down, v_down, s.shadow), b)) /
                        2;
      auto u = zero;
      (lighting ? u[b].lighting_relative_sigma : u[b].photograph_relative_sigma) = h;
      CHECK(term(s.budget(u, base), b,
                 lighting ? "lighting_calibration" : "photograph_calibration") ==
            doctest::Approx(std::abs(fd)).epsilon(0.01));
    }
    // The shadow's depth: δr = −(1 − r) ε.
    composite::ShadowField deeper = s.shadow, shallower = s.shadow;
    for (float& r : deeper.ratio[b])
      r = float(dbl(r) - (1 - dbl(r)) * h);
    for (float& r : shallower.ratio[b])
      r = float(dbl(r) + (1 - dbl(r)) * h);
    const double fd = (s.contrast(s.compose(s.air, s.background, s.vehicle, deeper), b) -
                       s.contrast(s.compose(s.air, s.background, s.vehicle, shallower), b)) /
                      2;
    auto u = zero;
    u[b].shadow_relative_sigma = h;
    CHECK(term(s.budget(u, base), b, "shadow") == doctest::Approx(std::abs(fd)).epsilon(0.01));
    // The budget's contrast is the metrics' own.
    CHECK(s.budget(zero, base)[std::string(1, "RGB"[b])]["contrast"]["value"].get<double>() ==
          doctest::Approx(s.contrast(base, b)).epsilon(1e-9));
  }
}

TEST_CASE(
    "error budget: the render-noise term is the scatter of the render's pixels drawn from their "
    "σ") {
  const Synthetic s;
  const auto base = s.compose(s.air, s.background, s.vehicle, s.shadow);
  const nlohmann::json budget = s.budget(std::vector<BandUncertainty>(3), base);
  // Draws of (V, α) per pixel with the planes' σ and covariance, re-composited.
  std::mt19937_64 g(11);
  std::normal_distribution<double> n(0, 1);
  const int draws = 400;
  std::vector<double> sum(3, 0), sum2(3, 0);
  const auto& cov_plane = s.vehicle.extra_plane("coverage");
  for (int d = 0; d < draws; ++d) {
    image::RadianceImage v = s.vehicle;
    std::vector<double> z_alpha(v.pixel_count());
    for (auto& z : z_alpha)
      z = n(g);
    std::vector<float> alpha(v.pixel_count());
    for (std::size_t p = 0; p < alpha.size(); ++p)
      alpha[p] =
          float(dbl(cov_plane[p]) + dbl(s.vehicle.extra_plane("sigma.coverage")[p]) * z_alpha[p]);
    for (std::size_t b = 0; b < 3; ++b) {
      const std::string name(1, "RGB"[b]);
      for (std::size_t p = 0; p < alpha.size(); ++p) {
        const double sv = dbl(s.vehicle.extra_plane("sigma." + name)[p]),
                     sa = dbl(s.vehicle.extra_plane("sigma.coverage")[p]);
        const double rho =
            sv > 0 && sa > 0 ? dbl(s.vehicle.extra_plane("covariance." + name)[p]) / (sv * sa) : 0;
        v.plane(b)[p] = float(dbl(s.vehicle.plane(b)[p]) +
                              sv * (rho * z_alpha[p] + std::sqrt(1 - rho * rho) * n(g)));
      }
    }
    // The compositor clamps α to [0, 1]; draws stay inside for these σ but for the edge ones.
    for (float& a : alpha)
      a = std::clamp(a, 0.0f, 1.0f);
    v.set_extra_plane("coverage", alpha);
    const auto f = s.compose(s.air, s.background, v, s.shadow);
    for (std::size_t b = 0; b < 3; ++b) {
      // The regions are the base composite's (the metrics would move them with α's noise).
      const composite::ContrastRegions regions =
          composite::contrast_regions(base.coverage, f.image.width(), f.image.height());
      double lv = 0, lb = 0;
      for (const auto p : regions.vehicle)
        lv += dbl(f.image.plane(b)[p]);
      for (const auto p : regions.background)
        lb += dbl(f.image.plane(b)[p]);
      lv /= double(regions.vehicle.size()), lb /= double(regions.background.size());
      const double c = (lv - lb) / lb;
      sum[b] += c, sum2[b] += c * c;
    }
  }
  for (std::size_t b = 0; b < 3; ++b) {
    const double mean = sum[b] / draws,
                 sd = std::sqrt((sum2[b] - draws * mean * mean) / (draws - 1));
    INFO("band " << std::string(1, "RGB"[b]) << ": drawn " << sd << ", budget "
                 << term(budget, b, "render_noise"));
    // 400 draws: the drawn σ is within ~4 % (1σ) of the truth.
    CHECK(term(budget, b, "render_noise") == doctest::Approx(sd).epsilon(0.12));
  }
}

TEST_CASE(
    "error budget end to end: the render-noise term is the scatter of independently seeded "
    "renders") {
  // The built-in tank painted all over in Sandford–Robertson camouflage (no control variate:
  // the lighting's noise, not only the edges') at 150 m on a synthetic bundle's at-range
  // frame, seen from 8 m up; 8 spp so that the render's noise is measurable.
  test::TempDir dir("error-budget");
  test::TestBundleOptions bundle;
  bundle.at_range = true;
  bundle.at_range_noise = false;
  test::write_test_bundle(dir.path() / "bundle", bundle);
  std::ofstream(dir.path() / "scene.toml")
      << "bundle = \"bundle\"\n[vehicle]\nbuiltin = \"tank\"\ntriangles = 2000\nheading_deg = 70\n"
         "[vehicle.coatings]\ntrack = \"camo_green\"\nbarrel = \"gunmetal\"\n[vehicle.camouflage]\n"
         "materials = [\"hull\"]\ncoatings = [\"camo_green\", \"camo_brown\", \"camo_black\"]\n"
         "[composite]\ncamera_azimuth_deg = 0\ncamera_depression_deg = 3\ncamera_height_m = 8\n"
         "pixel = [100, 75]\nrange_m = 150\nnoise = false\n[render]\nspp = 8\n";
  const auto job =
      composite::CompositeJob::prepare(render::read_scene_file(dir.path() / "scene.toml"));
  const auto loaded = render::LoadedScene::load(job.render_description(), false);
  render::RenderSettings settings = job.render_description().settings;
#if defined(__SANITIZE_ADDRESS__)
  // Under the sanitizers (10–20× slower): fewer seeds at fewer samples, the same test.
  const int seeds = 16;
  settings.max_spp = 4;
#else
  const int seeds = 24;
#endif
  std::vector<double> sum(3, 0), sum2(3, 0), predicted2(3, 0);
  for (int seed = 0; seed < seeds; ++seed) {
    settings.seed = static_cast<std::uint64_t>(seed);
    const auto result = render::render(loaded->scene(), loaded->camera(), settings);
    const nlohmann::json c =
        job.finish(*loaded, result, dir.path() / ("run" + std::to_string(seed)), 0);
    for (std::size_t b = 0; b < 3; ++b) {
      const std::string name(1, "RGB"[b]);
      const double contrast = c["metrics"]["contrast"][name]["weber_contrast"].get<double>();
      sum[b] += contrast, sum2[b] += contrast * contrast;
      const double p = c["error_budget"][name]["contrast"]["terms"]["render_noise"].get<double>();
      predicted2[b] += p * p;
    }
  }
  for (std::size_t b = 0; b < 3; ++b) {
    const double mean = sum[b] / seeds,
                 sd = std::sqrt((sum2[b] - seeds * mean * mean) / (seeds - 1));
    const double predicted = std::sqrt(predicted2[b] / seeds);
    INFO("band " << std::string(1, "RGB"[b]) << ": seeds' scatter " << sd << ", budget "
                 << predicted);
    // 24 seeds: their sample σ is within ~15 % (1σ) of the truth; ±40 % is about 2.7σ
    // (16 under the sanitizers: ~18 %, 2.2σ).
    CHECK(predicted / sd > 0.6);
    CHECK(predicted / sd < 1.4);
  }
}
