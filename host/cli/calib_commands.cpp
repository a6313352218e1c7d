// rview calib …: calibration fits (issue 6). First subcommand:
//   rview calib ptc (--series DIR | --stats FILE.csv) -o ptc.json [--report-dir DIR]
//                   [--constant-irradiance]
// EMVA 1288 photon transfer per CFA channel (docs/reference/photon-transfer.md). --series
// reads raw files (DIR/raw/ if it exists, else DIR): names starting with "dark" are dark
// frames, the others flat-field frames; in name order (numbers compared as numbers),
// consecutive frames of the same recorded exposure time form pairs. --stats reads
// precomputed statistics (docs/formats/ptc-statistics.md).
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "rv/calib/ptc_analysis.hpp"
#include "rv/calib/ptc_csv.hpp"
#include "rv/calib/ptc_report.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/raw/isolated_decode.hpp"
#include "rv/raw/raw_series.hpp"
#include "rv/report/stopwatch.hpp"

namespace rv::cli {
namespace {

namespace fs = std::filesystem;

struct PtcArgs {
  std::string series;
  std::string stats;
  std::string output;
  std::string report_dir;
  bool constant_irradiance = false;
};

struct SeriesInput {
  std::vector<calib::PairRecord> bright, dark;
  nlohmann::json inputs;
};

SeriesInput read_series(const fs::path& dir) {
  if (!fs::is_directory(dir))
    throw Error({.file = dir.string(),
                 .field = "--series",
                 .expected = "a directory of raw files",
                 .got = "none"},
                "series directory does not exist");
  const fs::path raw_dir = raw::raw_series_folder(dir);
  std::vector<std::string> names;
  for (const fs::path& file : raw::list_raw_series(dir))
    names.push_back(file.filename().string());
  SeriesInput in;
  in.inputs = {{"series", dir.string()}, {"raw_dir", raw_dir.string()}, {"files", names.size()}};
  if (names.empty())
    throw Error(
        {.file = raw_dir.string(), .field = "--series", .expected = "raw files", .got = "none"},
        "empty series directory");
  // Pending first frame of a pair, per kind (bright, dark).
  std::array<std::optional<raw::DecodedRaw>, 2> pending;
  std::size_t unpaired = 0;
  for (const std::string& name : names) {
    const bool is_dark = name.rfind("dark", 0) == 0;
    const std::size_t kind = is_dark ? 1 : 0;
    raw::DecodedRaw decoded = raw::decode_raw_file_isolated(raw_dir / name);
    const double t = decoded.metadata.exposure_s;
    if (!std::isfinite(t) || t <= 0.0)
      throw Error({.file = (raw_dir / name).string(),
                   .field = "exposure time",
                   .expected = "recorded, > 0 s",
                   .got = std::to_string(t)},
                  "raw file without an exposure time");
    auto& first = pending[kind];
    if (first && std::abs(first->metadata.exposure_s - t) <= 1e-9 * t) {
      calib::PairRecord record{.exposure_s = t,
                               .photons_per_pixel = std::nullopt,
                               .stats = calib::pair_statistics(first->mosaic, decoded.mosaic)};
      (is_dark ? in.dark : in.bright).push_back(record);
      first.reset();
    } else {
      if (first)
        ++unpaired;
      first = std::move(decoded);
    }
  }
  for (const auto& frame : pending)
    if (frame)
      ++unpaired;
  in.inputs["bright_pairs"] = in.bright.size();
  in.inputs["dark_pairs"] = in.dark.size();
  in.inputs["unpaired_frames"] = unpaired;
  return in;
}

std::string estimate_text(const calib::PtcEstimate& e, const char* unit, double scale = 1.0) {
  if (!e.value)
    return "unidentifiable (" + e.note + ")";
  // No ± when the value has no uncertainty estimate (it is read off the data).
  if (!e.sigma)
    return fmt::format("{:.6g} {} (no uncertainty estimate)", *e.value * scale, unit);
  return fmt::format("{:.6g} ± {:.2g} {}", *e.value * scale, *e.sigma * scale, unit);
}

void run_ptc(const GlobalOptions& options, const PtcArgs& args) {
  require_report_dir(args.report_dir);
  const report::Stopwatch watch;
  calib::PtcReport report;
  calib::PtcOptions ptc_options;
  std::vector<calib::PtcChannelSeries> series;
  if (!args.stats.empty()) {
    series = calib::read_ptc_statistics_csv(args.stats);
    report.inputs = {{"stats", args.stats}};
  } else {
    SeriesInput in = read_series(args.series);
    series = calib::build_ptc_series(in.bright, in.dark);
    report.inputs = in.inputs;
    ptc_options.exposure_time_is_irradiation = args.constant_irradiance;
  }
  report.inputs["exposure_time_is_irradiation"] = ptc_options.exposure_time_is_irradiation;
  for (const calib::PtcChannelSeries& s : series)
    report.channels.push_back(calib::analyse_ptc_channel(s, ptc_options));
  report.run_time_s = watch.elapsed_s();
  const nlohmann::json result = calib::to_json(report);
  // Everything is computed before the first file is written; each file is atomic.
  std::vector<fs::path> written;
  if (!args.report_dir.empty())
    written = calib::write_ptc_report(report, args.report_dir);
  write_file_atomically(args.output, result.dump(2) + "\n");
  written.insert(written.begin(), args.output);

  const nlohmann::json printed = with_written_files(result, written);
  print_result(options, printed, [&] {
    for (const calib::ChannelPtcResult& c : report.channels) {
      fmt::print("channel {}: {} steps\n", c.channel, c.points.size());
      fmt::print("  K            {}\n", estimate_text(c.system_gain_dn_per_e, "DN/e"));
      fmt::print("  dark noise   {}\n", estimate_text(c.temporal_dark_noise_e, "e"));
      fmt::print("  saturation   {}\n", estimate_text(c.saturation_capacity_e, "e"));
      fmt::print("  QE           {}\n", estimate_text(c.quantum_efficiency, "%", 100.0));
      fmt::print("  LE           {} … {}\n", estimate_text(c.linearity_error_min_pct, "%"),
                 estimate_text(c.linearity_error_max_pct, "%"));
      for (const std::string& w : c.warnings)
        fmt::print("  warning: {}\n", w);
    }
    fmt::print("wrote {}\n", args.output);
  });
  // K is what the photon transfer is for: without it the files say why (written above), and
  // the exit status says that the calibration did not come out.
  std::string unidentified;
  for (const calib::ChannelPtcResult& c : report.channels)
    if (!c.system_gain_dn_per_e.value)
      unidentified +=
          (unidentified.empty() ? "" : "; ") + c.channel + ": " + c.system_gain_dn_per_e.note;
  if (!unidentified.empty())
    throw Error("calib ptc: the system gain K is unidentifiable in channel " + unidentified + " (" +
                args.output + " holds every reason)");
}

}  // namespace

void add_calib_commands(CLI::App& app, const GlobalOptions& options) {
  CLI::App* calib = app.add_subcommand(
      "calib", "Calibration fits: photon transfer (ptc), sphere, checker, mirror, orient");
  calib->require_subcommand(1);
  add_calib_sphere_command(*calib, options);
  add_calib_mirror_command(*calib, options);
  add_calib_orient_command(*calib, options);
  add_calib_checker_command(*calib, options);
  auto args = std::make_shared<PtcArgs>();
  CLI::App* ptc = calib->add_subcommand(
      "ptc", "EMVA 1288 photon transfer per CFA channel: gain, dark noise, saturation, linearity");
  CLI::Option* series = ptc->add_option("--series", args->series,
                                        "Directory of raw flat-field pairs (dark* = dark frames)");
  CLI::Option* stats = ptc->add_option("--stats", args->stats, "Precomputed statistics CSV");
  series->excludes(stats);
  ptc->add_option("-o,--output", args->output, "Result JSON (rv.calib.ptc/1)")->required();
  ptc->add_option("--report-dir", args->report_dir,
                  "Existing directory for CSV and PNG report files");
  ptc->add_flag("--constant-irradiance", args->constant_irradiance,
                "--series holds one source level: exposure time measures the irradiation")
      ->needs(series);
  ptc->callback([&options, args, series, stats] {
    if (series->count() == 0 && stats->count() == 0)
      throw CLI::RequiredError("--series or --stats");
    run_ptc(options, *args);
  });
}

}  // namespace rv::cli
