// rview bundle CAPTURE_ID --session DIR --calib DIR|calibration.toml [--rig FILE] -o BUNDLE/
//   [--ingest INGEST.json] [--time ISO8601] [--turbidity TAU500] [--height N] [--supersample N]
//   [--map-cache DIR |
//   --no-map-cache] [--json]
// rview bundle-check BUNDLE/ [--json]
// Issue 9: one capture's calibrated hemisphere bundle, and its validation as the renderer
// reads it. docs/formats/bundle.md.
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "rv/bundle/bundle.hpp"
#include "rv/bundle/calibration_set.hpp"
#include "rv/bundle/capture_context.hpp"
#include "rv/bundle/card_images.hpp"
#include "rv/composite/at_range_view.hpp"
#include "rv/core/error.hpp"
#include "rv/report/stopwatch.hpp"
#include "rv/unwarp/unwarp_map_cache.hpp"

namespace rv::cli {
namespace {

namespace fs = std::filesystem;

struct BundleArgs {
  std::int64_t capture = 0;
  std::string session, calib, rig, output, time, map_cache, ingest;
  double turbidity = -1;
  std::size_t height = 1024;
  int supersample = 2;
  bool no_cache = false;
};

void run_bundle(const GlobalOptions& options, const BundleArgs& a) {
  const report::Stopwatch clock;
  const fs::path calib =
      fs::is_directory(a.calib) ? fs::path(a.calib) / "calibration.toml" : fs::path(a.calib);
  const bundle::CalibrationSet set = bundle::load_calibration_set(calib);
  bundle::CaptureContext capture = bundle::read_capture_context(a.session, a.capture);
  std::vector<bundle::CardImage> card_images;
  if (!a.ingest.empty())
    card_images = bundle::add_card_images(capture, a.ingest);
  bundle::BundleOptions o;
  o.height = a.height;
  o.supersample = a.supersample;
  o.map_cache = a.no_cache ? fs::path()
                           : (a.map_cache.empty() ? unwarp::default_unwarp_map_cache_dir()
                                                  : fs::path(a.map_cache));
  if (!a.time.empty())
    o.time_override = a.time;
  if (a.turbidity >= 0)
    o.turbidity_500nm = a.turbidity;
  const fs::path rig = a.rig.empty() ? capture.rig_file : fs::path(a.rig);
  const bundle::BundleResult r = bundle::build_bundle(capture, set, rig, a.output, o);
  nlohmann::json out{{"output", a.output},
                     {"stages", r.bundle["stages"]},
                     {"sun", r.bundle["sun"]},
                     {"time", r.bundle["time"]},
                     {"closure", r.bundle["closure"]},
                     {"provenance_solid_angle_sr", r.bundle["provenance_solid_angle_sr"]},
                     {"run_time_s", clock.elapsed_s()}};
  out["card_images"] = nlohmann::json::array();
  for (const auto& c : card_images)
    out["card_images"].push_back(
        {{"role", c.role}, {"camera", c.camera}, {"file", c.file.string()}});
  print_result(options, out, [&] {
    fmt::print("wrote {} (capture {} of {}), {:.1f} s\n", a.output, a.capture, a.session,
               clock.elapsed_s());
    for (const auto& c : card_images)
      fmt::print("  {} image from the card ({}): {}\n", c.role, c.camera, c.file.string());
    for (const bundle::BundleStage& s : r.stages)
      fmt::print("  {:<14} {:<4} {}{}\n", s.stage, s.ran ? "ran" : "--", s.detail,
                 s.ran && s.seconds > 0 ? fmt::format(" ({:.2f} s)", s.seconds) : "");
  });
}

void run_check(const GlobalOptions& options, const std::string& dir) {
  const bundle::BundleSummary s = bundle::read_bundle(dir);
  // The at-range frame and its camera as the compositor reads them, pixels and all (issue 22:
  // a truncated at-range.exr had been called valid).
  if (!s.at_range.empty())
    (void)composite::AtRangeView::load(s.at_range, s.at_range_camera, {});
  nlohmann::json out{{"bundle", dir},
                     {"utc", s.utc},
                     {"latitude_deg", s.latitude_deg},
                     {"longitude_deg", s.longitude_deg},
                     {"height_m", s.height_m},
                     {"sun_zenith_deg", s.sun_zenith_deg},
                     {"sun_azimuth_deg", s.sun_azimuth_deg},
                     {"bands", s.bands},
                     {"sky", s.sky.string()},
                     {"at_range", s.at_range.empty() ? nlohmann::json(nullptr)
                                                     : nlohmann::json(s.at_range.string())}};
  print_result(options, out, [&] {
    fmt::print(
        "{}: valid bundle, {} at ({:.5f}, {:.5f}), sun zenith {:.2f} deg azimuth {:.2f} deg, bands "
        "{}\n",
        dir, s.utc, s.latitude_deg, s.longitude_deg, s.sun_zenith_deg, s.sun_azimuth_deg,
        fmt::join(s.bands, " "));
  });
}

}  // namespace

void add_bundle_commands(CLI::App& app, const GlobalOptions& options) {
  auto a = std::make_shared<BundleArgs>();
  CLI::App* b =
      app.add_subcommand("bundle", "Build the calibrated hemisphere bundle of one capture");
  b->add_option("capture", a->capture, "Capture id in the session")
      ->required()
      ->check(CLI::PositiveNumber);
  b->add_option("--session", a->session, "Session folder (rigd's store)")->required();
  b->add_option("--calib", a->calib, "Calibration set: a folder with calibration.toml, or the file")
      ->required();
  b->add_option("--rig", a->rig, "Rig file (default: the session's copy)");
  b->add_option("-o,--output", a->output, "Bundle folder to create")->required();
  b->add_option(
      "--ingest", a->ingest,
      "Ingest report (rview ingest --card … -o FILE): this capture's card images stand in for "
      "the downloads it lacks");
  b->add_option("--time", a->time,
                "Override the capture time (ISO 8601 with offset): the session clock was wrong");
  b->add_option("--turbidity", a->turbidity,
                "Aerosol optical depth at 500 nm (sun photometer); else from the sky");
  b->add_option("--height", a->height, "Sphere rows (width is twice)")->check(CLI::Range(16, 8192));
  b->add_option("--supersample", a->supersample, "Equal-solid-angle samples per pixel per axis")
      ->check(CLI::Range(1, 8));
  b->add_option("--map-cache", a->map_cache, "Folder for cached unwarp maps");
  b->add_flag("--no-map-cache", a->no_cache, "Build the maps without the cache");
  b->callback([&options, a] { run_bundle(options, *a); });
  auto dir = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("bundle-check", "Validate a bundle as the renderer reads it");
  c->add_option("bundle", *dir, "Bundle folder")->required();
  c->callback([&options, dir] { run_check(options, *dir); });
}

}  // namespace rv::cli
