#include "rv/render/render_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <unistd.h>

#include "rv/calib/colour_model.hpp"
#include "rv/color/color_spaces.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/build_info.hpp"
#include "rv/core/error.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/image/preview_io.hpp"
#include "rv/render/exact_irradiance.hpp"
#include "rv/report/convergence_report.hpp"
#include "rv/report/line_plot.hpp"

namespace rv::render {
namespace fs = std::filesystem;

// Linear sRGB through the colour calibration: XYZ = M · (R, G, B) / input_scale, with Y = 1
// for a white patch under the chart's light (docs/formats/colour-calibration.md), then the
// sRGB matrix (IEC 61966-2-1); no chromatic adaptation (the chart's white stays its white).
image::RadianceImage calibrated_srgb(const image::RadianceImage& render,
                                     const calib::ColourModel& model) {
  image::RadianceImage out(render.width(), render.height(),
                           {{.name = "R"}, {.name = "G"}, {.name = "B"}});
  const auto& r = render.plane("R");
  const auto& g = render.plane("G");
  const auto& b = render.plane("B");
  for (std::size_t p = 0; p < render.pixel_count(); ++p) {
    const color::XYZ xyz = model.apply({double(r[p]), double(g[p]), double(b[p])});
    const color::LinearRGB rgb = color::xyz_to_linear_srgb(xyz);
    out.plane(std::size_t{0})[p] = static_cast<float>(std::max(0.0, rgb.r));
    out.plane(std::size_t{1})[p] = static_cast<float>(std::max(0.0, rgb.g));
    out.plane(std::size_t{2})[p] = static_cast<float>(std::max(0.0, rgb.b));
  }
  return out;
}

namespace {

// The camera's horizontal field of view: the scene's, or for a window of intrinsics (a
// composite's render) the angle its columns span, atan(cx / fx) + atan((w − cx) / fx).
double horizontal_fov_deg(const CameraSpec& camera) {
  if (!camera.intrinsics)
    return camera.fov_deg;
  const auto& k = *camera.intrinsics;
  const double w = static_cast<double>(camera.width_px);
  return (std::atan(k.cx_px / k.fx_px) + std::atan((w - k.cx_px) / k.fx_px)) * 180.0 /
         std::numbers::pi;
}

// The radiance of a white Lambertian facet facing up under the visible group's light, per
// visible band: E_h / π with E_h the map's exact horizontal irradiance plus the sun disk's
// E cos θ (issue 21: the uncalibrated picture's fixed scale). Empty without a visible field.
std::vector<double> white_facet_radiance(const LoadedScene& scene) {
  const EnvironmentLight* field = scene.visible_field();
  if (field == nullptr)
    return {};
  std::vector<double> e(field->band_count(), 0.0);
  ExactIrradiance(*field).irradiance({0, 0, 1}, e);
  for (const BandGroup& g : scene.scene().groups)
    if (g.environment == field && g.sun && g.sun->direction_enu.z > 0)
      for (std::size_t k = 0; k < e.size() && k < g.sun->radiance.size(); ++k)
        e[k] += g.sun->radiance[k] * g.sun->solid_angle_sr() * g.sun->direction_enu.z;
  for (double& v : e)
    v /= std::numbers::pi;
  return e;
}

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json band_statistics(const RenderResult& result) {
  nlohmann::json bands = nlohmann::json::object();
  const auto& coverage = result.image.extra_plane("coverage");
  double covered = 0;
  for (const float c : coverage)
    covered += static_cast<double>(c);
  for (std::size_t b = 0; b < result.image.band_count(); ++b) {
    double sum = 0;
    for (const float v : result.image.plane(b))
      sum += static_cast<double>(v);
    bands[result.image.bands()[b].name] = {
        {"unit", result.image.bands()[b].unit},
        {"mean_radiance_on_vehicle", covered > 0 ? sum / covered : 0.0},
        {"relative_rms_error", result.convergence.empty()
                                   ? nlohmann::json(0.0)
                                   : finite_or_null(result.convergence.back().relative_error[b])},
        {"independent_samples_relative_rms_error",
         result.convergence.empty()
             ? nlohmann::json(0.0)
             : finite_or_null(result.convergence.back().independent_relative_error[b])}};
    if (b < result.stratification_gain.size())
      bands[result.image.bands()[b].name]["stratification_gain"] = result.stratification_gain[b];
  }
  return {{"covered_pixels", covered}, {"bands", bands}};
}
}  // namespace

void check_output_dir(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !(fs::is_directory(dir) && fs::is_empty(dir)))
    throw Error({.file = dir.string(), .expected = "a new or empty directory"},
                "the output directory holds files (a previous render is never overwritten)");
}

