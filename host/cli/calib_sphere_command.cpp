// rview calib sphere --series DIR --source CERT.csv --camera-response NAME|FILE
//                    [--settings MAP.csv] [-o calib.json] [--block-px N] [--loss huber|cauchy|none]
//                    [--flat-field flat.exr] [--report-dir DIR]
// Absolute radiometric calibration from a Hoffman-sphere series (issue 6): the raw files of
// DIR/raw/ (or DIR), names starting with "dark" are dark frames, the others lit frames. The
// certificate (docs/formats/radiometric-calibration.md) holds one spectral radiance column per
// source setting; with more than one, --settings maps each lit file to its setting
// ("file,setting" rows, the file's name without folder). The fit: calib/radiometric, model
// and uncertainties in docs/reference/radiometric-calibration.md.
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli_support.hpp"
#include "rv/calib/flat_field.hpp"
#include "rv/calib/radiometric_json.hpp"
#include "rv/calib/source_certificate.hpp"
#include "rv/calib/sphere_fit.hpp"
#include "rv/calib/sphere_report.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/core/parallel_for.hpp"
#include "rv/core/parse.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/raw/isolated_decode.hpp"
#include "rv/raw/raw_series.hpp"
#include "rv/report/stopwatch.hpp"

namespace rv::cli {
namespace {

namespace fs = std::filesystem;

struct SphereArgs {
  std::string series, source, response, settings, output = "calib.json", loss = "huber", flat_field,
                                                  report_dir;
  std::size_t block_px = 0;
};

// "file,setting" rows ('#' comments, optional header "file,setting").
std::map<std::string, std::string> read_settings_map(const fs::path& path) {
  std::ifstream in(path);
  if (!in)
    throw Error({.file = path.string(), .field = "--settings", .expected = "a readable CSV"},
                "cannot open");
  std::map<std::string, std::string> map;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string_view text = trim(line);
    if (text.empty() || text.front() == '#' || text == "file,setting")
      continue;
    const auto comma = text.find(',');
    if (comma == std::string_view::npos)
      throw Error({.file = path.string(),
                   .line = number,
                   .expected = "file,setting",
                   .got = std::string(text)},
                  "invalid settings row");
    map[std::string(trim(text.substr(0, comma)))] = std::string(trim(text.substr(comma + 1)));
  }
  return map;
}

void run_sphere(const GlobalOptions& options, const SphereArgs& args) {
  require_report_dir(args.report_dir);
  const calib::SourceCertificate certificate = calib::read_source_certificate(args.source);
  const std::vector<spectral::Spectrum> response = calib::load_camera_response(args.response);
  std::vector<std::array<double, calib::kRadiometricChannels>> band;
  for (const spectral::Spectrum& s : certificate.settings) {
    std::array<double, calib::kRadiometricChannels> l{};
    for (std::size_t c = 0; c < 3; ++c)
      l[c] = calib::band_radiance(s, response[c], certificate.file.string() + ": " + s.name());
    band.push_back(l);
  }
  std::map<std::string, std::string> map;
  if (!args.settings.empty())
    map = read_settings_map(args.settings);

  const fs::path dir = args.series;
  if (!fs::is_directory(dir))
    throw Error({.file = dir.string(), .field = "--series", .expected = "a directory of raw files"},
                "series directory does not exist");
  const fs::path raw_dir = raw::raw_series_folder(dir);
  const std::vector<fs::path> files = raw::list_raw_series(dir);
  // Two decoding processes at once (this machine class has two cores): the 50-exposure
  // benchmark's decode time halves (docs/benchmarks.md).
  const unsigned processes = std::clamp(rv::available_cpus(), 1U, 2U);  // the job's CPUs
  report::Stopwatch decode_clock;
  std::vector<raw::DecodedRaw> decoded_files = raw::decode_raw_files_isolated(files, processes);
  spdlog::info("decoded {} raw files in {:.2f} s ({} processes)", files.size(),
               decode_clock.elapsed_s(), processes);
  std::vector<calib::SphereFrame> frames;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const fs::path& file = files[i];
    raw::DecodedRaw decoded = std::move(decoded_files[i]);
    calib::SphereFrame frame;
    frame.name = file.string();
    const std::string name = file.filename().string();
    if (name.rfind("dark", 0) != 0) {
      if (certificate.settings.size() == 1 && map.empty()) {
        frame.setting = 0;
      } else {
        const auto it = map.find(name);
        if (it == map.end())
          throw Error({.file = args.settings.empty() ? args.source : args.settings,
                       .field = name,
                       .expected = "a source setting for every lit frame (--settings)"},
                      "lit frame without a source setting");
        frame.setting = static_cast<int>(calib::setting_index(certificate, it->second));
      }
    }
    frame.nominal_exposure_s = decoded.metadata.exposure_s;
    frame.mosaic = std::move(decoded.mosaic);
    frames.push_back(std::move(frame));
  }
  calib::SphereFitOptions fit;
  fit.block_px = args.block_px;
  fit.threads = static_cast<int>(processes);
  fit.loss = args.loss == "cauchy" ? calib::SphereFitOptions::Loss::cauchy
             : args.loss == "none" ? calib::SphereFitOptions::Loss::squared
                                   : calib::SphereFitOptions::Loss::huber;
  const calib::SphereFitResult result = calib::fit_sphere(frames, band, fit);
  nlohmann::json inputs{{"series", dir.string()},
                        {"raw_dir", raw_dir.string()},
                        {"files", files.size()},
                        {"source", certificate.file.string()},
                        {"camera_response", args.response},
                        {"settings_map", args.settings},
                        {"loss", args.loss}};
  nlohmann::json settings = nlohmann::json::array();
  for (const auto& s : certificate.settings)
    settings.push_back(s.name());
  inputs["source_settings"] = settings;
  const nlohmann::json out = calib::to_json(result, inputs);
  // Everything is computed before the first file is written.
  std::optional<image::RadianceImage> flat;
  if (!args.flat_field.empty())
    flat = calib::flat_field_to_image(calib::flat_field_from_fit(result), args.output);
  write_file_atomically(args.output, out.dump(2) + "\n");
  nlohmann::json printed = out;
  printed.erase("covariance");
  printed["files"] = {args.output};
  if (flat) {
    image::write_exr(args.flat_field, *flat);
    printed["files"].push_back(args.flat_field);
  }
  if (!args.report_dir.empty())
    for (const fs::path& p : calib::write_sphere_report(result, args.report_dir))
      printed["files"].push_back(p.string());
  print_result(options, printed, [&] {
    for (const auto& c : result.channels) {
      const auto& r = c.responsivity;
      const auto& b = c.black_level_dn;
      fmt::print(
          "channel {}: responsivity {:.6g} ± {:.2g} DN/s per W m-2 sr-1 nm-1 ({:.3f} %), black "
          "{}\n",
          c.channel, *r.value, r.sigma, 100.0 * r.sigma / *r.value,
          b.value ? fmt::format("{:.3f} ± {:.2g} DN", *b.value, b.sigma)
                  : std::string("not identified"));
    }
    for (const auto& s : result.shutter)
      fmt::print("shutter {:.6g} s: {}\n", s.nominal_s,
                 s.ratio.value ? fmt::format("{:.5f} ± {:.1g}", *s.ratio.value, s.ratio.sigma)
                               : s.ratio.note);
    for (const auto& u : result.unidentifiable)
      fmt::print("unidentifiable: {}\n", u);
    for (const auto& w : result.warnings)
      fmt::print("warning: {}\n", w);
    fmt::print("reduced chi-square {:.3f}, {} residuals, fit {:.2f} s; wrote {}\n",
               result.reduced_chi_square, result.residuals, result.fit_time_s, args.output);
    if (flat)
      fmt::print("wrote flat field {}\n", args.flat_field);
    if (!args.report_dir.empty())
      fmt::print("wrote report {}/index.html\n", args.report_dir);
  });
}

}  // namespace

