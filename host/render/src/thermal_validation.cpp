#include <cmath>
#include <numbers>
#include <sstream>

#include <spdlog/fmt/fmt.h>

#include "rv/brdf/lambertian.hpp"
#include "rv/brdf/microfacet_ggx.hpp"
#include "rv/brdf/quadrature.hpp"
#include "rv/core/angles.hpp"
#include "rv/render/integrator.hpp"
#include "rv/render/sampling.hpp"
#include "rv/render/validation.hpp"
#include "rv/thermal/planck.hpp"
#include "validation_scenes.hpp"

namespace rv::render {
namespace {
constexpr std::size_t kFieldHeight = 32;  // the horizon is a row boundary
constexpr double kCameraElevationDeg = 10.0;

struct Facet {
  std::string name;
  double normal_elevation_deg;
};

std::unique_ptr<EnvironmentLight> two_temperature_field(const thermal::WavelengthBand& band,
                                                        double sky_k, double ground_k) {
  const auto grid = sphere::LatLongGrid::with_height(kFieldHeight);
  image::RadianceImage map(grid.width(), grid.height(), {{.name = "LWIR", .unit = "W m-2 sr-1"}});
  const auto sky = static_cast<float>(thermal::band_radiance_w_m2_sr(band, sky_k));
  const auto ground = static_cast<float>(thermal::band_radiance_w_m2_sr(band, ground_k));
  auto& plane = map.plane(std::size_t{0});
  for (std::size_t p = 0; p < grid.pixel_count(); ++p)
    plane[p] = p / grid.width() < grid.height() / 2 ? sky : ground;
  return std::make_unique<EnvironmentLight>(map, std::vector<std::string>{"LWIR"});
}

// The field's radiance as stored (float), so that predictions and renders see the same field.
double stored(const thermal::WavelengthBand& band, double t_k) {
  return static_cast<double>(static_cast<float>(thermal::band_radiance_w_m2_sr(band, t_k)));
}

// ∫ f_r(wi, wo) cos θi dωi over the directions (world frame) above (`sky`) or below the
// horizon, for wo the view direction in the facet's local frame: an independent quadrature
// in polar coordinates around the mirror direction (Gauss–Legendre in the polar angle on
// intervals doubling from α/8, so a narrow lobe and its long tail are both resolved;
// 720 azimuths), not the integrator's sampling.
double reflectance_towards(const brdf::Brdf& coating, const Frame& frame, const Vec3& wo_local,
                           double lobe_alpha, bool sky) {
  const Vec3 mirror{-wo_local.x, -wo_local.y, wo_local.z};
  const Frame around = Frame::around(mirror);
  const auto rule = brdf::gauss_legendre_rule(16);
  std::vector<double> f(coating.band_count());
  constexpr int kAzimuths = 720;
  double total = 0;
  double lo = 0, hi = lobe_alpha / 8;
  while (lo < std::numbers::pi) {
    hi = std::min(hi, std::numbers::pi);
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      const double beta = 0.5 * (lo + hi) + 0.5 * (hi - lo) * rule.nodes[i];
      const double w_beta = 0.5 * (hi - lo) * rule.weights[i] * std::sin(beta);
      for (int j = 0; j < kAzimuths; ++j) {
        const double gamma = 2 * std::numbers::pi * (j + 0.5) / kAzimuths;
        const Vec3 wi = around.to_world(
            {std::sin(beta) * std::cos(gamma), std::sin(beta) * std::sin(gamma), std::cos(beta)});
        if (!(wi.z > 0))
          continue;
        const Vec3 world = frame.to_world(wi);
        if ((world.z > 0) != sky)
          continue;
        coating.evaluate(wi, wo_local, f);
        total += f[0] * wi.z * w_beta * (2 * std::numbers::pi / kAzimuths);
      }
    }
    lo = hi;
    hi *= 2;
  }
  return total;
}

double kelvin_per_radiance(const thermal::WavelengthBand& band, double t_k) {
  const double h = 1e-3 * t_k;
  return 2.0 * h /
         (thermal::band_radiance_w_m2_sr(band, t_k + h) -
          thermal::band_radiance_w_m2_sr(band, t_k - h));
}
}  // namespace