OutputFiles write_render_outputs_staged(const fs::path& given, const LoadedScene& scene,
                                        const RenderResult& result, const ExtraOutputs& extra) {
  // "out/" and "out" are one folder: the staging folder goes beside it, never inside it.
  fs::path dir = given.lexically_normal();
  if (!dir.has_filename() && dir.has_parent_path())
    dir = dir.parent_path();
  check_output_dir(dir);
  const fs::path stage = dir.string() + ".partial-" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(stage, ec);
  fs::create_directories(stage, ec);
  if (ec)
    throw Error({.file = stage.string()}, "cannot create the staging folder: " + ec.message());
  try {
    OutputFiles files = write_render_outputs(stage, scene, result);
    if (extra) {
      extra(stage, files.summary);
      write_file_atomically(stage / "render.json", files.summary.dump(2) + "\n");
    }
    if (fs::exists(dir))
      fs::remove(dir);  // empty (checked above)
    fs::rename(stage, dir);
    files.dir = dir;
    return files;
  } catch (...) {
    fs::remove_all(stage, ec);
    throw;
  }
}

void prepare_output_dir(const fs::path& dir) {
  check_output_dir(dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw Error({.file = dir.string()}, "cannot create the output directory: " + ec.message());
}

image::RadianceImage apparent_temperature_image(const RenderResult& result, const std::string& band,
                                                const thermal::WavelengthBand& wavelengths) {
  const auto& radiance = result.image.plane(band);
  const auto& coverage = result.image.extra_plane("coverage");
  image::RadianceImage out(result.image.width(), result.image.height(),
                           {{.name = "temperature", .unit = "K"}});
  auto& t = out.plane(std::size_t{0});
  for (std::size_t p = 0; p < out.pixel_count(); ++p) {
    if (!(coverage[p] > 0.0f)) {
      out.invalid_mask()[p] = 1;
      continue;
    }
    const double l = static_cast<double>(radiance[p]) / static_cast<double>(coverage[p]);
    t[p] = l > 0 ? static_cast<float>(thermal::brightness_temperature_k(wavelengths, l)) : 0.0f;
    if (!(l > 0))
      out.invalid_mask()[p] = 1;
  }
  return out;
}

OutputFiles write_render_outputs(const fs::path& dir, const LoadedScene& scene,
                                 const RenderResult& result) {
  OutputFiles files;
  files.dir = dir;
  nlohmann::json& j = files.summary;
  const SceneDescription& d = scene.description();
  j["schema"] = "rv.render";
  j["version"] = 1;
  j["software"] = std::string(build_info::version);
  j["scene_file"] = d.file.string();
  j["bundle"] = d.bundle.string();
  j["plan"] = scene.plan().to_json();
  j["facts"] = scene.facts();
  j["camera"] = {
      {"position_m", {d.camera.position_m.x, d.camera.position_m.y, d.camera.position_m.z}},
      {"look_at_m", {d.camera.look_at_m.x, d.camera.look_at_m.y, d.camera.look_at_m.z}},
      {"fov_deg", horizontal_fov_deg(d.camera)},
      {"width_px", d.camera.width_px},
      {"height_px", d.camera.height_px}};
  if (d.camera.intrinsics)
    j["camera"]["intrinsics_px"] = {{"fx", d.camera.intrinsics->fx_px},
                                    {"fy", d.camera.intrinsics->fy_px},
                                    {"cx", d.camera.intrinsics->cx_px},
                                    {"cy", d.camera.intrinsics->cy_px}};
  j["run"] = {
      {"mode", d.settings.mode == RenderMode::reference ? "reference" : "sampled"},
      {"spp", result.spp},
      {"stop_reason", result.stop_reason},
      {"elapsed_s", result.elapsed_s},
      {"setup_s", result.setup_s},
      {"sampling_s", result.sampling_s},
      {"rays_traced", result.rays_traced},
      // Over the sample passes only: the setup traces no ray.
      {"rays_per_s", result.sampling_s > 0 ? double(result.rays_traced) / result.sampling_s : 0.0},
      {"negative_means_clamped", result.negative_means_clamped}};
  if (d.settings.mode == RenderMode::sampled)
    j["run"]["error_estimate"] =
        "two independently stratified halves per pixel: Σ (m_A − m_B)² / 4 over Σ μ²";
  if (result.control_variate) {
    const ControlVariateReport& cv = *result.control_variate;
    j["run"]["control_variate"] = {{"triangles", cv.triangles},
                                   {"distinct_normals_seen", cv.distinct_normals},
                                   {"table_entries", cv.table_entries},
                                   {"covered_weight", cv.covered_weight},
                                   {"below_pixel_threshold", cv.below_pixel_threshold},
                                   {"setup_s", cv.setup_s}};
  } else {
    j["run"]["control_variate"] = nullptr;
  }
  j["image"] = band_statistics(result);
  nlohmann::json written = nlohmann::json::object();

  image::RadianceImage exr = result.image;
  exr.metadata()["render"] = {{"scene_file", d.file.string()}, {"spp", result.spp}};
  image::write_exr(dir / "render.exr", exr);
  written["radiance"] = "render.exr";

  const auto& names = scene.plan().bands;
  const bool rgb = std::find(names.begin(), names.end(), "R") != names.end() &&
                   std::find(names.begin(), names.end(), "G") != names.end() &&
                   std::find(names.begin(), names.end(), "B") != names.end();
  if (rgb) {
    if (!d.colour_calibration.empty()) {
      const calib::ColourModel model = calib::read_colour_model(d.colour_calibration);
      image::write_preview(
          dir / "render.png", calibrated_srgb(result.image, model),
          {.bands = {"R", "G", "B"}, .exposure = 1.0, .encoding = image::PreviewEncoding::srgb});
      written["srgb"] = {{"file", "render.png"},
                         {"colour_calibration", d.colour_calibration.string()}};
    } else {
      // A fixed, stated scale rather than an automatic exposure (which made paints of
      // 3–11 % reflectance look near-white): each band divided by a white Lambertian facet's
      // radiance under the same light, so 1 (display white) is a perfect white facing up.
      const std::vector<double> white = white_facet_radiance(scene);
      image::RadianceImage scaled(result.image.width(), result.image.height(),
                                  {{.name = "R"}, {.name = "G"}, {.name = "B"}});
      nlohmann::json white_json = nlohmann::json::object();
      for (std::size_t b = 0; b < 3; ++b) {
        const std::string name(1, "RGB"[b]);
        const auto it = std::find(names.begin(), names.end(), name);
        const auto k = static_cast<std::size_t>(it - names.begin());
        const double w = k < white.size() && white[k] > 0 ? white[k] : 1.0;
        white_json[name] = w;
        const auto& in = result.image.plane(name);
        auto& plane = scaled.plane(b);
        for (std::size_t p = 0; p < plane.size(); ++p)
          plane[p] = static_cast<float>(static_cast<double>(in[p]) / w);
      }
      image::write_preview(
          dir / "render.png", scaled,
          {.bands = {"R", "G", "B"}, .exposure = 1.0, .encoding = image::PreviewEncoding::srgb});
      written["srgb"] = {
          {"file", "render.png"},
          {"colour_calibration", nullptr},
          {"scale",
           "1 (display white) = a white Lambertian facet facing up under the bundle's light"},
          {"white_facet_radiance", white_json}};
    }
  }
  if (d.lwir) {
    const thermal::WavelengthBand band{d.lwir->lower_um * 1000.0, d.lwir->upper_um * 1000.0};
    image::RadianceImage temperature = apparent_temperature_image(result, "LWIR", band);
    image::write_exr(dir / "apparent-temperature.exr", temperature);
    // Grey picture: the vehicle's temperatures from the 5th to the 99.5th percentile stretched
    // over black to white (the cold rim of grazing facets mirroring the sky and edge pixels
    // with a few samples do not set the scale).
    std::vector<float> values;
    for (std::size_t p = 0; p < temperature.pixel_count(); ++p)
      if (!temperature.is_invalid(p))
        values.push_back(temperature.plane(std::size_t{0})[p]);
    float lo = 0, hi = 0;
    if (!values.empty()) {
      std::sort(values.begin(), values.end());
      lo = values[values.size() / 20];
      hi = values[values.size() - 1 - values.size() / 200];
    }
    image::RadianceImage grey(temperature.width(), temperature.height(),
                              {{.name = "T", .unit = "1"}});
    const float span = hi > lo ? hi - lo : 1.0f;
    for (std::size_t p = 0; p < grey.pixel_count(); ++p)
      grey.plane(std::size_t{0})[p] =
          temperature.is_invalid(p)
              ? 0.0f
              : std::clamp((temperature.plane(std::size_t{0})[p] - lo) / span, 0.0f, 1.0f);
    image::write_preview(
        dir / "apparent-temperature.png", grey,
        {.bands = {"T"}, .exposure = 1.0, .encoding = image::PreviewEncoding::linear});
    written["apparent_temperature"] = {
        {"exr", "apparent-temperature.exr"},
        {"png", "apparent-temperature.png"},
        {"png_range_k", {lo, hi}},
        {"png_range", "5th to 99.5th percentile of the vehicle's pixels"}};
    double sum = 0, weight = 0;
    const auto& coverage = result.image.extra_plane("coverage");
    for (std::size_t p = 0; p < temperature.pixel_count(); ++p)
      if (!temperature.is_invalid(p) && coverage[p] >= 1.0f) {
        sum += static_cast<double>(temperature.plane(std::size_t{0})[p]);
        weight += 1;
      }
    j["image"]["lwir_mean_apparent_temperature_k"] = weight > 0 ? sum / weight : 0.0;
  }

  // Error against time: the report's error is the largest band's; every band is a curve.
  const bool sampled = d.settings.mode == RenderMode::sampled;
  if (sampled) {
    report::ConvergenceReport report{
        .tool = "rview render",
        .error_measure = "relative RMS error of the image (largest band)",
        .parameter_name = "samples per pixel"};
    std::vector<report::Series> curves(names.size());
    nlohmann::json per_band = nlohmann::json::object();
    for (std::size_t b = 0; b < names.size(); ++b)
      curves[b].name = names[b];
    for (const auto& c : result.convergence) {
      // A pass with one sample per pixel has no error estimate (two halves are needed).
      if (!std::all_of(c.relative_error.begin(), c.relative_error.end(),
                       [](double e) { return std::isfinite(e); }))
        continue;
      const double worst = *std::max_element(c.relative_error.begin(), c.relative_error.end());
      report.points.push_back({"spp=" + std::to_string(c.spp), double(c.spp), worst, c.elapsed_s});
      for (std::size_t b = 0; b < names.size(); ++b) {
        curves[b].x.push_back(c.elapsed_s);
        curves[b].y.push_back(c.relative_error[b]);
        per_band[names[b]].push_back(c.relative_error[b]);
      }
    }
    report.extra = {{"relative_error_per_band", per_band}, {"stop_reason", result.stop_reason}};
    const bool drawable =
        std::any_of(report.points.begin(), report.points.end(),
                    [](const auto& p) { return p.error > 0 && p.run_time_s > 0; });
    if (drawable) {
      report::write_convergence_report(report, dir / "convergence");
      report::write_line_plot_png(dir / "convergence-bands.png",
                                  {.title = "rview render: estimated error against time",
                                   .x_label = "elapsed s",
                                   .y_label = "relative RMS error",
                                   .log_x = true,
                                   .log_y = true},
                                  curves);
      written["convergence"] = {"convergence.json", "convergence.csv", "convergence.png",
                                "convergence-bands.png"};
    } else {
      written["convergence"] = nullptr;
      j["convergence_note"] = "no point with a non-zero error and run time: nothing to plot";
    }
  } else {
    written["convergence"] = nullptr;
    j["convergence_note"] =
        "reference mode: a deterministic quadrature has no sampling error to report";
  }
  j["files"] = written;
  write_file_atomically(dir / "render.json", j.dump(2) + "\n");
  return files;
}

}  // namespace rv::render
