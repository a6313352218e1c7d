// rview validate …: end-to-end checks against the seed's published numbers.
//   rview validate colorchecker (--photo CHART.exr [--corners FILE] | --simulate DIR)
//                  [--irradiance NAME|FILE.csv] [--reflectances …] [--photographed-reflectances …]
//                  [--camera-response …]
//                  [-o validation.json] [--side-by-side FILE.png]
// The seed's Figure 5 test (issue 7): the 24 patches rendered as diffuse coatings lit by the
// measured illumination, L_k = ρ_k E_k / π, with ρ_k illuminant-weighted (ours) and
// unweighted (the seed's), and with the camera responses refined on the chart (leave-one-out:
// each patch rendered with responses refined on the other 23), compared with the
// photographed chart through the chart's own 3×3 colour model: ΔE*ab per patch and the
// largest. --simulate photographs the virtual rig's at-range chart (Ohta spectra, the
// default world's sky and sun on its face) with the simulated sensor (rv_sim_chart) and
// writes DIR/chart.exr, DIR/irradiance.csv and DIR/corners.json first; its chart's spectra
// (--photographed-reflectances, default the rendered ones) may differ from the spectra the
// render and the refinement use (--reflectances), so that what the responses learn and what
// they are judged on can come from independent measurements of the chart (issue 22, item 16).
// Beside the leave-one-out refinement the table shows the in-sample one (refined on all the
// patches it is then judged on), so the difference out of sample is visible.
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "rv/calib/checker_calibration.hpp"
#include "rv/calib/checker_report.hpp"
#include "rv/calib/checker_validation.hpp"
#include "rv/calib/sensitivity_refinement.hpp"
#include "rv/color/delta_e.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/sim/chart_capture.hpp"
#include "rv/spectral/band.hpp"
#include "rv/spectral/spectral_library.hpp"
#include "rv/spectral/spectrum_csv.hpp"

namespace rv::cli {
namespace {

namespace fs = std::filesystem;

struct ValidateArgs {
  std::string photo;
  std::string corners;
  std::string simulate;
  std::string irradiance;
  std::string reflectances;
  std::string photographed_reflectances;  // --simulate only: the virtual chart's spectra
  std::string camera_response = "nikon-d70";
  std::string output;
  std::string side_by_side;
  bool no_noise = false;
};

nlohmann::json table_json(const calib::ValidationResult& v, const std::vector<std::string>& names) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& p : v.patches) {
    rows.push_back({{"patch", p.index + 1},
                    {"name", names.at(p.index)},
                    {"rendered_Lab", {p.rendered.L, p.rendered.a, p.rendered.b}},
                    {"photographed_Lab", {p.photographed.L, p.photographed.a, p.photographed.b}},
                    {"delta_e_ab", p.de_ab}});
  }
  return {{"largest_delta_e_ab", v.summary.max}, {"largest_patch", v.worst_patch + 1},
          {"mean_delta_e_ab", v.summary.mean},   {"median_delta_e_ab", v.summary.median},
          {"p95_delta_e_ab", v.summary.p95},     {"patches", rows}};
}

