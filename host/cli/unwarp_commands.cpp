// rview unwarp RAW|RADIANCE.exr --mirror mirror.json [--orient orient.json | --role up|down]
//   [--calib radiometric.json] [--rig rigs/X.toml] [--height N] [--supersample N]
//   [--blind-spot-deg D] [--mount AZ,HALF]... [--mask PNG] [--mirror-reflectance R]
//   [--map-cache DIR | --no-map-cache] -o hemisphere.exr [--json]
// rview sphere merge SKY.exr GROUND.exr -o SPHERE.exr [--seam-deg D] [--json]
// rview sphere picture SPHERE.exr -o picture.png [--exposure E] [--no-overlay]
// Issue 8: calibrated radiance resampled into the latitude–longitude sphere of radiance, the
// two hemispheres merged. docs/reference/unwarping.md, docs/formats/sphere-map.md.
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <string>

#include "cli_support.hpp"
#include "rv/calib/apply_calibration.hpp"
#include "rv/calib/mirror/mirror_calibration_json.hpp"
#include "rv/calib/mirror/mirror_orientation.hpp"
#include "rv/calib/radiometric_json.hpp"
#include "rv/core/error.hpp"
#include "rv/core/parse.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/image/sidecar.hpp"
#include "rv/raw/isolated_decode.hpp"
#include "rv/report/stopwatch.hpp"
#include "rv/sphere/sphere_map.hpp"
#include "rv/sphere/sphere_picture.hpp"
#include "rv/unwarp/hemisphere_merge.hpp"
#include "rv/unwarp/resample.hpp"
#include "rv/unwarp/unwarp_map_cache.hpp"

namespace rv::cli {
namespace {

namespace fs = std::filesystem;
using calib::mirror::MirrorOrientation;

struct UnwarpArgs {
  std::string input, mirror, orient, role, calib, rig, mask, reflectance, map_cache, output;
  bool no_cache = false;
  std::size_t height = 1024;
  int supersample = 2;
  double blind_spot_deg = 5.0, rim_deg = 0.0, rim_margin_deg = 0.5;
  std::vector<std::string> mounts;
};

bool is_exr(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".exr" || ext == ".EXR";
}

image::RadianceImage load_radiance(const UnwarpArgs& a) {
  if (is_exr(a.input)) {
    image::RadianceImage img = image::read_exr(a.input);
    img.metadata()["source_file"] = a.input;
    return img;
  }
  if (a.calib.empty())
    throw Error({.file = a.input,
                 .field = "--calib",
                 .expected = "the radiometric calibration (rview calib sphere) for a raw input"},
                "a raw frame needs its calibration to become radiance");
  const calib::SphereFitResult calibration =
      calib::sphere_fit_from_json(image::read_json_file(a.calib), a.calib);
  const raw::DecodedRaw decoded = raw::decode_raw_file_isolated(a.input);
  image::RadianceImage img = calib::apply_radiometric_calibration(
      calibration, {.mosaic = &decoded.mosaic,
                    .nominal_exposure_s = decoded.metadata.exposure_s,
                    .name = a.input});
  img.metadata()["raw"] = raw::raw_metadata_to_json(decoded.metadata);
  img.metadata()["calibration"] = a.calib;
  img.metadata()["source_file"] = a.input;
  return img;
}

std::vector<unwarp::MirrorReflectance> parse_reflectances(const std::string& text) {
  if (text.empty())
    return {unwarp::MirrorReflectance{}};
  // "0.915", "0.915:0.005" or "R=0.91,G=0.915,B=0.92" (each optionally :SIGMA).
  if (text.find('=') == std::string::npos)
    return {unwarp::parse_mirror_reflectance(text, "--mirror-reflectance")};
  std::vector<unwarp::MirrorReflectance> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos)
      throw Error({.field = "--mirror-reflectance",
                   .expected = "BAND=R0[:SIGMA],… in the bands' order",
                   .got = "'" + item + "'"},
                  "invalid mirror reflectance");
    out.push_back(unwarp::parse_mirror_reflectance(item.substr(eq + 1),
                                                   "--mirror-reflectance " + item.substr(0, eq)));
    start = comma + 1;
  }
  return out;
}

