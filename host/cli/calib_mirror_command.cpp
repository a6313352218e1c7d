// rview calib mirror IMAGES… --pattern 8x6 --square MM -o mirror.json [--report-dir DIR]
//                   [--no-rim] [--fix-xi] [--huber PX]
// Mirror-camera calibration from chessboards seen through the mirror (issue 8): corners per
// image (OpenCV), the rim circle for the principal point's start, the unified model's bundle
// adjustment (calib/mirror, docs/reference/mirror-model.md). The result file is
// docs/formats/mirror-calibration.md; --report-dir adds RMS against iteration and time
// (JSON + CSV + PNG) and the per-view table.
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "rv/calib/mirror/chessboard_corners.hpp"
#include "rv/calib/mirror/mirror_calibration.hpp"
#include "rv/calib/mirror/mirror_calibration_json.hpp"
#include "rv/calib/mirror/rim_circle.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/report/stopwatch.hpp"

namespace rv::cli {
namespace {

namespace fs = std::filesystem;
using namespace rv::calib::mirror;

struct MirrorArgs {
  std::vector<std::string> images;
  std::string pattern = "8x6";
  double square_mm = 0.0;
  std::string output;
  std::string report_dir;
  bool no_rim = false;
  bool fix_xi = false;
  double huber_px = 0.0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void run_mirror(const GlobalOptions& options, const MirrorArgs& args) {
  const report::Stopwatch watch;
  const PatternSize pattern = parse_pattern_size(args.pattern, "--pattern");
  if (!std::isfinite(args.square_mm) || !(args.square_mm > 0.0))
    throw Error({.field = "--square",
                 .expected = "the square size in mm, > 0",
                 .got = fmt::format("{}", args.square_mm)},
                "bad chessboard square size");
  if (!std::isfinite(args.huber_px) || args.huber_px < 0.0)
    throw Error({.field = "--huber",
                 .expected = "a scale in px >= 0 (0: plain least squares)",
                 .got = fmt::format("{}", args.huber_px)},
                "bad loss scale");
  require_report_dir(args.report_dir);
  // Every image is read before anything is fitted: a missing file is an error, not a view.
  for (const std::string& image : args.images)
    if (!fs::is_regular_file(image))
      throw Error({.file = image, .expected = "an image file", .got = "no such file"},
                  "cannot read image");
  const std::vector<BoardPoint> board = board_points(pattern, args.square_mm * 1e-3);
  std::vector<CalibrationView> views;
  std::vector<RejectedView> undetected;
  nlohmann::json detections = nlohmann::json::array();
  int width = 0, height = 0;
  std::vector<double> rim_u, rim_v, rim_r;
  for (const std::string& image : args.images) {
    const BoardView b = detect_chessboard(image, pattern);
    if (width == 0) {
      width = b.width_px;
      height = b.height_px;
    } else if (b.width_px != width || b.height_px != height) {
      throw Error({.file = image,
                   .field = "image size",
                   .expected = fmt::format("{}x{} like the first image", width, height),
                   .got = fmt::format("{}x{}", b.width_px, b.height_px)},
                  "images of different sizes");
    }
    detections.push_back({{"image", image}, {"found", b.found}, {"detail", b.reason}});
    if (b.found)
      views.push_back({image, board, b.corners});
    else
      undetected.push_back({image, b.reason});
    if (!args.no_rim) {
      const RimSearch rim = find_rim_circle(image);
      if (rim.circle) {
        rim_u.push_back(rim.circle->centre_u_px);
        rim_v.push_back(rim.circle->centre_v_px);
        rim_r.push_back(rim.circle->radius_px);
      }
    }
  }
  CalibrationOptions calibration_options;
  calibration_options.fix_xi = args.fix_xi;
  calibration_options.huber_loss = args.huber_px > 0.0;
  if (args.huber_px > 0.0)
    calibration_options.huber_scale_px = args.huber_px;
  nlohmann::json rim_json = nullptr;
  if (!rim_u.empty()) {
    // The median over the images where the rim was found: robust to one bad fit.
    calibration_options.principal_point_start = PixelUv{median(rim_u), median(rim_v)};
    rim_json = {{"centre_px", {median(rim_u), median(rim_v)}},
                {"radius_px", median(rim_r)},
                {"images", rim_u.size()}};
  }
  if (views.size() < static_cast<std::size_t>(calibration_options.min_views)) {
    std::string why;
    for (const RejectedView& r : undetected)
      why += fmt::format("; {}: {}", r.name, r.reason);
    throw Error({.field = "views",
                 .expected = fmt::format("at least {} images with the chessboard found",
                                         calibration_options.min_views),
                 .got = std::to_string(views.size())},
                "too few views to calibrate the mirror" + why);
  }
  MirrorCalibration result = calibrate_unified(views, width, height, calibration_options);
  result.rejected.insert(result.rejected.begin(), undetected.begin(), undetected.end());
  const nlohmann::json inputs = {
      {"images", args.images},
      {"pattern", {{"columns", pattern.columns}, {"rows", pattern.rows}}},
      {"square_mm", args.square_mm},
      {"detections", detections},
      {"rim", rim_json},
      {"huber_px", args.huber_px},
      {"run_time_s", watch.elapsed_s()}};
  const nlohmann::json file = to_json(result, inputs);
  // Everything is computed before the first file is written; each file is atomic.
  std::vector<fs::path> written;
  if (!args.report_dir.empty())
    written = write_mirror_report(result, args.report_dir);
  write_file_atomically(args.output, file.dump(2) + "\n");
  written.insert(written.begin(), args.output);

  const nlohmann::json printed = with_written_files(file, written);
  print_result(options, printed, [&] {
    const UnifiedIntrinsics& in = result.intrinsics;
    const UnifiedIntrinsics& s = result.sigma;
    fmt::print("views: {} used, {} rejected\n", result.views.size(), result.rejected.size());
    for (const RejectedView& r : result.rejected)
      fmt::print("  rejected {}: {}\n", r.name, r.reason);
    fmt::print("reprojection RMS {:.4f} px over {} corners\n", result.rms_px, result.corners);
    fmt::print("xi      {:.6f} ± {:.2g}\n", in.xi, s.xi);
    fmt::print("gamma   {:.3f} ± {:.2g}, {:.3f} ± {:.2g} px\n", in.gamma1_px, s.gamma1_px,
               in.gamma2_px, s.gamma2_px);
    fmt::print("centre  ({:.3f} ± {:.2g}, {:.3f} ± {:.2g}) px\n", in.u0_px, s.u0_px, in.v0_px,
               s.v0_px);
    fmt::print("k1 k2   {:.6g} {:.6g}; p1 p2 {:.6g} {:.6g}\n", in.k1, in.k2, in.p1, in.p2);
    if (!result.covariance_ok)
      fmt::print("warning: {}\n", result.covariance_note);
    fmt::print("wrote {}\n", args.output);
  });
}

}  // namespace

void add_calib_mirror_command(CLI::App& calib, const GlobalOptions& options) {
  auto args = std::make_shared<MirrorArgs>();
  CLI::App* mirror = calib.add_subcommand(
      "mirror",
      "Mirror-camera calibration (unified model) from chessboards seen through the mirror");
  mirror->add_option("images", args->images, "Chessboard images (any format OpenCV reads)")
      ->required();
  mirror->add_option("--pattern", args->pattern, "Inner corners COLUMNSxROWS")
      ->capture_default_str();
  mirror->add_option("--square", args->square_mm, "Chessboard square size in mm")->required();
  mirror->add_option("-o,--output", args->output, "Result JSON (rv.calib.mirror/1)")->required();
  mirror->add_option("--report-dir", args->report_dir,
                     "Existing directory for the convergence report and view table");
  mirror->add_flag("--no-rim", args->no_rim,
                   "Do not look for the mirror rim (start at the image centre)");
  mirror->add_flag("--fix-xi", args->fix_xi,
                   "Hold xi = 1 (an ideal paraboloid seen orthographically)");
  mirror->add_option("--huber", args->huber_px, "Huber loss scale in px (0: plain least squares)");
  mirror->callback([&options, args] { run_mirror(options, *args); });
}

}  // namespace rv::cli
