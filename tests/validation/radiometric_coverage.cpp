// Validation of the sphere fit's uncertainties against the virtual rig (issue 6): over many
// seeded trials at the default noise, how often the reported 1σ covers the truth. A
// calibrated Gaussian σ covers it in 68.3 % of trials; the issue asks for 60–75 %. Each trial
// simulates a fresh sensor (new PRNU pattern, new shutter errors, new noise) with the
// virtual rig's sensor simulator (host/sim/sensor), which the fit never sees.
//
//   rv_validate_radiometric OUT_DIR [TRIALS]      (default 40)
// Writes OUT_DIR/radiometric-coverage.json (summary and every estimate), .csv (one row per
// estimate), .png (Q–Q plot of |z| against a calibrated σ), and the error-against-run-time report
// OUT_DIR/radiometric-convergence.{json,csv,png} (rms responsivity error against fit time as
// frames per step grow). Exit status 0 when the responsivity's 1σ coverage is in 60–75 %.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/calib/sphere_fit.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/report/convergence_report.hpp"
#include "rv/report/line_plot.hpp"
#include "rv/report/stopwatch.hpp"
#include "rv/sim/sensor_response.hpp"
#include "sphere_sim.hpp"

namespace {

namespace fs = std::filesystem;
using rv::calib::SphereFitResult;

struct Sample {
  int trial = 0;
  std::string parameter{};  // "responsivity.r", "shutter[0.001]", "black.g"
  std::string family{};     // "responsivity", "shutter", "black level"
  double truth = 0, value = 0, sigma = 0;
  double z() const { return (value - truth) / sigma; }
};

double gauge_exposure(const SphereFitResult& r) {
  for (const auto& s : r.shutter)
    if (s.ratio.note.rfind("gauge", 0) == 0)
      return s.nominal_s;
  throw rv::Error({.field = "shutter_table", .expected = "a gauge speed"},
                  "fit result without a gauge");
}

// One trial: its estimates against the truth in the fit's gauge.
std::vector<Sample> run_trial(int trial, const rv::test::SphereSimSetup& base, double& fit_time_s) {
  rv::test::SphereSimSetup setup = base;
  setup.seed = static_cast<std::uint64_t>(trial) * 7919U + 3U;
  const auto sim = rv::test::simulate_sphere_series(
      setup, rv::test::test_sensor(static_cast<std::uint64_t>(trial) + 500U));
  const rv::report::Stopwatch clock;
  const SphereFitResult r = rv::calib::fit_sphere(sim.frames, sim.band_radiance, {.block_px = 8});
  fit_time_s = clock.elapsed_s();
  const double g = rv::test::gauge_ratio(sim, gauge_exposure(r));
  std::vector<Sample> out;
  for (std::size_t c = 0; c < 3; ++c) {
    const auto& ch = r.channels[c];
    out.push_back({trial, "responsivity." + ch.channel, "responsivity",
                   sim.responsivity_true[c] * g, ch.responsivity.value.value(),
                   ch.responsivity.sigma});
    out.push_back({trial, "black." + ch.channel, "black level", sim.params.black_level_dn,
                   ch.black_level_dn.value.value(), ch.black_level_dn.sigma});
  }
  for (std::size_t k = 0; k < r.shutter.size(); ++k) {
    const auto& s = r.shutter[k];
    if (s.ratio.note.rfind("gauge", 0) == 0 || !s.ratio.value)
      continue;
    out.push_back({trial, "shutter[" + std::to_string(s.nominal_s) + "]", "shutter",
                   sim.actual_over_nominal[k] / g, *s.ratio.value, s.ratio.sigma});
  }
  for (const Sample& s : out)
    if (!std::isfinite(s.value) || !(s.sigma > 0.0) || !std::isfinite(s.sigma))
      throw rv::Error({.field = s.parameter, .expected = "a finite value with σ > 0"},
                      "trial " + std::to_string(trial) + ": estimate without a usable uncertainty");
  return out;
}

nlohmann::json family_summary(const std::vector<Sample>& samples, const std::string& family) {
  std::size_t n = 0, in1 = 0, in2 = 0;
  double z2 = 0, rel2 = 0, rel_max = 0;
  for (const Sample& s : samples) {
    if (s.family != family)
      continue;
    ++n;
    const double z = std::abs(s.z());
    in1 += z <= 1.0 ? 1U : 0U;
    in2 += z <= 2.0 ? 1U : 0U;
    z2 += z * z;
    const double rel = std::abs(s.value / s.truth - 1.0);
    rel2 += rel * rel;
    rel_max = std::max(rel_max, rel);
  }
  const double dn = static_cast<double>(n);
  const double p = static_cast<double>(in1) / dn;
  return {{"estimates", n},
          {"coverage_1sigma", p},
          {"coverage_1sigma_standard_error", std::sqrt(0.683 * 0.317 / dn)},
          {"coverage_2sigma", static_cast<double>(in2) / dn},
          {"rms_z", std::sqrt(z2 / dn)},
          {"rms_relative_error", std::sqrt(rel2 / dn)},
          {"max_relative_error", rel_max}};
}

// Inverse of the half-normal CDF P(|Z| <= q) = erf(q / √2), by bisection (monotone).
double half_normal_quantile(double p) {
  double lo = 0.0, hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::erf(mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Calibration plot: the sorted |z| of each family against the half-normal quantiles a
// calibrated σ would give (Q–Q). On the diagonal: σ right; above: σ too small; below: too
// large.
void write_coverage_plot(const fs::path& path, const std::vector<Sample>& samples) {
  std::vector<rv::report::Series> series;
  double largest = 0.0;
  for (const std::string family : {"responsivity", "shutter", "black level"}) {
    std::vector<double> z;
    for (const Sample& e : samples)
      if (e.family == family)
        z.push_back(std::abs(e.z()));
    std::sort(z.begin(), z.end());
    rv::report::Series s{.name = family};
    for (std::size_t i = 0; i < z.size(); ++i) {
      s.x.push_back(
          half_normal_quantile((static_cast<double>(i) + 0.5) / static_cast<double>(z.size())));
      s.y.push_back(z[i]);
      largest = std::max({largest, s.x.back(), z[i]});
    }
    series.push_back(std::move(s));
  }
  series.push_back({.name = "calibrated sigma", .x = {0.0, largest}, .y = {0.0, largest}});
  rv::report::write_line_plot_png(
      path,
      {.title = "Sphere fit uncertainty calibration (virtual rig), Q-Q of |z|",
       .x_label = "half-normal quantile",
       .y_label = "sorted |estimate - truth| / sigma"},
      series);
}

// Error against run time: the rms relative responsivity error over `trials` trials as the
// series grows (frames per exposure step), against the mean fit time.
void write_convergence(const fs::path& stem, const rv::test::SphereSimSetup& base, int trials) {
  rv::report::ConvergenceReport report{.tool = "rv_validate_radiometric (sphere fit)",
                                       .error_measure = "rms relative responsivity error vs truth",
                                       .parameter_name = "frames per step"};
  for (const int frames : {1, 2, 4}) {
    rv::test::SphereSimSetup setup = base;
    setup.frames_per_step = frames;
    double rel2 = 0, time_s = 0;
    int n = 0;
    for (int t = 1; t <= trials; ++t) {
      double fit_s = 0;
      for (const Sample& s : run_trial(t, setup, fit_s))
        if (s.family == "responsivity") {
          rel2 += std::pow(s.value / s.truth - 1.0, 2);
          ++n;
        }
      time_s += fit_s;
    }
    report.points.push_back({.setting = std::to_string(frames) + " frames per step",
                             .parameter = static_cast<double>(frames),
                             .error = std::sqrt(rel2 / static_cast<double>(n)),
                             .run_time_s = time_s / static_cast<double>(trials)});
  }
  report.extra = {{"trials_per_point", trials}, {"sensor", "96 x 64, rv::test::test_sensor"}};
  rv::report::write_convergence_report(report, stem);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2 || argc > 3) {
      std::cerr << "usage: rv_validate_radiometric OUT_DIR [TRIALS]\n";
      return 2;
    }
    const fs::path out = argv[1];
    const int trials = argc == 3 ? std::stoi(argv[2]) : 40;
    if (trials < 5)
      throw rv::Error({.field = "TRIALS", .expected = ">= 5"}, "too few trials for a coverage");
    fs::create_directories(out);
    const rv::test::SphereSimSetup
        setup;  // the defaults: 96 x 64, 3 settings x 5 speeds x 2 frames
    std::vector<Sample> samples;
    nlohmann::json per_trial = nlohmann::json::array();
    double total_fit_s = 0;
    for (int t = 1; t <= trials; ++t) {
      double fit_s = 0;
      const auto s = run_trial(t, setup, fit_s);
      total_fit_s += fit_s;
      samples.insert(samples.end(), s.begin(), s.end());
      per_trial.push_back({{"trial", t}, {"fit_time_s", fit_s}});
    }
    nlohmann::json families = nlohmann::json::object();
    for (const std::string f : {"responsivity", "shutter", "black level"})
      families[f] = family_summary(samples, f);
    const double coverage = families["responsivity"]["coverage_1sigma"].get<double>();
    const bool pass = coverage >= 0.60 && coverage <= 0.75;
    nlohmann::json estimates = nlohmann::json::array();
    std::string csv = "trial,parameter,family,truth,value,sigma,z,relative_error\n";
    for (const Sample& s : samples) {
      estimates.push_back({{"trial", s.trial},
                           {"parameter", s.parameter},
                           {"truth", s.truth},
                           {"value", s.value},
                           {"sigma", s.sigma},
                           {"z", s.z()}});
      char line[256];
      std::snprintf(line, sizeof line, "%d,%s,%s,%.17g,%.17g,%.17g,%.6f,%.6g\n", s.trial,
                    s.parameter.c_str(), s.family.c_str(), s.truth, s.value, s.sigma, s.z(),
                    s.value / s.truth - 1.0);
      csv += line;
    }
    const nlohmann::json result = {
        {"schema", "rv.validation.radiometric-coverage/1"},
        {"trials", trials},
        {"setup",
         {{"width", setup.width},
          {"height", setup.height},
          {"settings", setup.settings},
          {"exposures_s", setup.exposures_s},
          {"frames_per_step", setup.frames_per_step},
          {"noise",
           "virtual-rig default: shot, read, PRNU 0.8 %, 0.5 % shutter errors, dark current"}}},
        {"target_coverage_1sigma", {0.60, 0.75}},
        {"families", families},
        {"mean_fit_time_s", total_fit_s / trials},
        {"pass", pass},
        {"per_trial", per_trial},
        {"estimates", estimates}};
    write_coverage_plot(out / "radiometric-coverage.png", samples);
    rv::write_file_atomically(out / "radiometric-coverage.csv", csv);
    rv::write_file_atomically(out / "radiometric-coverage.json", result.dump(2) + "\n");
    write_convergence(out / "radiometric-convergence", setup, std::min(trials, 10));
    for (const auto& [name, f] : families.items())
      std::printf(
          "%-13s 1σ coverage %5.1f %% (±%.1f %%), 2σ %5.1f %%, rms z %.2f, rms error %.3g %% over "
          "%d estimates\n",
          name.c_str(), 100 * f["coverage_1sigma"].get<double>(),
          100 * f["coverage_1sigma_standard_error"].get<double>(),
          100 * f["coverage_2sigma"].get<double>(), f["rms_z"].get<double>(),
          100 * f["rms_relative_error"].get<double>(), f["estimates"].get<int>());
    std::printf("responsivity 1σ coverage %.1f %% (target 60–75 %%): %s; wrote %s\n",
                100 * coverage, pass ? "PASS" : "FAIL",
                (out / "radiometric-coverage.json").c_str());
    return pass ? 0 : 1;
  } catch (const std::exception& error) {
    std::cerr << "rv_validate_radiometric: " << error.what() << '\n';
    return 1;
  }
}