void run_unwarp(const GlobalOptions& options, const UnwarpArgs& a) {
  const report::Stopwatch clock;
  const calib::mirror::MirrorCalibrationFile mirror =
      calib::mirror::read_mirror_calibration(a.mirror);
  const MirrorOrientation orientation = calib::mirror::orientation_or_nominal(
      a.orient.empty() ? std::nullopt : std::optional<fs::path>(a.orient),
      a.role.empty() ? std::nullopt
                     : std::optional(calib::mirror::parse_mirror_role(a.role, "--role")));
  unwarp::UnwarpMapOptions o;
  o.height = a.height;
  o.supersample = a.supersample;
  o.blind_spot_deg = a.blind_spot_deg;
  o.rim_margin_deg = a.rim_margin_deg;
  std::string rim_source = "default (25 mm rim on a p = 20 mm paraboloid)";
  if (!a.rig.empty()) {
    const firmware::RigConfig rig = firmware::load_rig_config(a.rig);
    const firmware::MirrorConfig& m =
        orientation.role == calib::mirror::MirrorRole::up ? rig.mirror_up : rig.mirror_down;
    o.rim_zenith_deg = unwarp::rim_zenith_deg(m.rim_radius_mm, m.focal_parameter_mm);
    rim_source = a.rig;
  }
  if (a.rim_deg > 0.0) {
    o.rim_zenith_deg = a.rim_deg;
    rim_source = "--rim-deg";
  }
  for (const std::string& m : a.mounts) {
    const auto v =
        parse_double_list(m, 2, {.field = "--mount", .expected = "AZIMUTH_DEG,HALF_WIDTH_DEG"});
    o.mounts.push_back({v[0], v[1]});
  }
  if (!a.mask.empty())
    o.frame_mask = unwarp::read_frame_mask(a.mask, mirror.width_px, mirror.height_px);
  unwarp::validate(o, mirror.width_px, mirror.height_px);  // before reading any frame
  const std::vector<unwarp::MirrorReflectance> reflectance = parse_reflectances(a.reflectance);
  const image::RadianceImage img = load_radiance(a);
  const auto sampling = unwarp::channel_sampling_of(img, a.input);
  const fs::path cache_dir =
      a.no_cache
          ? fs::path()
          : (a.map_cache.empty() ? unwarp::default_unwarp_map_cache_dir() : fs::path(a.map_cache));
  const unwarp::CachedMap cached = unwarp::cached_unwarp_map(
      cache_dir, mirror.intrinsics, orientation, mirror.width_px, mirror.height_px, o);
  const unwarp::UnwarpMap& map = cached.map;
  unwarp::ResampleSummary summary;
  image::RadianceImage sphere =
      unwarp::resample_hemisphere(map, img, sampling, reflectance, a.input, 2, &summary);
  nlohmann::json categories = nlohmann::json::object();
  double total = 0;
  for (std::size_t c = 0; c < unwarp::kMapCategoryCount; ++c) {
    const double s = map.solid_angle_sr(static_cast<unwarp::MapCategory>(c));
    categories[unwarp::to_string(static_cast<unwarp::MapCategory>(c))] = s;
    total += s;
  }
  nlohmann::json refl = nlohmann::json::array();
  for (const auto& r : reflectance)
    refl.push_back(unwarp::to_json(r));
  sphere.metadata()["unwarp"] = {
      {"source_file", a.input},
      {"mirror_calibration", a.mirror},
      {"orientation", orientation.source},
      {"role", calib::mirror::to_string(orientation.role)},
      {"supersample", map.supersample},
      {"rim_zenith_deg", o.rim_zenith_deg},
      {"rim_source", rim_source},
      {"blind_spot_deg", o.blind_spot_deg},
      {"map_key", map.key},
      {"mirror_reflectance", refl},
      {"mirror_reflectance_angle", "Fresnel F(theta)/F(0), N = 1.0 + 6.7i (aluminium)"},
      {"category_solid_angle_sr", categories}};
  if (img.metadata().contains("raw"))
    sphere.metadata()["raw"] = img.metadata()["raw"];
  image::write_exr(a.output, sphere);
  const sphere::SphereStatistics stats = sphere::sphere_statistics(sphere);
  // Where the saturated pixels are (the sun, when it saturates): the solid-angle-weighted
  // mean direction of the saturated region.
  nlohmann::json saturated_centroid = nullptr;
  {
    double sx = 0, sy = 0, sz = 0, omega = 0;
    for (std::size_t y = 0; y < map.grid.height(); ++y)
      for (std::size_t x = 0; x < map.grid.width(); ++x)
        if (sphere.is_saturated(y * map.grid.width() + x)) {
          const auto d = map.grid.direction(x, y);
          const double w = map.grid.solid_angle_sr(y);
          sx += w * d[0];
          sy += w * d[1];
          sz += w * d[2];
          omega += w;
        }
    if (omega > 0) {
      const double n = std::sqrt(sx * sx + sy * sy + sz * sz);
      double az = std::atan2(sx, sy) * 180.0 / std::numbers::pi;
      if (az < 0)
        az += 360.0;
      saturated_centroid = {
          {"azimuth_deg", az},
          {"elevation_deg", std::asin(std::clamp(sz / n, -1.0, 1.0)) * 180.0 / std::numbers::pi},
          {"direction_enu", {sx / n, sy / n, sz / n}},
          {"solid_angle_sr", omega}};
    }
  }
  nlohmann::json out{{"output", a.output},
                     {"saturated_centroid", saturated_centroid},
                     {"width", map.grid.width()},
                     {"height", map.grid.height()},
                     {"role", calib::mirror::to_string(orientation.role)},
                     {"orientation_source", orientation.source},
                     {"supersample", map.supersample},
                     {"max_sample_spacing_px", map.max_sample_spacing_px},
                     {"map_from_cache", cached.from_cache},
                     {"map_cache", cache_dir.string()},
                     {"map_seconds", cached.build_seconds},
                     {"resample_seconds", summary.seconds},
                     {"measured_pixels", summary.measured},
                     {"saturated_pixels", summary.saturated},
                     {"invalid_input_pixels", summary.invalid_input},
                     {"category_solid_angle_sr", categories},
                     {"total_solid_angle_sr", total},
                     {"mirror_reflectance", refl},
                     {"horizontal_irradiance", stats.horizontal_irradiance},
                     {"run_time_s", clock.elapsed_s()}};
  print_result(options, out, [&] {
    fmt::print(
        "wrote {} ({} x {}, {} mirror, orientation {}): {} pixels measured, {} saturated, map {} "
        "in {:.2f} s, "
        "resampling {:.2f} s\n",
        a.output, map.grid.width(), map.grid.height(), calib::mirror::to_string(orientation.role),
        orientation.source, summary.measured, summary.saturated,
        cached.from_cache ? "from the cache" : "built", cached.build_seconds, summary.seconds);
    if (map.max_sample_spacing_px > 2.0)
      fmt::print(
          "note: samples are up to {:.2f} frame pixels apart; --supersample {} would reach every "
          "photosite\n",
          map.max_sample_spacing_px,
          static_cast<int>(std::ceil(map.supersample * map.max_sample_spacing_px / 2.0)));
  });
}

