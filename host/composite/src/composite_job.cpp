#include "rv/composite/composite_job.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "composite_metrics.hpp"
#include "composite_stages.hpp"
#include "rv/bundle/bundle_reader.hpp"
#include "rv/composite/at_range_view.hpp"
#include "rv/composite/atmosphere_fit.hpp"
#include "rv/composite/compositor.hpp"
#include "rv/composite/error_budget.hpp"
#include "rv/composite/eye_sampling.hpp"
#include "rv/composite/placement.hpp"
#include "rv/composite/sensor_noise.hpp"
#include "rv/composite/terrain_shadow.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/image/preview_io.hpp"
#include "rv/render/render_outputs.hpp"

namespace rv::composite {
namespace {
namespace fs = std::filesystem;

struct Window {
  std::size_t x0 = 0, y0 = 0, width = 0, height = 0;
};

// The bounding box of world points on an image, grown by `margin_px` and clipped to it;
// empty (width 0) when nothing lands in front of the camera inside the image.
Window project_box(const render::PinholeCamera& camera, const std::vector<Vec3>& corners,
                   double margin_px) {
  double x_lo = 1e300, y_lo = 1e300, x_hi = -1e300, y_hi = -1e300;
  for (const Vec3& c : corners) {
    const auto p = camera.project(c);
    if (!p)
      return {};
    x_lo = std::min(x_lo, p->x), x_hi = std::max(x_hi, p->x), y_lo = std::min(y_lo, p->y),
    y_hi = std::max(y_hi, p->y);
  }
  const double w = static_cast<double>(camera.width()), h = static_cast<double>(camera.height());
  x_lo = std::max(0.0, std::floor(x_lo - margin_px));
  y_lo = std::max(0.0, std::floor(y_lo - margin_px));
  x_hi = std::min(w, std::ceil(x_hi + margin_px));
  y_hi = std::min(h, std::ceil(y_hi + margin_px));
  if (!(x_hi > x_lo && y_hi > y_lo))
    return {};
  return {static_cast<std::size_t>(x_lo), static_cast<std::size_t>(y_lo),
          static_cast<std::size_t>(x_hi - x_lo), static_cast<std::size_t>(y_hi - y_lo)};
}

std::vector<Vec3> box_corners(const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> c;
  for (int i = 0; i < 8; ++i)
    c.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  return c;
}

std::string number_text(double value, int precision) {
  std::ostringstream out;
  out << std::setprecision(precision) << value;
  return out.str();
}

Vec3 vec3_of(const nlohmann::json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

// The vegetation mask on the eye grid: a PNG of the photograph's size (or of its full
// photosite resolution, twice as large), grey or colour, white = vegetation in front.
std::vector<float> read_vegetation_mask(const fs::path& file, const AtRangeView& view,
                                        const EyeGrid& grid) {
  const cv::Mat raw = cv::imread(file.string(), cv::IMREAD_GRAYSCALE | cv::IMREAD_ANYDEPTH);
  if (raw.empty())
    throw Error(
        {.file = file.string(), .field = "composite.vegetation_mask", .expected = "a readable PNG"},
        "cannot read the vegetation mask");
  const bool native = raw.cols == int(view.width()) && raw.rows == int(view.height());
  const bool full = raw.cols == int(2 * view.width()) && raw.rows == int(2 * view.height());
  if (!native && !full)
    throw Error({.file = file.string(),
                 .field = "size",
                 .expected = std::to_string(view.width()) + " × " + std::to_string(view.height()) +
                             " (at-range.exr) or twice that",
                 .got = std::to_string(raw.cols) + " × " + std::to_string(raw.rows)},
                "the vegetation mask is not the photograph's size");
  cv::Mat unit;
  raw.convertTo(unit, CV_32F, raw.depth() == CV_16U ? 1.0 / 65535.0 : 1.0 / 255.0);
  cv::Mat resized;
  cv::resize(unit, resized, cv::Size(int(grid.width), int(grid.height)), 0, 0,
             double(grid.width) < double(unit.cols) ? cv::INTER_AREA : cv::INTER_LINEAR);
  std::vector<float> out(grid.width * grid.height);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = std::clamp(resized.at<float>(int(i / grid.width), int(i % grid.width)), 0.0f, 1.0f);
  return out;
}

}  // namespace

struct CompositeJob::State {
  render::SceneDescription description;
  std::vector<render::PlanEntry> plan;
  std::optional<AtRangeView> view;
  EyeGrid grid;
  Placement placement;
  Window window;
  Vec3 bounds_lo, bounds_hi;
  nlohmann::json placement_json;
  // Per composite band: the bundle's radiometric scale's relative σ (its horizontal
  // irradiance's), NaN when the bundle does not state it.
  std::vector<double> lighting_relative_sigma;
};

CompositeJob::CompositeJob() : state_(std::make_unique<State>()) {}
CompositeJob::CompositeJob(CompositeJob&&) noexcept = default;
CompositeJob::~CompositeJob() = default;
const render::SceneDescription& CompositeJob::render_description() const noexcept {
  return state_->description;
}
const std::vector<render::PlanEntry>& CompositeJob::plan() const noexcept {
  return state_->plan;
}
const nlohmann::json& CompositeJob::placement_json() const noexcept {
  return state_->placement_json;
}

CompositeJob CompositeJob::prepare(const render::SceneDescription& scene) {
  if (!scene.composite)
    throw Error({.file = scene.file.string(), .field = "composite"},
                "the scene has no [composite] table");
  const render::CompositeSpec& c = *scene.composite;
  // The photograph has R, G, B: a scene that leaves one out has nothing to composite (said
  // before the render, not after it).
  if (scene.visible_bands)
    for (const auto& band : kCompositeBands)
      if (std::find(scene.visible_bands->begin(), scene.visible_bands->end(), band) ==
          scene.visible_bands->end())
        throw Error({.file = scene.file.string(),
                     .field = "bands.visible",
                     .expected = "R, G and B (the at-range photograph's bands)",
                     .got = "no " + band},
                    "the composite needs the visible bands R, G, B");
  CompositeJob job;
  State& s = *job.state_;
  s.description = scene;
  // Its place and at-range files; the sky's pixels are read by the render's load.
  const bundle::BundleSummary bundle =
      bundle::read_bundle(scene.bundle, nullptr, bundle::SkyCheck::header);
  for (const auto& band : kCompositeBands) {
    const auto it = std::find(bundle.bands.begin(), bundle.bands.end(), band);
    const auto k = static_cast<std::size_t>(it - bundle.bands.begin());
    const bool known = it != bundle.bands.end() && k < bundle.horizontal_irradiance.size() &&
                       bundle.horizontal_irradiance[k] > 0;
    job.state_->lighting_relative_sigma.push_back(known ? bundle.horizontal_irradiance_sigma[k] /
                                                              bundle.horizontal_irradiance[k]
                                                        : std::numeric_limits<double>::quiet_NaN());
  }
  s.view = AtRangeView::load(bundle.at_range, bundle.at_range_camera,
                             {.azimuth_deg = c.camera_azimuth_deg,
                              .depression_deg = c.camera_depression_deg,
                              .height_m = c.camera_height_m});
  const AtRangeView& view = *s.view;
  s.placement = c.pixel_x ? place_at_pixel(view, *c.pixel_x, *c.pixel_y, *c.range_m, c.depression_m)
                          : place_geographic(view, bundle.latitude_deg, bundle.longitude_deg,
                                             *c.latitude_deg, *c.longitude_deg, c.depression_m);
  s.grid = eye_grid(view, c.eye_px_per_deg);

  // The vehicle placed; its box on the eye grid (from the plan-only load, which places the
  // mesh but builds nothing) is the render's window.
  render::SceneDescription& d = s.description;
  d.vehicle.position_m = s.placement.origin_m;
  d.clip_below_z_m = view.terrain_z_m();
  d.camera.position_m = {0, 0, 0};
  d.camera.look_at_m = view.forward();
  d.camera.up = {0, 0, 1};
  d.camera.width_px = s.grid.width;
  d.camera.height_px = s.grid.height;
  d.camera.intrinsics = s.grid.intrinsics;
  const auto planned = render::LoadedScene::load(d, true);
  const nlohmann::json& bounds = planned->facts().at("bounds_m");
  s.bounds_lo = vec3_of(bounds["lower"]);
  s.bounds_hi = vec3_of(bounds["upper"]);
  s.bounds_lo.z = std::max(s.bounds_lo.z, view.terrain_z_m());  // the clipped part is not seen
  const render::PinholeCamera eye({0, 0, 0}, view.forward(), {0, 0, 1}, s.grid.intrinsics,
                                  s.grid.width, s.grid.height);
  s.window = project_box(eye, box_corners(s.bounds_lo, s.bounds_hi), 2.0);
  if (s.window.width == 0)
    throw Error({.file = scene.file.string(),
                 .field = "composite",
                 .expected = "a vehicle inside the at-range frame",
                 .got = "azimuth " + std::to_string(s.placement.azimuth_deg) + "°, range " +
                        std::to_string(s.placement.ground_range_m) + " m"},
                "the vehicle is outside the at-range photograph");
  d.camera.width_px = s.window.width;
  d.camera.height_px = s.window.height;
  d.camera.intrinsics->cx_px -= static_cast<double>(s.window.x0);
  d.camera.intrinsics->cy_px -= static_cast<double>(s.window.y0);
  d.camera.look_at_m = view.forward();

  s.placement_json = s.placement.to_json();
  s.placement_json["render_window_eye_px"] = {s.window.x0, s.window.y0, s.window.width,
                                              s.window.height};
  s.placement_json["heading_deg"] = scene.vehicle.heading_deg;

  // The plan of the compositing stages.
  auto& p = s.plan;
  p.push_back({"placement", true,
               s.placement.method == "pixel"
                   ? "pixel + range on the level terrain"
                   : "geodesic range and azimuth from the rig (GeographicLib)"});
  p.push_back({"eye sampling", true,
               number_text(c.eye_px_per_deg, 4) + " px/deg (the photograph's " +
                   number_text(view.pixels_per_degree(), 4) + " px/deg resampled), Gaussian σ = " +
                   number_text(c.blur_sigma_px, 3) + " px, decimated by 2"});
  const bool visible = !scene.visible_bands || !scene.visible_bands->empty();
  p.push_back({"terrain shadow (physical)", visible,
               visible ? "the sun and the sky the vehicle blocks, from the bundle"
                       : "no visible band rendered"});
  p.push_back({"terrain shadow (empirical)", c.shadowed_patch.has_value(),
               c.shadowed_patch ? (c.shadow == render::ShadowMethod::empirical
                                       ? "applied: the patches' ratio"
                                       : "reported beside the physical one")
                                : "no shadowed_patch / lit_patch marked"});
  if (!c.pairs.empty())
    p.push_back({"atmosphere", true,
                 std::to_string(c.pairs.size()) +
                     " feature pairs: L_range = τ L_near + L_path (York fit)"});
  else if (c.visibility_m)
    p.push_back({"atmosphere", true,
                 "Koschmieder from the visibility " + number_text(*c.visibility_m, 6) + " m"});
  else
    p.push_back(
        {"atmosphere", false, "no feature pairs and no visibility given: τ = 1, no path radiance"});
  if (!c.pairs.empty() && c.visibility_m)
    p.push_back({"atmosphere (Koschmieder)", true, "reported beside the fit"});
  p.push_back(
      {"vegetation mask", !c.vegetation_mask.empty(),
       c.vegetation_mask.empty() ? "no vegetation_mask given" : c.vegetation_mask.string()});
  p.push_back({"sensor noise", c.noise && view.noise().has_value(),
               !c.noise ? "noise = false"
               : view.noise()
                   ? "photon transfer of the at-range calibration at the frame's exposure"
                   : "left out: the bundle's at-range camera has no noise model"});
  if (scene.lwir)
    p.push_back({"LWIR composite", false, "left out: the bundle has no LWIR at-range photograph"});
  return job;
}

nlohmann::json CompositeJob::finish(const render::LoadedScene& loaded,
                                    const render::RenderResult& result, const fs::path& dir,
                                    unsigned threads) const {
  const State& s = *state_;
  const render::CompositeSpec& c = *s.description.composite;
  const AtRangeView& view = *s.view;
  nlohmann::json j{{"schema", "rv.composite/1"},
                   {"placement", s.placement_json},
                   {"at_range_camera", view.to_json()}};
  const std::vector<std::string>& bands = kCompositeBands;
  for (const auto& b : bands)
    if (!result.image.has_band(b))
      throw Error({.file = s.description.file.string(),
                   .field = "bands.visible",
                   .expected = "R, G and B rendered"},
                  "the composite needs the visible bands R, G, B");
  // The render's visible planes only (the LWIR band, if any, is not composited).
  image::RadianceImage vehicle(result.image.width(), result.image.height(),
                               {{.name = "R"}, {.name = "G"}, {.name = "B"}});
  for (std::size_t b = 0; b < 3; ++b)
    vehicle.plane(b) = result.image.plane(bands[b]);
  vehicle.set_extra_plane("coverage", result.image.extra_plane("coverage"));
  // The render's noise per pixel, for the error budget (sampled mode only).
  const bool sampled = result.image.has_extra_plane("sigma.coverage");
  if (sampled) {
    vehicle.set_extra_plane("sigma.coverage", result.image.extra_plane("sigma.coverage"));
    for (const auto& b : bands) {
      vehicle.set_extra_plane("sigma." + b, result.image.extra_plane("sigma." + b));
      vehicle.set_extra_plane("covariance." + b, result.image.extra_plane("covariance." + b));
    }
  }

  const image::RadianceImage background = resample_photo(view.photo(), s.grid);
  const render::PinholeCamera eye({0, 0, 0}, view.forward(), {0, 0, 1}, s.grid.intrinsics,
                                  s.grid.width, s.grid.height);

  // Atmosphere between the observer and the vehicle, then the terrain shadow.
  const render::EnvironmentLight* field = loaded.visible_field();
  const AtmosphereStage air_stage = atmosphere_stage(c, view, field, s.placement.slant_range_m);
  j["atmosphere"] = air_stage.json;
  const render::BandGroup* visible_group = nullptr;
  for (const auto& g : loaded.scene().groups)
    if (g.environment == field)
      visible_group = &g;
  std::optional<ShadowField> shadow;
  if (field != nullptr && visible_group != nullptr) {
    const ShadowStage physical =
        physical_shadow_stage(c, view, eye, s.grid, s.placement, *loaded.scene().rays, *field,
                              visible_group->sun, s.bounds_lo, s.bounds_hi, threads);
    shadow = physical.field;
    j["shadow"]["physical"] = physical.json;
  }
  std::vector<double> empirical, empirical_sigma;
  if (c.shadowed_patch) {
    const EmpiricalShadow e = empirical_shadow_stage(c, view, air_stage.path);
    empirical = e.ratio;
    empirical_sigma = e.ratio_sigma;
    j["shadow"]["empirical"] = e.json;
  }
  j["shadow"]["applied"] = c.shadow == render::ShadowMethod::empirical ? "empirical" : "physical";

  std::vector<float> vegetation;
  if (!c.vegetation_mask.empty())
    vegetation = read_vegetation_mask(c.vegetation_mask, view, s.grid);

  const CompositeImage fine = composite_layers(
      {.background = &background,
       .vehicle = &vehicle,
       .vehicle_x0 = s.window.x0,
       .vehicle_y0 = s.window.y0,
       .shadow = shadow ? &*shadow : nullptr,
       .empirical_ratio =
           c.shadow == render::ShadowMethod::empirical ? empirical : std::vector<double>{},
       .air = air_stage.air,
       .vegetation = vegetation.empty() ? nullptr : &vegetation});
  // Decimation: the composite, the photograph alone (the "vehicle absent" stimulus) and the
  // coverage and background weight as bands of their own.
  image::RadianceImage fine_extra(fine.image.width(), fine.image.height(),
                                  {{.name = "coverage"}, {.name = "weight"}});
  fine_extra.plane(std::size_t{0}) = fine.image.extra_plane("coverage");
  fine_extra.plane(std::size_t{1}) = fine.background_weight;
  image::RadianceImage fine_bands(fine.image.width(), fine.image.height(), fine.image.bands());
  for (std::size_t b = 0; b < 3; ++b)
    fine_bands.plane(b) = fine.image.plane(b);
  image::RadianceImage final_image = blur_and_decimate(fine_bands, c.blur_sigma_px);
  const image::RadianceImage final_background = blur_and_decimate(background, c.blur_sigma_px);
  const image::RadianceImage final_extra = blur_and_decimate(fine_extra, c.blur_sigma_px);
  const image::RadianceImage noise_free = final_image;
  if (c.noise && view.noise()) {
    const double scale = std::min(1.0, s.grid.scale_x) * blur_decimate_noise_gain(c.blur_sigma_px);
    j["noise"] = add_missing_noise(final_image, final_background, final_extra.plane(std::size_t{1}),
                                   *view.noise(), scale, c.noise_seed)
                     .to_json();
  } else {
    j["noise"] = {{"left_out",
                   c.noise ? "the bundle's at-range camera has no noise model" : "noise = false"}};
  }
  final_image.set_extra_plane("coverage", final_extra.plane(std::size_t{0}));
  const double final_px_per_deg = 0.5 * s.grid.pixels_per_degree;
  j["metrics"] = composite_metrics(noise_free, final_extra.plane(std::size_t{0}), final_px_per_deg,
                                   s.placement.slant_range_m);

  // The error budget of the vehicle's radiance and contrast (error_budget.hpp).
  BudgetInputs budget{.background = &background,
                      .vehicle = sampled ? &vehicle : nullptr,
                      .vehicle_x0 = s.window.x0,
                      .vehicle_y0 = s.window.y0,
                      .shadow = shadow ? &*shadow : nullptr,
                      .empirical_ratio = c.shadow == render::ShadowMethod::empirical
                                             ? empirical
                                             : std::vector<double>{},
                      .vegetation = vegetation.empty() ? nullptr : &vegetation,
                      .air = air_stage.air,
                      .bands = {},
                      .blur_sigma_px = c.blur_sigma_px,
                      .final_image = &noise_free,
                      .final_coverage = &final_extra.plane(std::size_t{0}),
                      .luminance = std::nullopt};
  const nlohmann::json physical_shadow = j["shadow"].value("physical", nlohmann::json::object());
  for (std::size_t b = 0; b < bands.size(); ++b) {
    BandUncertainty u;
    if (air_stage.path) {
      const PathModel::AtRange at = air_stage.path->at_range(bands[b], s.placement.slant_range_m);
      u.variance_transmittance = at.variance_transmittance;
      u.variance_path_radiance = at.variance_path_radiance;
      u.covariance = at.covariance;
    }
    // The physical shadow: the sky estimate's σ at full blockage over the umbra's depth.
    u.shadow_relative_sigma = std::numeric_limits<double>::quiet_NaN();
    if (shadow && physical_shadow.contains("sky_estimate_sigma")) {
      const double depth =
          1.0 - (shadow->umbra_points > 0 ? shadow->umbra_mean[b] : shadow->minimum[b]);
      const double sky_sigma = physical_shadow["sky_estimate_sigma"][b].get<double>();
      u.shadow_relative_sigma = depth > 1e-6 ? std::min(1.0, sky_sigma / depth) : 0.0;
    }
    u.empirical_ratio_sigma =
        b < empirical_sigma.size() ? empirical_sigma[b] : std::numeric_limits<double>::quiet_NaN();
    u.lighting_relative_sigma = s.lighting_relative_sigma[b];
    u.photograph_relative_sigma = view.calibration_relative_sigma()
                                      ? (*view.calibration_relative_sigma())[b]
                                      : std::numeric_limits<double>::quiet_NaN();
    budget.bands.push_back(u);
  }
  if (!s.description.colour_calibration.empty()) {
    const calib::ColourModel model = calib::read_colour_model(s.description.colour_calibration);
    if (model.kind == calib::ColourModelKind::linear3x3 && model.columns.size() == 3) {
      LuminanceRow row;
      for (std::size_t k = 0; k < 3; ++k)
        row.y[k] = model.columns[k][1] / model.input_scale;
      if (model.y_row_covariance) {
        std::array<std::array<double, 3>, 3> cov = *model.y_row_covariance;
        for (auto& r : cov)
          for (double& v : r)
            v /= model.input_scale * model.input_scale;
        row.covariance = cov;
      }
      budget.luminance = row;
    }
  }
  j["error_budget"] = error_budget(budget);
  if (!sampled)
    j["error_budget"]["render_noise_note"] = "reference mode: the render has no sampling error";
  j["eye_sampling"] = {{"eye_px_per_deg", s.grid.pixels_per_degree},
                       {"final_px_per_deg", final_px_per_deg},
                       {"blur_sigma_px", c.blur_sigma_px},
                       {"eye_grid_px", {s.grid.width, s.grid.height}},
                       {"final_px", {final_image.width(), final_image.height()}}};

  const fs::path out = dir / "composite";
  fs::create_directories(out);
  image::RadianceImage eye_exr = fine.image;
  eye_exr.metadata()["composite"] = {{"grid", "eye"}, {"px_per_deg", s.grid.pixels_per_degree}};
  image::write_exr(out / "composite-eye.exr", eye_exr);
  final_image.metadata()["composite"] = {{"grid", "final"}, {"px_per_deg", final_px_per_deg}};
  image::write_exr(out / "composite.exr", final_image);
  image::RadianceImage bg_exr = final_background;
  image::write_exr(out / "background.exr", bg_exr);
  // Pictures: through the colour calibration when the scene names one (the chart in the
  // photograph is the at-range camera's: its white is display white), else one automatic
  // exposure taken from the photograph and shared by both pictures.
  nlohmann::json pictures;
  if (!s.description.colour_calibration.empty()) {
    const calib::ColourModel model = calib::read_colour_model(s.description.colour_calibration);
    const image::PreviewOptions o{
        .bands = {"R", "G", "B"}, .exposure = 1.0, .encoding = image::PreviewEncoding::srgb};
    image::write_preview(out / "composite.png", render::calibrated_srgb(final_image, model), o);
    image::write_preview(out / "background.png", render::calibrated_srgb(final_background, model),
                         o);
    pictures = {{"colour_calibration", s.description.colour_calibration.string()}};
  } else {
    const auto e =
        image::write_preview(out / "background.png", final_background, {.bands = {"R", "G", "B"}});
    image::write_preview(out / "composite.png", final_image,
                         {.bands = {"R", "G", "B"}, .exposure = e.exposure});
    pictures = {{"colour_calibration", nullptr}, {"exposure", e.exposure}};
  }
  j["files"] = {{"composite_exr", "composite/composite.exr"},
                {"composite_png", "composite/composite.png"},
                {"background_exr", "composite/background.exr"},
                {"background_png", "composite/background.png"},
                {"eye_grid_exr", "composite/composite-eye.exr"},
                {"pictures", pictures}};
  nlohmann::json plan = nlohmann::json::array();
  for (const auto& e : s.plan)
    plan.push_back({{"stage", e.stage}, {"computed", e.computed}, {"reason", e.reason}});
  j["plan"] = plan;
  write_file_atomically(out / "composite.json", j.dump(2) + "\n");
  return j;
}

}  // namespace rv::composite