ThermalValidation validate_thermal(const ThermalOptions& options) {
  ThermalValidation v;
  const thermal::WavelengthBand band{v.lower_um * 1000.0, v.upper_um * 1000.0};
  const std::vector<Facet> facets{{"glacis 45°", 45.0}, {"side wall", 0.0}};
  struct Case {
    std::string facet;
    double normal_elevation_deg, physical_k, sky_k, ground_k;
  };
  std::vector<Case> cases;
  cases.push_back({"isothermal", 45.0, 300.0, 300.0, 300.0});
  for (const auto& f : facets)
    for (const double t : {280.0, 300.0, 320.0})
      cases.push_back({f.name, f.normal_elevation_deg, t, 230.0, 290.0});

  RenderSettings reference_settings;
  reference_settings.mode = RenderMode::reference;
  reference_settings.reference_map_height = kFieldHeight;
  v.passed = true;
  // The specular coating: built once (its albedo table takes a while), shared by every case.
  constexpr double kAlpha = 0.02;
  const auto specular = std::make_shared<const brdf::MicrofacetGgxBrdf>(
      brdf::GgxParameters{.alpha = {kAlpha}, .n = {1.5}});
  double glacis_diffuse = 0, glacis_specular = 0, wall_diffuse = 0, wall_specular = 0;
  for (const Case& c : cases) {
    const Vec3 normal{0.0, std::cos(c.normal_elevation_deg * kRadiansPerDegree),
                      std::sin(c.normal_elevation_deg * kRadiansPerDegree)};
    const Vec3 towards_eye{0.0, std::cos(kCameraElevationDeg * kRadiansPerDegree),
                           std::sin(kCameraElevationDeg * kRadiansPerDegree)};
    const double cos_view = dot(towards_eye, normal);
    // The specular coating first; the diffuse one gets the same emissivity at this view
    // angle, so that the two differ only in where they look for the reflected field.
    const double specular_dhr = specular->directional_hemispherical_reflectance(cos_view, 0);
    for (const std::string coating_name : {"diffuse", "specular"}) {
      std::shared_ptr<const brdf::Brdf> coating = specular;
      if (coating_name == "diffuse")
        coating = std::make_shared<brdf::LambertianBrdf>(std::vector<double>{specular_dhr});
      auto emission = std::make_unique<ThermalEmission>();
      emission->band = band;
      emission->triangle_temperature_k = {c.physical_k, c.physical_k};
      auto owned = detail::make_owned_scene(detail::facet_mesh({0, 0, 1}, normal, 1.0), coating,
                                            two_temperature_field(band, c.sky_k, c.ground_k),
                                            {"LWIR"}, {"W m-2 sr-1"}, std::move(emission));
      const Vec3 eye = Vec3{0, 0, 1} + towards_eye * 20.0;
      ThermalRow row{.coating = coating_name,
                     .facet = c.facet,
                     .physical_k = c.physical_k,
                     .sky_k = c.sky_k,
                     .ground_k = c.ground_k,
                     .view_angle_deg = std::acos(cos_view) / kRadiansPerDegree};
      const brdf::Brdf& brdf = *owned->coating;
      row.emissivity = brdf.directional_emissivity(cos_view, 0);
      // The reflected field, independently of the integrator: ρ_sky B(T_sky) + ρ_ground
      // B(T_ground).
      double reflected = 0;
      if (coating_name == "diffuse") {
        row.sky_share = (1.0 + std::sin(c.normal_elevation_deg * kRadiansPerDegree)) / 2.0;
        const double f_sky = (1.0 + std::sin(c.normal_elevation_deg * kRadiansPerDegree)) /
                             2.0;  // view factor to the sky
        reflected = specular_dhr *
                    (f_sky * stored(band, c.sky_k) + (1.0 - f_sky) * stored(band, c.ground_k));
      } else {
        // GGX has long tails: part of a narrow lobe still reaches across the horizon.
        const Frame frame = Frame::around(normal);
        const Vec3 wo = frame.to_local(towards_eye);
        row.sky_share = reflectance_towards(brdf, frame, wo, kAlpha, true) / (1.0 - row.emissivity);
        reflected = (1.0 - row.emissivity) * (row.sky_share * stored(band, c.sky_k) +
                                              (1.0 - row.sky_share) * stored(band, c.ground_k));
      }
      const double predicted_l =
          row.emissivity * thermal::band_radiance_w_m2_sr(band, c.physical_k) + reflected;
      row.predicted_k = thermal::brightness_temperature_k(band, predicted_l);
      if (coating_name == "diffuse") {
        const ReferenceQuadrature quadrature(owned->scene, reference_settings);
        const auto l = quadrature.radiance(eye, -towards_eye);
        if (!l)
          throw Error("thermal validation: the view ray missed the facet");
        row.rendered_k = thermal::brightness_temperature_k(band, l->front());
        row.method = "reference";
        // Float storage of the field and of the emission's inputs: ~1e-7 relative.
        row.tolerance_k = 1e-3;
      } else {
        const auto l = sampled_radiance(owned->scene, eye, -towards_eye, options.samples, 11);
        if (!l)
          throw Error("thermal validation: the view ray missed the facet");
        row.rendered_k = thermal::brightness_temperature_k(band, l->mean.front());
        row.rendered_sigma_k =
            l->standard_error.front() * kelvin_per_radiance(band, row.rendered_k);
        row.method = "sampled";
        // Four standard errors, and 1 mK for the prediction's quadrature of the sky share.
        row.tolerance_k = 4.0 * row.rendered_sigma_k + 1e-3;
      }
      row.error_k = row.rendered_k - row.predicted_k;
      row.passed = std::isfinite(row.rendered_k) && std::abs(row.error_k) <= row.tolerance_k;
      v.passed = v.passed && row.passed;
      if (c.physical_k == 300.0 && c.facet == "glacis 45°")
        (coating_name == "diffuse" ? glacis_diffuse : glacis_specular) = row.rendered_k;
      if (c.physical_k == 300.0 && c.facet == "side wall")
        (coating_name == "diffuse" ? wall_diffuse : wall_specular) = row.rendered_k;
      v.rows.push_back(row);
    }
  }
  v.signs_as_expected =
      glacis_specular < glacis_diffuse && wall_specular > wall_diffuse && glacis_diffuse < 300.0;
  v.passed = v.passed && v.signs_as_expected;
  return v;
}

