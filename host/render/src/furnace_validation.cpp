#include <cmath>
#include <numbers>
#include <sstream>

#include <spdlog/fmt/fmt.h>

#include "rv/brdf/lambertian.hpp"
#include "rv/core/angles.hpp"
#include "rv/render/integrator.hpp"
#include "rv/render/validation.hpp"
#include "validation_scenes.hpp"

namespace rv::render {
namespace {
// A field radiance exactly representable in float (the map stores floats), so that R·B is the
// exact answer and not R·float(B).
constexpr double kFieldRadiance = 0.8125;
}  // namespace

FurnaceValidation validate_furnace(const FurnaceOptions& options) {
  FurnaceValidation v;
  v.field_radiance = kFieldRadiance;
  RenderSettings reference_settings;
  reference_settings.mode = RenderMode::reference;
  reference_settings.reference_map_height = options.map_height;
  v.passed = true;
  const Vec3 lo{-0.5, -0.5, 0.5}, hi{0.5, 0.5, 1.5};
  for (const double r : {0.1, 0.5, 0.9, 1.0}) {
    auto owned = detail::make_owned_scene(
        detail::box_mesh(lo, hi), std::make_unique<brdf::LambertianBrdf>(std::vector<double>{r}),
        std::make_unique<EnvironmentLight>(
            EnvironmentLight::uniform(options.map_height, {kFieldRadiance})),
        {"L"}, {"W m-2 sr-1 nm-1"});
    const ReferenceQuadrature quadrature(owned->scene, reference_settings);
    const double expected = r * kFieldRadiance;
    for (const double angle : {0.0, 45.0, 80.0, 89.0}) {
      // The north face's centre seen from `angle` off its normal, from above.
      const Vec3 target{0.0, 0.5, 1.0};
      const Vec3 towards_eye{0.0, std::cos(angle * kRadiansPerDegree),
                             std::sin(angle * kRadiansPerDegree)};
      const Vec3 eye = target + towards_eye * 10.0;
      const Vec3 d = -towards_eye;
      FurnaceRow row{.reflectance = r, .view_angle_deg = angle, .expected = expected};
      const auto ref = quadrature.radiance(eye, d);
      // Its own seed per row: the estimator is rotation-invariant in this scene, so one seed
      // would give every view angle the same draw.
      // The plain MIS estimator (no control variate: with it a convex Lambertian body is exact
      // by construction, which would test nothing here).
      const auto mc =
          sampled_radiance(owned->scene, eye, d, options.samples, 7 + v.rows.size(), false);
      if (!ref || !mc)
        throw Error("furnace validation: the view ray missed the cube");
      row.reference = ref->front();
      row.reference_relative_error = std::abs(row.reference - expected) / expected;
      row.sampled = mc->mean.front();
      row.sampled_standard_error = mc->standard_error.front();
      row.sampled_relative_error = std::abs(row.sampled - expected) / expected;
      row.samples = options.samples;
      row.passed = row.reference_relative_error <= v.reference_tolerance &&
                   std::abs(row.sampled - expected) <=
                       v.sampled_sigma_tolerance * row.sampled_standard_error + 1e-15 &&
                   row.sampled_standard_error / expected <= options.sampled_precision_target;
      v.passed = v.passed && row.passed;
      v.rows.push_back(row);
    }
    if (r == 0.5) {
      // A whole reference image from a corner direction: every fully covered pixel is R·B.
      const PinholeCamera camera({4.0, -3.0, 3.5}, {0.0, 0.0, 1.0}, {0, 0, 1}, 25.0,
                                 options.image_size_px, options.image_size_px);
      const RenderResult result = render(owned->scene, camera, reference_settings);
      const auto& coverage = result.image.extra_plane("coverage");
      const auto& plane = result.image.plane(std::size_t{0});
      for (std::size_t p = 0; p < plane.size(); ++p) {
        if (coverage[p] < 1.0f)
          continue;
        ++v.image_pixels_checked;
        v.image_max_relative_error =
            std::max(v.image_max_relative_error,
                     std::abs(static_cast<double>(plane[p]) - expected) / expected);
      }
      // The image is stored in float: allow float rounding on top of the quadrature's 1e-6.
      v.passed = v.passed && v.image_pixels_checked > 0 &&
                 v.image_max_relative_error <= v.reference_tolerance + 1e-7;
    }
  }
  v.sampled_precision_target = options.sampled_precision_target;
  return v;
}

nlohmann::json FurnaceValidation::to_json() const {
  nlohmann::json rows_json = nlohmann::json::array();
  for (const auto& r : rows)
    rows_json.push_back({{"reflectance", r.reflectance},
                         {"view_angle_deg", r.view_angle_deg},
                         {"expected", r.expected},
                         {"reference", r.reference},
                         {"reference_relative_error", r.reference_relative_error},
                         {"sampled", r.sampled},
                         {"sampled_standard_error", r.sampled_standard_error},
                         {"sampled_relative_error", r.sampled_relative_error},
                         {"samples", r.samples},
                         {"passed", r.passed}});
  return {{"validation", "furnace"},
          {"field_radiance", field_radiance},
          {"rows", rows_json},
          {"image",
           {{"pixels_checked", image_pixels_checked},
            {"max_relative_error", image_max_relative_error}}},
          {"criteria",
           {{"reference_relative_error_max", reference_tolerance},
            {"sampled_within_sigma", sampled_sigma_tolerance},
            {"sampled_relative_standard_error_max", sampled_precision_target}}},
          {"passed", passed}};
}

std::string FurnaceValidation::to_table() const {
  std::ostringstream out;
  out << fmt::format(
      "Furnace (seed §2.5): diffuse cube of reflectance R in a uniform field B = {}\n",
      field_radiance);
  out << fmt::format("{:>5} {:>6} {:>10} {:>14} {:>10} {:>14} {:>10} {:>8} {}\n", "R", "view°",
                     "R·B", "reference", "rel.err", "sampled", "σ", "|Δ|/σ", "ok");
  for (const auto& r : rows)
    out << fmt::format(
        "{:>5.2f} {:>6.1f} {:>10.6f} {:>14.10f} {:>10.2e} {:>14.8f} {:>10.2e} {:>8.2f} {}\n",
        r.reflectance, r.view_angle_deg, r.expected, r.reference, r.reference_relative_error,
        r.sampled, r.sampled_standard_error,
        r.sampled_standard_error > 0 ? std::abs(r.sampled - r.expected) / r.sampled_standard_error
                                     : 0.0,
        r.passed ? "pass" : "FAIL");
  out << fmt::format(
      "reference image (R = 0.5): {} fully covered pixels, largest relative error {:.2e}\n",
      image_pixels_checked, image_max_relative_error);
  out << (passed ? "furnace: passed\n" : "furnace: FAILED\n");
  return out.str();
}

}  // namespace rv::render