void add_calib_sphere_command(CLI::App& calib, const GlobalOptions& options) {
  auto args = std::make_shared<SphereArgs>();
  CLI::App* sphere = calib.add_subcommand("sphere",
                                          "Absolute radiometric calibration from a Hoffman-sphere "
                                          "series (responsivity, shutter, vignetting)");
  sphere->add_option("--series", args->series, "Directory of raw frames (dark* = dark frames)")
      ->required();
  sphere
      ->add_option("--source", args->source,
                   "Source certificate CSV (spectral radiance per setting)")
      ->required();
  sphere
      ->add_option("--camera-response", args->response,
                   "Channel responses: catalogue name or CSV (r, g, b)")
      ->required();
  sphere->add_option("--settings", args->settings,
                     "CSV mapping lit files to certificate settings (file,setting)");
  sphere->add_option("-o,--output", args->output, "Calibration JSON (rv.calib.radiometric/1)")
      ->capture_default_str();
  sphere->add_option("--block-px", args->block_px, "Block side in photosites (even; 0: automatic)");
  sphere->add_option(
      "--flat-field", args->flat_field,
      "Write the fitted vignetting per photosite with its uncertainty (EXR, for apply-calib)");
  sphere->add_option("--report-dir", args->report_dir,
                     "Existing directory for the report (residual map, cost against iteration and "
                     "time, parameter table, index.html)");
  sphere->add_option("--loss", args->loss, "Robust loss: huber, cauchy or none")
      ->check(CLI::IsMember({"huber", "cauchy", "none"}))
      ->capture_default_str();
  sphere->callback([&options, args] { run_sphere(options, *args); });
}

}  // namespace rv::cli