void run_colorchecker(const GlobalOptions& options, const ValidateArgs& args) {
  std::vector<spectral::Spectrum> reflectances;
  std::optional<spectral::Spectrum> irradiance;
  image::RadianceImage photo;
  std::optional<calib::ChartCorners> corners;
  nlohmann::json inputs;
  // The photographed chart's own spectra when they differ from the rendered ones (--simulate).
  std::optional<std::vector<spectral::Spectrum>> photographed_chart;
  if (!args.simulate.empty()) {
    fs::create_directories(args.simulate);
    reflectances =
        spectral::load_spectra(args.reflectances.empty() ? "colorchecker-ohta" : args.reflectances);
    const auto photographed_spectra = args.photographed_reflectances.empty()
                                          ? reflectances
                                          : spectral::load_spectra(args.photographed_reflectances);
    irradiance = args.irradiance.empty() ? sim::at_range_chart_irradiance()
                                         : spectral::load_spectrum(args.irradiance);
    sim::ChartCaptureSettings settings;
    settings.reflectances = photographed_spectra;
    if (!args.photographed_reflectances.empty())
      photographed_chart = photographed_spectra;
    settings.irradiance = irradiance->renamed("irradiance_w_m2_nm");
    settings.noise = !args.no_noise;
    settings.sensor.sensitivities = spectral::load_spectra(args.camera_response);
    settings.sensor.sensitivity_reference = args.camera_response;
    const auto capture = sim::simulate_chart_capture(settings);
    photo = capture.image;
    image::write_exr(fs::path(args.simulate) / "chart.exr", photo);
    spectral::write_spectra_csv(fs::path(args.simulate) / "irradiance.csv", {*settings.irradiance});
    nlohmann::json c = {{"schema", calib::kCornersSchema},
                        {"corners_px", capture.truth["corners_px"]}};
    write_file_atomically(fs::path(args.simulate) / "corners.json", c.dump(2) + "\n");
    inputs = {{"simulated", args.simulate},
              {"truth", capture.truth},
              {"photographed_reflectances", photographed_spectra.front().source()}};
  } else {
    if (args.photo.empty())
      throw Error({.field = "--photo", .expected = "a chart EXR, or --simulate DIR"},
                  "no photographed chart");
    if (args.irradiance.empty())
      throw Error({.field = "--irradiance",
                   .expected = "the measured irradiance at the chart (NAME or FILE.csv)"},
                  "no illumination given");
    photo = image::read_exr(args.photo);
    reflectances = spectral::load_spectra(args.reflectances.empty() ? "colorchecker-babelcolor"
                                                                    : args.reflectances);
    irradiance = spectral::load_spectrum(args.irradiance);
    if (!args.corners.empty())
      corners = calib::read_corners_file(args.corners);
    inputs = {{"photo", args.photo}};
  }
  const auto camera = spectral::load_band_set(args.camera_response);
  const auto reference = calib::predict_checker(reflectances, *irradiance, camera);
  const auto cal = calib::calibrate_checker(
      photo, reference, {.corners = corners, .peer = false, .delta_e_fits = false});
  const auto photographed = calib::measured_values(cal.samples);
  const auto& model = cal.fits.at(0).model;

  const auto weighted = calib::render_patches(reflectances, *irradiance, camera,
                                              calib::BandReflectanceFormula::illuminant_weighted);
  const auto seed = calib::render_patches(reflectances, *irradiance, camera,
                                          calib::BandReflectanceFormula::unweighted);
  std::vector<std::array<double, 3>> refined(reflectances.size());
  for (std::size_t p = 0; p < reflectances.size(); ++p) {
    auto others = cal.used;
    others[p] = false;
    refined[p] =
        calib::refine_sensitivities(reflectances, *irradiance, camera, photographed, others)
            .predict(reflectances[p]);
  }
  // In sample: refined on every usable patch and judged on the same ones (for comparison only).
  const auto refined_all =
      calib::refine_sensitivities(reflectances, *irradiance, camera, photographed, cal.used);
  std::vector<std::array<double, 3>> in_sample(reflectances.size());
  for (std::size_t p = 0; p < reflectances.size(); ++p)
    in_sample[p] = refined_all.predict(reflectances[p]);
  const auto v_refined =
      calib::compare_rendered(refined, photographed, model, reference.white, cal.used);
  const auto v_in_sample =
      calib::compare_rendered(in_sample, photographed, model, reference.white, cal.used);
  const auto v_weighted =
      calib::compare_rendered(weighted, photographed, model, reference.white, cal.used);
  const auto v_seed = calib::compare_rendered(seed, photographed, model, reference.white, cal.used);

  inputs["camera_response"] = args.camera_response;
  inputs["reflectances"] = reflectances.front().source();
  inputs["refinement"] = "leave-one-out: each patch rendered with responses refined on the others";
  // The floor no render can pass: the two spectra sets' own colour difference under the
  // illuminant (colourimetry alone, CIE 15:2004, no camera).
  std::optional<calib::ErrorSummary> chart_difference;
  if (photographed_chart) {
    const auto other = calib::predict_checker(*photographed_chart, *irradiance, camera);
    std::vector<double> de;
    for (std::size_t p = 0; p < other.lab.size(); ++p)
      de.push_back(color::delta_e_cie76(other.lab[p], reference.lab[p]));
    chart_difference = calib::summarise(de);
  }
  nlohmann::json result = {
      {"schema", "rv.validate.colorchecker/1"},
      {"inputs", inputs},
      {"colour_model", calib::to_json(cal.fits.at(0))},
      {"renders",
       {{"refined_responses_weighted", table_json(v_refined, reference.names)},
        {"refined_responses_weighted_in_sample", table_json(v_in_sample, reference.names)},
        {"catalogue_responses_weighted", table_json(v_weighted, reference.names)},
        {"catalogue_responses_unweighted_seed", table_json(v_seed, reference.names)}}},
      {"chart_spectra_difference",
       chart_difference ? nlohmann::json{{"largest_delta_e_ab", chart_difference->max},
                                         {"mean_delta_e_ab", chart_difference->mean}}
                        : nlohmann::json(nullptr)},
      {"seed_largest_delta_e_ab", 10.2},
      {"target_largest_delta_e_ab", 2.0},
      {"passed", v_refined.summary.max < 2.0},
      {"warnings", cal.warnings}};
  std::vector<std::string> files;
  if (!args.side_by_side.empty()) {
    calib::write_side_by_side(args.side_by_side, v_refined, reference.white);
    files.push_back(args.side_by_side);
  }
  if (!args.output.empty()) {
    write_file_atomically(args.output, result.dump(2) + "\n");
    files.push_back(args.output);
  }
  result["files"] = files;
  print_result(options, result, [&] {
    fmt::print(
        "rendered vs photographed ColorChecker, ΔE*ab (target: largest < 2; the seed published "
        "10.2\n"
        "for its own photograph and camera; its formula on this chart is the \"(seed)\" row)\n");
    fmt::print("{:<44} {:>8} {:>8} {:>8}\n", "render", "largest", "patch", "mean");
    const auto row = [](const char* name, const calib::ValidationResult& v) {
      fmt::print("{:<44} {:>8.3f} {:>8} {:>8.3f}\n", name, v.summary.max, v.worst_patch + 1,
                 v.summary.mean);
    };
    row("refined responses, weighted (ours)", v_refined);
    row("  the same refined in sample (all patches)", v_in_sample);
    row("catalogue responses, weighted", v_weighted);
    row("catalogue responses, unweighted (seed)", v_seed);
    if (chart_difference)
      fmt::print("{:<44} {:>8.3f} {:>8} {:>8.3f}\n", "photographed vs rendered spectra (no camera)",
                 chart_difference->max, "", chart_difference->mean);
    fmt::print("{}\n", v_refined.summary.max < 2.0 ? "PASS" : "FAIL");
    for (const auto& f : files)
      fmt::print("wrote {}\n", f);
  });
  // The files are written either way (they say why it failed); the exit status says it.
  if (!(v_refined.summary.max < 2.0))
    throw Error({.field = "largest ΔE*ab",
                 .expected = "below 2",
                 .got = std::to_string(v_refined.summary.max)},
                "validate colorchecker: failed (see the table above)");
}

}  // namespace

