// rview calib orient DAY_DIR --mirror mirror.json -o orient.json [--refined-mirror FILE]
//                    [--report-dir DIR] [--site LAT,LON,H] [--utc-offset-h H] [--role up|down]
//                    [--refine-intrinsics] [--min-elevation-deg E] [--pressure-hpa P]
//                    [--temperature-c T] [--rim-px U,V,R] [--blind-spot-px U,V,R]
// The mirror camera's orientation (heading, pitch, roll) from the sun track (issue 8):
// the saturated sun's centroid in every raw frame of DAY_DIR (DAY_DIR/raw/ if it exists),
// the sun's direction by SPA from the site and each frame's time, a Wahba start and a Ceres
// fit (calib/mirror/sun_track_fit.hpp). The result file is docs/formats/mirror-orientation.md.
//
// Time and place: each frame's time is its EXIF DateTimeOriginal (the camera clock, no zone)
// with the UTC offset of --utc-offset-h, else of the "time" of DAY_DIR/manifest.json (what
// `rview simulate day` writes); the site is --site, else the manifest's "site". A session's
// GNSS record is not read yet: pass --site and --utc-offset-h for real frames.
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "rv/calib/mirror/mirror_calibration_json.hpp"
#include "rv/calib/mirror/sun_day.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/core/parse.hpp"
#include "rv/image/sidecar.hpp"
#include "rv/raw/raw_series.hpp"
#include "rv/report/stopwatch.hpp"