struct MergeArgs {
  std::string sky, ground, output;
  double seam_deg = 2.0;
};

void run_merge(const GlobalOptions& options, const MergeArgs& a) {
  const report::Stopwatch clock;
  const image::RadianceImage sky = image::read_exr(a.sky);
  const image::RadianceImage ground = image::read_exr(a.ground);
  unwarp::MergeSummary s;
  image::RadianceImage merged = unwarp::merge_hemispheres(sky, a.sky, ground, a.ground,
                                                          {.seam_half_width_deg = a.seam_deg}, &s);
  image::write_exr(a.output, merged);
  const sphere::SphereStatistics stats = sphere::sphere_statistics(merged);
  nlohmann::json agreement = nlohmann::json::array();
  for (const auto& g : s.agreement)
    agreement.push_back({{"band", g.band},
                         {"pixels", g.pixels},
                         {"mean_relative_difference", g.mean_relative_difference},
                         {"rms_relative_difference", g.rms_relative_difference}});
  nlohmann::json out{{"output", a.output},
                     {"from_sky", s.from_sky},
                     {"from_ground", s.from_ground},
                     {"blended", s.blended},
                     {"saturated", s.saturated},
                     {"unseen", s.unseen},
                     {"seam_half_width_deg", a.seam_deg},
                     {"seam_agreement", agreement},
                     {"solid_angle_sr",
                      {{"measured", stats.solid_angle_sr[1]},
                       {"invalid", stats.solid_angle_sr[0]},
                       {"total", stats.solid_angle_sr[0] + stats.solid_angle_sr[1] +
                                     stats.solid_angle_sr[2] + stats.solid_angle_sr[3]}}},
                     {"horizontal_irradiance", stats.horizontal_irradiance},
                     {"run_time_s", clock.elapsed_s()}};
  print_result(options, out, [&] {
    fmt::print(
        "wrote {}: {} pixels from the sky mirror, {} from the ground mirror, {} blended at the "
        "seam, {} "
        "saturated, {} unseen\n",
        a.output, s.from_sky, s.from_ground, s.blended, s.saturated, s.unseen);
    for (const auto& g : s.agreement)
      fmt::print("  seam {}: sky vs ground {:+.2f} % over {} pixels\n", g.band,
                 100 * g.mean_relative_difference, g.pixels);
  });
}

