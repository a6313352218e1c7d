// rview calib checker IMAGE.exr [--calib RADIOMETRIC.json] [--corners FILE]
//                    [--illuminant d65|a|NAME|FILE.csv] [--camera-response NAME|FILE.csv]
//                    [--reflectances NAME|FILE.csv] -o colour.json [--report-dir DIR]
// Colour calibration with the ColorChecker (issue 7). IMAGE is calibrated band radiance as
// `rview apply-calib` writes it (bands R, G1, G2, B, averaged G) or any radiance EXR with
// bands R, G, B (e.g. `rview validate colorchecker --simulate`); linear data, never a
// preview. The chart is found by OpenCV's mcc detector unless --corners gives it. Result
// format: docs/formats/colour-calibration.md; models: docs/reference/colour-calibration.md.
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "rv/calib/checker_calibration.hpp"
#include "rv/calib/checker_report.hpp"
#include "rv/calib/sensitivity_refinement.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/build_info.hpp"
#include "rv/core/error.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/image/sidecar.hpp"
#include "rv/report/stopwatch.hpp"
#include "rv/spectral/band.hpp"
#include "rv/spectral/spectral_library.hpp"
#include "rv/spectral/spectrum_csv.hpp"

namespace rv::cli {
namespace {

struct CheckerArgs {
  std::string image;
  std::string calib;
  std::string corners;
  std::string illuminant = "d65";
  std::string camera_response;
  std::string reflectances = "colorchecker-babelcolor";
  std::string output;
  std::string report_dir;
  std::string refined_responses;  // CSV of the refined responses, when asked for
  bool no_peer = false;
};

// The camera response a radiometric calibration names (its inputs.camera_response).
std::string calibration_camera_response(const std::string& path) {
  const nlohmann::json doc = image::read_json_file(path);  // names the file, and line:column
  if (!doc.is_object() || doc.value("schema", "") != "rv.calib.radiometric/1") {
    throw Error({.file = path, .field = "schema", .expected = "rv.calib.radiometric/1"},
                "not a radiometric calibration");
  }
  const auto inputs = doc.value("inputs", nlohmann::json::object());
  return inputs.is_object() ? inputs.value("camera_response", "") : "";
}

nlohmann::json refinement_json(const calib::SensitivityRefinement& r) {
  return {
      {"model",
       "r'_k(λ) = r_k(λ − δ_k) exp(Σ b_kj P_j((λ − 580)/200)), predicted = a_k ∫ρ E r'_k/(π ∫r_k)"},
      {"scale", r.scale},
      {"shift_nm", r.shift_nm},
      {"perturbation_legendre_1_3", r.perturbation},
      {"rms_relative_residual_before", r.rms_rel_before},
      {"rms_relative_residual_after", r.rms_rel_after},
      {"iterations", r.iterations}};
}

void run_checker(const GlobalOptions& options, const CheckerArgs& args) {
  require_report_dir(args.report_dir);
  const report::Stopwatch watch;
  std::string response = args.camera_response;
  if (!args.calib.empty()) {
    const std::string from_calib = calibration_camera_response(args.calib);
    if (response.empty())
      response = from_calib;
  }
  if (response.empty())
    response = "nikon-d70";
  const auto image = image::read_exr(args.image);
  const auto reflectances = spectral::load_spectra(args.reflectances);
  const auto illuminant = spectral::load_spectrum(args.illuminant);
  const auto camera = spectral::load_band_set(response);
  const auto reference = calib::predict_checker(reflectances, illuminant, camera);

  calib::CheckerOptions checker_options;
  checker_options.peer = !args.no_peer;
  if (!args.corners.empty())
    checker_options.corners = calib::read_corners_file(args.corners);
  const auto calibration = calib::calibrate_checker(image, reference, checker_options);

  nlohmann::json result = calib::to_json(calibration);
  std::optional<calib::SensitivityRefinement> refinement;
  try {
    refinement =
        calib::refine_sensitivities(reflectances, illuminant, camera,
                                    calib::measured_values(calibration.samples), calibration.used);
    result["sensitivity_refinement"] = refinement_json(*refinement);
  } catch (const Error& e) {
    // Asked for the refined responses, the user gets an error rather than a missing file.
    if (!args.refined_responses.empty())
      throw;
    result["sensitivity_refinement"] = nullptr;
    result["warnings"].push_back(std::string("no sensitivity refinement: ") + e.description());
  }
  result["inputs"] = {
      {"image", args.image},
      {"calibration", args.calib.empty() ? nlohmann::json(nullptr) : nlohmann::json(args.calib)},
      {"corners", args.corners.empty() ? nlohmann::json(nullptr) : nlohmann::json(args.corners)},
      {"illuminant", args.illuminant},
      {"camera_response", response},
      {"reflectances", args.reflectances},
      {"observer", "CIE 1931 2°"},
      {"image_unit", image.bands().front().unit}};
  result["software"] = std::string(build_info::version) + " (" + build_info::git_describe + ")";
  result["run_time_s"] = watch.elapsed_s();

  std::vector<std::filesystem::path> written;
  if (!args.refined_responses.empty()) {
    spectral::write_spectra_csv(args.refined_responses, refinement->refined_responses());
    written.push_back(args.refined_responses);
  }
  if (!args.report_dir.empty())
    for (const auto& p : calib::write_checker_report(calibration, image, args.report_dir))
      written.push_back(p);
  write_file_atomically(args.output, result.dump(2) + "\n");
  written.insert(written.begin(), args.output);
  const nlohmann::json printed = with_written_files(result, written);

  print_result(options, printed, [&] {
    fmt::print("chart: {} ({} of 24 patches usable)\n", calibration.corners.source,
               std::count(calibration.used.begin(), calibration.used.end(), true));
    fmt::print("{:<36} {:>9} {:>9} {:>9} {:>9} {:>9}\n", "model", "mean dE00", "p95 dE00",
               "max dE00", "max dEab", "LOO mean");
    for (const auto& f : calibration.fits) {
      fmt::print("{:<36} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f}{}\n",
                 calib::to_string(f.options.kind) + "/" + calib::to_string(f.options.objective),
                 f.train_00.mean, f.train_00.p95, f.train_00.max, f.train_ab.max, f.loo_00.mean,
                 f.exposure_invariant ? "" : "  (exposure-dependent)");
    }
    if (calibration.peer) {
      const auto& p = *calibration.peer;
      fmt::print("{:<36} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f}\n", p.name, p.train_00.mean,
                 p.train_00.p95, p.train_00.max, p.train_ab.max, p.loo_00.mean);
    }
    for (const auto& w : calibration.warnings)
      fmt::print("warning: {}\n", w);
    for (const auto& f : calibration.fits) {
      for (const auto& w : f.warnings)
        fmt::print("warning ({}): {}\n", calib::to_string(f.options.kind), w);
    }
    for (const auto& p : written)
      fmt::print("wrote {}\n", p.string());
  });
}

}  // namespace

void add_calib_checker_command(CLI::App& calib, const GlobalOptions& options) {
  auto args = std::make_shared<CheckerArgs>();
  CLI::App* checker = calib.add_subcommand(
      "checker",
      "ColorChecker colour calibration: camera band → XYZ fits, ΔE tables, OpenCV ccm peer");
  checker
      ->add_option("image", args->image,
                   "Calibrated band-radiance EXR (apply-calib: R,G1,G2,B; or R,G,B)")
      ->required();
  checker->add_option("--calib", args->calib,
                      "Radiometric calibration JSON (names the camera response)");
  checker->add_option("--corners", args->corners,
                      "Corner sidecar JSON (rv.chart.corners/1) instead of detection");
  checker
      ->add_option("--illuminant", args->illuminant,
                   "Illuminant at the chart: d65, a, a catalogue name or FILE.csv")
      ->capture_default_str();
  checker->add_option(
      "--camera-response", args->camera_response,
      "Camera responses: catalogue name or CSV (default: the calibration's, else nikon-d70)");
  checker
      ->add_option("--reflectances", args->reflectances,
                   "Patch reflectances (24): catalogue name or CSV")
      ->capture_default_str();
  checker->add_option("-o,--output", args->output, "Result JSON (rv.calib.colour/1)")->required();
  checker->add_option("--report-dir", args->report_dir,
                      "Existing directory for the overlay PNG and the CSV table");
  checker->add_option("--refined-responses", args->refined_responses,
                      "Write the responses refined on the chart as CSV (for calib sphere "
                      "--camera-response)");
  checker->add_flag("--no-peer", args->no_peer, "Skip the OpenCV ccm comparison");
  checker->callback([&options, args] { run_checker(options, *args); });
}

}  // namespace rv::cli

// OpenCV 4.6's mcc detector leaves a few cv::fastMalloc blocks allocated at exit (seen with
// LeakSanitizer; the stacks end inside libopencv_core without frame pointers). LeakSanitizer
// reads this hook in ASan builds only; elsewhere it is never called.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libopencv_core.so\n";
}