namespace rv::cli {
namespace {

namespace fs = std::filesystem;
using namespace rv::calib::mirror;

struct OrientArgs {
  std::string day_dir;
  std::string mirror;
  std::string output;
  std::string refined_mirror;
  std::string report_dir;
  std::string site;
  std::optional<double> utc_offset_h;
  std::string role = "up";
  bool refine = false;
  double min_elevation_deg = 2.0;
  double pressure_hpa = 1013.25;
  double temperature_c = 15.0;
  std::string rim_px;
  std::string blind_spot_px;
};

std::optional<ImageCircle> circle_option(const std::string& text, const char* field) {
  if (text.empty())
    return std::nullopt;
  const std::vector<double> v = parse_double_list(text, 3, {.field = field});
  if (!(v[2] > 0))
    throw Error({.field = field, .expected = "U,V,RADIUS with a radius > 0 px", .got = text},
                "bad image circle");
  return ImageCircle{v[0], v[1], v[2]};
}

std::string offset_text(double hours, const char* field) {
  if (!std::isfinite(hours) || std::abs(hours) > 18.0)
    throw Error({.field = field,
                 .expected = "a UTC offset in hours within ±18",
                 .got = fmt::format("{}", hours)},
                "bad UTC offset");
  const long minutes = std::lround(std::abs(hours) * 60.0);
  return fmt::format("{}{:02d}:{:02d}", hours < 0 ? '-' : '+', minutes / 60, minutes % 60);
}

void run_orient(const GlobalOptions& options, const OrientArgs& args) {
  const report::Stopwatch watch;
  const fs::path dir(args.day_dir);
  if (!fs::is_directory(dir))
    throw Error(
        {.file = dir.string(), .expected = "a folder of sky-camera raw frames", .got = "none"},
        "day folder does not exist");
  require_report_dir(args.report_dir);
  const MirrorCalibrationFile mirror = read_mirror_calibration(args.mirror);
  SunTrackOptions fit_options;
  fit_options.role = parse_mirror_role(args.role, "--role");
  fit_options.refine_intrinsics = args.refine || !args.refined_mirror.empty();
  fit_options.min_elevation_deg = args.min_elevation_deg;
  SunCentroidOptions centroid_options;
  centroid_options.rim = circle_option(args.rim_px, "--rim-px");
  centroid_options.blind_spot = circle_option(args.blind_spot_px, "--blind-spot-px");

  // Site and UTC offset: the options, else the simulator's manifest.
  const fs::path manifest_path = dir / "manifest.json";
  const nlohmann::json manifest =
      fs::is_regular_file(manifest_path) ? image::read_json_file(manifest_path) : nlohmann::json();
  Site site;
  site.pressure_hpa = args.pressure_hpa;
  site.temperature_c = args.temperature_c;
  if (!args.site.empty()) {
    const std::vector<double> v = parse_double_list(args.site, 3, {.field = "--site"});
    site.latitude_deg = v[0];
    site.longitude_deg = v[1];
    site.elevation_m = v[2];
  } else if (manifest.is_object() && manifest.contains("site") && manifest["site"].is_object()) {
    const nlohmann::json& s = manifest["site"];
    for (const char* key : {"latitude_deg", "longitude_deg", "height_m"})
      if (!s.contains(key) || !s[key].is_number())
        throw Error({.file = manifest_path.string(),
                     .field = std::string("site.") + key,
                     .expected = "a number"},
                    "bad manifest");
    site.latitude_deg = s["latitude_deg"].get<double>();
    site.longitude_deg = s["longitude_deg"].get<double>();
    site.elevation_m = s["height_m"].get<double>();
  } else {
    throw Error({.file = dir.string(),
                 .field = "--site",
                 .expected = "LAT,LON,HEIGHT_M (or a manifest.json with a site)",
                 .got = "none"},
                "the site of the sun track is unknown");
  }
  std::string offset;
  if (args.utc_offset_h) {
    offset = offset_text(*args.utc_offset_h, "--utc-offset-h");
  } else if (manifest.is_object() && manifest.contains("time") && manifest["time"].is_string()) {
    const sun::CivilTime t = sun::parse_iso8601(manifest["time"].get<std::string>(),
                                                {.file = manifest_path.string(), .field = "time"});
    offset = offset_text(t.timezone_h, "manifest time");
  } else {
    throw Error({.file = dir.string(),
                 .field = "--utc-offset-h",
                 .expected = "the camera clock's offset from UTC, hours (or a manifest.json time)",
                 .got = "none"},
                "the frames' UTC offset is unknown");
  }

  const fs::path raw_dir = raw::raw_series_folder(dir);
  const std::vector<fs::path> files = raw::list_raw_series(dir);
  if (files.empty())
    throw Error({.file = raw_dir.string(), .expected = "raw frames", .got = "none"},
                "empty day folder");
  const SunDayObservations day =
      observe_sun_day(files, mirror, args.mirror, offset, centroid_options);
  const SunTrackResult result = fit_sun_track(day.observations, mirror.intrinsics, mirror.sigma,
                                              site, fit_options, day.rejected);
  MirrorOrientation orientation = result.orientation;
  orientation.source =
      fmt::format("rview calib orient {} ({} frames)", dir.string(), result.used.size());
  nlohmann::json fit = sun_track_json(result, site, fit_options);
  fit["inputs"] = {{"day_dir", dir.string()},
                   {"mirror", args.mirror},
                   {"utc_offset", offset},
                   {"detections", day.detections},
                   {"run_time_s", watch.elapsed_s()}};
  const nlohmann::json file = to_json(orientation, fit);
  // The refined calibration: the input file with the five refined values and their σ.
  const nlohmann::json refined =
      args.refined_mirror.empty()
          ? nlohmann::json()
          : refined_mirror_calibration(image::read_json_file(args.mirror), result, args.output,
                                       args.refined_mirror);
  std::vector<fs::path> written;
  if (!args.report_dir.empty())
    written = write_sun_track_report(result, args.report_dir);
  if (!args.refined_mirror.empty()) {
    write_file_atomically(args.refined_mirror, refined.dump(2) + "\n");
    written.insert(written.begin(), args.refined_mirror);
  }
  write_file_atomically(args.output, file.dump(2) + "\n");
  written.insert(written.begin(), args.output);

  const nlohmann::json printed = with_written_files(file, written);
  print_result(options, printed, [&] {
    fmt::print("frames: {} used, {} rejected\n", result.used.size(), result.rejected.size());
    for (const RejectedView& r : result.rejected)
      fmt::print("  rejected {}: {}\n", r.name, r.reason);
    fmt::print("heading {:+.4f} ± {:.4f}°, pitch {:+.4f} ± {:.4f}°, roll {:+.4f} ± {:.4f}°\n",
               result.heading_deg, result.heading_sigma_deg, result.pitch_deg,
               result.pitch_sigma_deg, result.roll_deg, result.roll_sigma_deg);
    fmt::print("reprojection RMS {:.4f} px (max {:.4f}; Wahba start {:.4f} px)\n", result.rms_px,
               result.max_px, result.initial_rms_px);
    if (result.intrinsics_refined)
      fmt::print("refined centre ({:.3f}, {:.3f}) px, gamma {:.3f} {:.3f} px, k1 {:.6g}\n",
                 result.intrinsics.u0_px, result.intrinsics.v0_px, result.intrinsics.gamma1_px,
                 result.intrinsics.gamma2_px, result.intrinsics.k1);
    for (const fs::path& p : written)
      fmt::print("wrote {}\n", p.string());
  });
}

}  // namespace

void add_calib_orient_command(CLI::App& calib, const GlobalOptions& options) {
  auto args = std::make_shared<OrientArgs>();
  CLI::App* orient = calib.add_subcommand(
      "orient", "Mirror-camera heading, pitch and roll from the sun track over a day");
  orient
      ->add_option("day_dir", args->day_dir,
                   "Folder of sky-camera raw frames (DIR/raw/ if present)")
      ->required();
  orient->add_option("--mirror", args->mirror, "Mirror calibration (rv.calib.mirror/1)")
      ->required();
  orient->add_option("-o,--output", args->output, "Result JSON (rv.calib.orient/1)")->required();
  orient->add_option("--refined-mirror", args->refined_mirror,
                     "Also refine u0, v0, gamma1/2, k1 and write the calibration here");
  orient->add_option("--report-dir", args->report_dir,
                     "Existing directory for the convergence report and frame table");
  orient->add_option("--site", args->site, "LAT_DEG,LON_DEG,HEIGHT_M (default: manifest.json)");
  orient->add_option("--utc-offset-h", args->utc_offset_h,
                     "Camera clock minus UTC, hours (default: manifest.json's time)");
  orient->add_option("--role", args->role, "Mirror: up (sky) or down (ground)")
      ->capture_default_str();
  orient->add_flag("--refine-intrinsics", args->refine,
                   "Refine u0, v0, gamma1/2, k1 under the calibration's priors");
  orient
      ->add_option("--min-elevation-deg", args->min_elevation_deg,
                   "Reject frames with the sun lower than this")
      ->capture_default_str();
  orient->add_option("--pressure-hpa", args->pressure_hpa, "Site pressure for the refraction")
      ->capture_default_str();
  orient->add_option("--temperature-c", args->temperature_c, "Site temperature for the refraction")
      ->capture_default_str();
  orient->add_option("--rim-px", args->rim_px, "Mirror rim circle U,V,RADIUS in px");
  orient->add_option("--blind-spot-px", args->blind_spot_px, "Blind-spot circle U,V,RADIUS in px");
  orient->callback([&options, args] { run_orient(options, *args); });
}

}  // namespace rv::cli