void add_validate_commands(CLI::App& app, const GlobalOptions& options) {
  CLI::App* validate =
      app.add_subcommand("validate", "End-to-end validation against the seed's published checks");
  validate->require_subcommand(1);
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* cc = validate->add_subcommand(
      "colorchecker",
      "Seed Figure 5: rendered vs photographed ColorChecker, ΔE*ab per patch and the largest");
  auto* photo =
      cc->add_option("--photo", args->photo, "Photographed chart: calibrated band-radiance EXR");
  auto* simulate = cc->add_option("--simulate", args->simulate,
                                  "Photograph the virtual rig's at-range chart into DIR first");
  photo->excludes(simulate);
  cc->add_option("--corners", args->corners, "Corner sidecar for --photo (else mcc detection)")
      ->needs(photo);
  cc->add_option("--irradiance", args->irradiance,
                 "Measured irradiance at the chart, W m-2 nm-1 (NAME or FILE.csv)");
  cc->add_option(
      "--reflectances", args->reflectances,
      "Patch reflectances the render uses (default: Ohta for --simulate, else BabelColor)");
  cc->add_option("--photographed-reflectances", args->photographed_reflectances,
                 "With --simulate: the virtual chart's own spectra (default: --reflectances), "
                 "e.g. photographed Ohta, rendered BabelColor")
      ->needs(simulate);
  cc->add_option("--camera-response", args->camera_response,
                 "Camera responses (catalogue name or CSV)")
      ->capture_default_str();
  cc->add_option("-o,--output", args->output, "Validation JSON");
  cc->add_option("--side-by-side", args->side_by_side,
                 "PNG: each patch rendered (left) and photographed (right)");
  cc->add_flag("--no-noise", args->no_noise, "With --simulate: expected electrons, no sensor noise")
      ->needs(simulate);
  cc->callback([&options, args, photo, simulate] {
    if (photo->count() == 0 && simulate->count() == 0)
      throw CLI::RequiredError("--photo or --simulate");
    run_colorchecker(options, *args);
  });
  add_render_validation_commands(*validate, options);
}

}  // namespace rv::cli