struct PictureArgs {
  std::string input, output;
  double exposure = 0.0;
  bool no_overlay = false;
};

void run_picture(const GlobalOptions& options, const PictureArgs& a) {
  const image::RadianceImage map = image::read_exr(a.input);
  sphere::PictureOptions o;
  if (a.exposure != 0.0)
    o.exposure = a.exposure;
  o.overlay = !a.no_overlay;
  const sphere::PictureResult r = sphere::write_sphere_picture(a.output, map, a.input, o);
  print_result(
      options,
      {{"output", a.output}, {"exposure", r.exposure}, {"width", r.width}, {"height", r.height}},
      [&] {
        fmt::print("wrote {} ({} x {}, exposure {:.4g})\n", a.output, r.width, r.height,
                   r.exposure);
      });
}

}  // namespace

void add_unwarp_commands(CLI::App& app, const GlobalOptions& options) {
  auto a = std::make_shared<UnwarpArgs>();
  CLI::App* u = app.add_subcommand(
      "unwarp", "A mirror camera's calibrated radiance into a latitude-longitude sphere map");
  u->add_option("input", a->input, "Raw frame (with --calib) or radiance EXR of rview apply-calib")
      ->required();
  u->add_option("--mirror", a->mirror, "Mirror calibration (rview calib mirror)")->required();
  u->add_option("--orient", a->orient,
                "Orientation (rview calib orient); else the nominal one of --role");
  u->add_option("--role", a->role, "up (sky mirror) or down (ground mirror)");
  u->add_option("--calib", a->calib,
                "Radiometric calibration (rview calib sphere), for a raw input");
  u->add_option("--rig", a->rig, "Rig file: the mirror's rim angle from its nominal geometry");
  u->add_option("--height", a->height, "Map rows (width is twice)")->check(CLI::Range(2, 16384));
  u->add_option("--supersample", a->supersample, "Equal-solid-angle samples per map pixel per axis")
      ->check(CLI::Range(1, 8));
  u->add_option("--blind-spot-deg", a->blind_spot_deg,
                "Half-angle about the mirror axis hidden by the camera");
  u->add_option("--rim-deg", a->rim_deg,
                "Angle from the axis at which the rim is seen (overrides --rig)");
  u->add_option("--rim-margin-deg", a->rim_margin_deg, "Kept clear inside the rim");
  u->add_option("--mount", a->mounts,
                "A strut: AZIMUTH_DEG,HALF_WIDTH_DEG (world azimuth, nominal orientation)");
  u->add_option("--mask", a->mask, "Frame-size image, non-zero where the mirror is hidden");
  u->add_option("--mirror-reflectance", a->reflectance,
                "R0[:SIGMA] or BAND=R0[:SIGMA],... (default 0.915 +/- 1 %)");
  u->add_option("--map-cache", a->map_cache,
                "Folder for cached maps (default ~/.cache/renderview/unwarp)");
  u->add_flag("--no-map-cache", a->no_cache, "Build the map without reading or writing the cache");
  u->add_option("-o,--output", a->output, "Hemisphere sphere map (EXR, rv.sphere/1)")->required();
  u->callback([&options, a] { run_unwarp(options, *a); });

  CLI::App* s =
      app.add_subcommand("sphere", "Sphere maps: merge the two hemispheres, draw a picture");
  s->require_subcommand(1);
  auto m = std::make_shared<MergeArgs>();
  CLI::App* merge =
      s->add_subcommand("merge", "Merge the sky and ground hemispheres into one sphere");
  merge->add_option("sky", m->sky, "Sky-mirror hemisphere (rview unwarp --role up)")->required();
  merge->add_option("ground", m->ground, "Ground-mirror hemisphere (rview unwarp --role down)")
      ->required();
  merge->add_option("-o,--output", m->output, "Sphere map (EXR)")->required();
  merge->add_option("--seam-deg", m->seam_deg, "Half-width of the cross-fade about the horizon");
  merge->callback([&options, m] { run_merge(options, *m); });
  auto p = std::make_shared<PictureArgs>();
  CLI::App* picture = s->add_subcommand(
      "picture", "Tone-mapped latitude-longitude PNG with the provenance drawn over it");
  picture->add_option("input", p->input, "Sphere map (EXR)")->required();
  picture->add_option("-o,--output", p->output, "PNG")->required();
  picture->add_option("--exposure", p->exposure,
                      "Display value per unit radiance (default: automatic)");
  picture->add_flag("--no-overlay", p->no_overlay,
                    "Leave out the provenance tints and the horizon line");
  picture->callback([&options, p] { run_picture(options, *p); });
}

}  // namespace rv::cli
