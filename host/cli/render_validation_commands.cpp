// rview validate furnace [--samples N] [-o FILE.json] [--json]
// rview validate thermal [--samples N] [-o FILE.json] [--json]
// rview validate error-estimate [--seeds N] [--spp N,N] [-o DIR] [--json]
// Issue 10: the renderer's built-in validations (rv/render/validation.hpp): the seed's
// section 2.5 furnace and a Table 1 analogue, printed as tables; exit status 1 on failure.
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>

#include "cli_support.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/render/validation.hpp"
#include "rv/report/line_plot.hpp"

namespace rv::cli {
namespace {
struct ValidationArgs {
  std::size_t samples = 0;
  std::string output;
};

template <typename Validation>
void report(const GlobalOptions& options, const ValidationArgs& a, const Validation& v,
            const std::string& name) {
  const nlohmann::json j = v.to_json();
  if (!a.output.empty())
    write_file_atomically(a.output, j.dump(2) + "\n");
  print_result(options, j, [&] {
    fmt::print("{}", v.to_table());
    if (!a.output.empty())
      fmt::print("wrote {}\n", a.output);
  });
  if (!v.passed)
    throw Error("validate " + name + ": failed (see the table above)");
}
struct ErrorEstimateArgs {
  std::size_t seeds = 8;
  std::vector<std::size_t> spp{8, 32};
  std::string output;
};

// DIR/error-estimate.json, .csv and .png: predicted against measured, log–log, one series per
// scene, with the line of equality and the ±tolerance band.
void write_error_estimate(const std::filesystem::path& dir, const render::ErrorCalibration& v) {
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "error-estimate.json", v.to_json().dump(2) + "\n");
  write_file_atomically(dir / "error-estimate.csv", v.to_csv());
  std::vector<report::Series> series;
  double lo = 1e300, hi = 0;
  for (const auto& r : v.rows) {
    auto it = std::find_if(series.begin(), series.end(),
                           [&](const auto& s) { return s.name == r.scene; });
    if (it == series.end())
      it = series.insert(series.end(), report::Series{.name = r.scene});
    it->x.push_back(r.measured);
    it->y.push_back(r.predicted);
    it->point_labels.push_back(std::to_string(r.spp) + " spp");
    lo = std::min({lo, r.measured, r.predicted});
    hi = std::max({hi, r.measured, r.predicted});
  }
  // The plot's font is ASCII only; the points in order of the measured error, one line.
  report::Series before{.name = "s^2/n (samples taken as independent)"};
  auto rows = v.rows;
  std::sort(rows.begin(), rows.end(),
            [](const auto& a, const auto& b) { return a.measured < b.measured; });
  for (const auto& r : rows) {
    before.x.push_back(r.measured);
    before.y.push_back(r.independent_predicted);
    hi = std::max(hi, r.independent_predicted);
  }
  series.push_back(std::move(before));
  lo *= 0.7, hi *= 1.4;
  series.push_back({.name = "predicted = measured", .x = {lo, hi}, .y = {lo, hi}});
  series.push_back({.name = "+" + std::to_string(int(100 * v.tolerance)) + " %",
                    .x = {lo, hi},
                    .y = {lo * (1 + v.tolerance), hi * (1 + v.tolerance)}});
  series.push_back({.name = "-" + std::to_string(int(100 * v.tolerance)) + " %",
                    .x = {lo, hi},
                    .y = {lo * (1 - v.tolerance), hi * (1 - v.tolerance)}});
  report::write_line_plot_png(
      dir / "error-estimate.png",
      {.title = "rview render: stated relative error against the seeds' scatter",
       .x_label = "measured (independent seeds)",
       .y_label = "predicted (two stratified halves)",
       .log_x = true,
       .log_y = true},
      series);
}
}  // namespace

void add_render_validation_commands(CLI::App& validate, const GlobalOptions& options) {
  auto furnace = std::make_shared<ValidationArgs>();
  CLI::App* f = validate.add_subcommand("furnace",
                                        "Seed §2.5: a diffuse cube in a uniform field renders R·B");
  f->add_option("--samples", furnace->samples, "Monte Carlo samples per view (default 200000)")
      ->check(CLI::Range(100, 100'000'000));
  f->add_option("-o,--output", furnace->output, "Write the validation JSON here");
  f->callback([&options, furnace] {
    render::FurnaceOptions o;
    if (furnace->samples > 0)
      o.samples = furnace->samples;
    report(options, *furnace, render::validate_furnace(o), "furnace");
  });
  auto thermal = std::make_shared<ValidationArgs>();
  CLI::App* t = validate.add_subcommand("thermal",
                                        "Seed Table 1 analogue: apparent temperatures of diffuse "
                                        "and specular coatings under a cold sky");
  t->add_option("--samples", thermal->samples, "Monte Carlo samples per view (default 20000)")
      ->check(CLI::Range(100, 100'000'000));
  t->add_option("-o,--output", thermal->output, "Write the validation JSON here");
  t->callback([&options, thermal] {
    render::ThermalOptions o;
    if (thermal->samples > 0)
      o.samples = thermal->samples;
    report(options, *thermal, render::validate_thermal(o), "thermal");
  });
  auto estimate = std::make_shared<ErrorEstimateArgs>();
  CLI::App* e = validate.add_subcommand(
      "error-estimate",
      "Issue 21: the render's stated error against the scatter of independent seeds (four scenes)");
  e->add_option("--seeds", estimate->seeds,
                "Independent renders per scene and sample count (default 8)")
      ->check(CLI::Range(3, 1000));
  e->add_option("--spp", estimate->spp, "Sample counts (default 8,32)")
      ->delimiter(',')
      ->check(CLI::Range(4, 1 << 16));
  e->add_option("-o,--output", estimate->output,
                "Write error-estimate.json, .csv and .png into this folder");
  e->callback([&options, estimate] {
    render::ErrorCalibrationOptions o;
    o.seeds = estimate->seeds;
    o.spp = estimate->spp;
    const render::ErrorCalibration v = render::validate_error_estimate(o);
    if (!estimate->output.empty())
      write_error_estimate(estimate->output, v);
    print_result(options, v.to_json(), [&] {
      fmt::print("{}", v.to_table());
      if (!estimate->output.empty())
        fmt::print("wrote {}/error-estimate.json, .csv, .png\n", estimate->output);
    });
    if (!v.passed)
      throw Error("validate error-estimate: failed (see the table above)");
  });
}

}  // namespace rv::cli