nlohmann::json ThermalValidation::to_json() const {
  nlohmann::json rows_json = nlohmann::json::array();
  for (const auto& r : rows)
    rows_json.push_back({{"coating", r.coating},
                         {"facet", r.facet},
                         {"physical_k", r.physical_k},
                         {"sky_k", r.sky_k},
                         {"ground_k", r.ground_k},
                         {"view_angle_deg", r.view_angle_deg},
                         {"emissivity", r.emissivity},
                         {"sky_share", r.sky_share},
                         {"predicted_k", r.predicted_k},
                         {"rendered_k", r.rendered_k},
                         {"rendered_sigma_k", r.rendered_sigma_k},
                         {"method", r.method},
                         {"error_k", r.error_k},
                         {"tolerance_k", r.tolerance_k},
                         {"apparent_minus_physical_k", r.rendered_k - r.physical_k},
                         {"passed", r.passed}});
  return {{"validation", "thermal"},
          {"band_um", {lower_um, upper_um}},
          {"rows", rows_json},
          {"signs_as_expected", signs_as_expected},
          {"passed", passed}};
}

std::string ThermalValidation::to_table() const {
  std::ostringstream out;
  out << fmt::format(
      "Thermal (seed Table 1 analogue), band {}–{} µm, camera {}° above the facet's horizon\n",
      lower_um, upper_um, kCameraElevationDeg);
  out << fmt::format("{:<9} {:<11} {:>6} {:>6} {:>6} {:>7} {:>9} {:>10} {:>10} {:>8} {:>9} {}\n",
                     "coating", "facet", "T K", "sky K", "gnd K", "ε(θ)", "method", "predicted",
                     "rendered", "Ta−T", "|err| K", "ok");
  for (const auto& r : rows)
    out << fmt::format(
        "{:<9} {:<11} {:>6.1f} {:>6.1f} {:>6.1f} {:>7.4f} {:>9} {:>10.4f} {:>10.4f} {:>+8.3f} "
        "{:>9.2e} {}\n",
        r.coating, r.facet, r.physical_k, r.sky_k, r.ground_k, r.emissivity, r.method,
        r.predicted_k, r.rendered_k, r.rendered_k - r.physical_k, std::abs(r.error_k),
        r.passed ? "pass" : "FAIL");
  out << fmt::format(
      "signs: specular colder than diffuse on the glacis (mirrors the sky), warmer on the side "
      "wall "
      "(mirrors the ground): {}\n",
      signs_as_expected ? "yes" : "NO");
  out << (passed ? "thermal: passed\n" : "thermal: FAILED\n");
  return out.str();
}

}  // namespace rv::render
