#include "spectral_convergence.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/report/convergence_report.hpp"
#include "rv/report/stopwatch.hpp"
#include "rv/spectral/band.hpp"
#include "rv/spectral/band_average.hpp"
#include "rv/spectral/spectral_library.hpp"

namespace rv::cli {
namespace {

struct ConvergenceArgs {
  std::string spectrum = "colorchecker-babelcolor";
  std::string bands = "nikon-d70";
  std::string illuminant = "d65";
  std::vector<double> steps_nm{20, 10, 5, 2, 1, 0.5, 0.25, 0.1};
  std::string output_stem = "spectral-convergence";
  int repeats = 3;
};

void run(const ConvergenceArgs& args, const GlobalOptions& options) {
  const auto spectra = spectral::load_spectra(args.spectrum);
  const auto band_set = spectral::load_band_set(args.bands);
  const auto illuminant = spectral::load_spectrum(args.illuminant);
  const spectral::BandAverageOptions average_options{.illuminant = &illuminant};

  std::vector<double> exact;
  const double exact_time_s = report::time_best_of(args.repeats, [&] {
    exact.clear();
    for (const auto& s : spectra) {
      for (const auto& band : band_set.bands) {
        exact.push_back(spectral::band_average(s, band, average_options).value);
      }
    }
  });

  report::ConvergenceReport convergence{
      .tool = "rview spectrum convergence",
      .error_measure = "max relative error of band averages vs the exact integral",
      .parameter_name = "sampling step nm",
      .points = {},
      .extra = {{"spectrum", args.spectrum},
                {"bands", args.bands},
                {"illuminant", args.illuminant},
                {"band_averages", exact.size()},
                {"exact_method", {{"run_time_s", exact_time_s}, {"error", 0.0}}}}};
  for (const double step : args.steps_nm) {
    std::vector<double> sampled;
    const double time_s = report::time_best_of(args.repeats, [&] {
      sampled.clear();
      for (const auto& s : spectra) {
        for (const auto& band : band_set.bands) {
          sampled.push_back(spectral::band_average_sampled(s, band, average_options, step));
        }
      }
    });
    double worst = 0.0;
    for (std::size_t i = 0; i < exact.size(); ++i) {
      worst = std::max(worst, std::abs(sampled[i] / exact[i] - 1.0));
    }
    std::ostringstream label;
    label << step << " nm";
    convergence.points.push_back({label.str(), step, worst, time_s});
  }
  const auto files =
      report::write_convergence_report(convergence, std::filesystem::path(args.output_stem));

  nlohmann::json result = report::to_json(convergence);
  result["files"] = {
      {"json", files.json.string()}, {"csv", files.csv.string()}, {"png", files.png.string()}};
  print_result(options, result, [&] {
    std::cout << "exact piecewise-linear integral: " << exact.size() << " band averages in "
              << std::setprecision(3) << exact_time_s * 1e3 << " ms\n";
    std::cout << std::setw(10) << "step nm" << std::setw(16) << "max rel error" << std::setw(14)
              << "time ms" << '\n';
    for (const auto& p : convergence.points) {
      std::cout << std::setw(10) << p.parameter << std::setw(16) << std::setprecision(3) << p.error
                << std::setw(14) << p.run_time_s * 1e3 << '\n';
    }
    std::cout << "wrote " << files.json.string() << ", " << files.csv.string() << ", "
              << files.png.string() << '\n';
  });
}

}  // namespace

void add_spectral_convergence_command(CLI::App& spectrum, const GlobalOptions& options) {
  auto args = std::make_shared<ConvergenceArgs>();
  auto* command = spectrum.add_subcommand(
      "convergence", "Error of fixed-step sampled band averaging against run time");
  command->add_option("--spectrum", args->spectrum, "Spectra to average")->capture_default_str();
  command->add_option("--bands", args->bands, "Band set")->capture_default_str();
  command->add_option("--illuminant", args->illuminant, "Illuminant weight")->capture_default_str();
  command->add_option("--steps-nm", args->steps_nm, "Sampling steps to measure")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("-o,--output", args->output_stem,
                   "Output stem: writes STEM.json, STEM.csv, STEM.png")
      ->capture_default_str();
  command->add_option("--repeats", args->repeats, "Timing repeats (best of)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  command->callback([args, &options] { run(*args, options); });
}

}  // namespace rv::cli
