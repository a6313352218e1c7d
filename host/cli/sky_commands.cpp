// rview sky fill: the sun disk, aureole and blind spots of a sphere map filled (rv_skyfill)
// and the closure checks reported.
//   rview sky fill SPHERE.exr --time ISO8601 --lat DEG --lon DEG --elevation M --bands REF
//        [--pressure HPA] [--temperature C --humidity PCT | --water CM] [--ozone ATM_CM]
//        [--turbidity TAU500] [--angstrom A] [--albedo A] [--pyranometer W_M2]
//        [--pyrheliometer W_M2] -o FILLED.exr [--report REPORT.json] [--convergence STEM]
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli_support.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/core/parse.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/report/convergence_report.hpp"
#include "rv/skyfill/fill_sky.hpp"
#include "rv/spectral/band.hpp"
#include "rv/sun/iso8601.hpp"

namespace rv::cli {
namespace {

struct SkyFillArgs {
  std::string input, output, report, time, latitude, longitude, elevation, bands;
  std::string pressure, temperature, humidity, water, ozone, turbidity, angstrom = "1.14", albedo;
  std::string pyranometer, pyrheliometer;
  std::string convergence;  // STEM: the disk's conservation error against its sub-pixels
};

double number(const std::string& text, const char* option) {
  return parse_finite_double(text, ErrorContext{.field = option});
}

std::optional<double> optional_number(const std::string& text, const char* option) {
  if (text.empty())
    return std::nullopt;
  return number(text, option);
}

// The fill's one discretisation: the disk's sub-pixels. Its error is the rendering's
// conservation, max over bands |∫ L_disk dΩ / E_dn,model − 1| (the model's own beam, so the
// error is the rendering's alone), against the fill's wall time, at 4 … 256 sub-pixels per
// side. Writes STEM.json/.csv/.png (docs/formats/run-report.md); returns the JSON.
nlohmann::json disk_convergence(const image::RadianceImage& input,
                                const skyfill::FillInputs& inputs, const std::string& stem) {
  report::ConvergenceReport convergence{
      .tool = "rview sky fill",
      .error_measure = "disk conservation error (worst band)",
      .parameter_name = "disk sub-pixels per pixel side",
      .points = {},
      .extra = {{"automatic_sub_pixels", "max(16, ceil(24 pixel height / disk radius))"}}};
  for (const int sub : {4, 8, 16, 32, 64, 128, 256}) {
    skyfill::FillInputs run = inputs;
    run.options.disk_supersampling = sub;
    image::RadianceImage map = input;
    const auto start = std::chrono::steady_clock::now();
    const skyfill::FillReport r = skyfill::fill_sky(map, run);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (r.disk_direct_normal_rendered.empty())
      throw Error({.field = "--convergence",
                   .expected = "a sphere map whose sun is filled (saturated or invalid)",
                   .got = r.stage("sun_disk").reason},
                  "no disk to study");
    double worst = 0;
    for (std::size_t b = 0; b < r.disk_direct_normal_rendered.size(); ++b)
      worst = std::max(
          worst, std::abs(r.disk_direct_normal_rendered[b] / r.disk_direct_normal_model[b] - 1.0));
    convergence.points.push_back({std::to_string(sub) + "x" + std::to_string(sub),
                                  static_cast<double>(sub), worst, seconds});
  }
  const auto files = report::write_convergence_report(convergence, std::filesystem::path(stem));
  nlohmann::json j = report::to_json(convergence);
  j["files"] = {files.json.string(), files.csv.string(), files.png.string()};
  return j;
}

void run_sky_fill(const GlobalOptions& options, const SkyFillArgs& args) {
  skyfill::FillInputs in;
  in.met.pressure_hpa = optional_number(args.pressure, "--pressure");
  in.met.temperature_c = optional_number(args.temperature, "--temperature");
  in.met.relative_humidity_pct = optional_number(args.humidity, "--humidity");
  in.met.precipitable_water_cm = optional_number(args.water, "--water");
  in.met.ozone_atm_cm = optional_number(args.ozone, "--ozone");
  in.met.aerosol_turbidity_500nm = optional_number(args.turbidity, "--turbidity");
  in.met.angstrom_alpha = number(args.angstrom, "--angstrom");
  in.met.ground_albedo = optional_number(args.albedo, "--albedo");
  in.met.pyranometer_ghi_w_m2 = optional_number(args.pyranometer, "--pyranometer");
  in.met.pyrheliometer_dni_w_m2 = optional_number(args.pyrheliometer, "--pyrheliometer");
  const sun::CivilTime time = sun::parse_iso8601(args.time, ErrorContext{.field = "--time"});
  const double elevation_m = number(args.elevation, "--elevation");
  in.site_elevation_m = elevation_m;
  in.sun = skyfill::sun_geometry(time, number(args.latitude, "--lat"),
                                 number(args.longitude, "--lon"), elevation_m, in.met);
  in.bands = spectral::load_band_set(args.bands).bands;
  if (!std::filesystem::exists(args.input))
    throw Error({.file = args.input, .expected = "an existing sphere map (EXR)"}, "no such file");
  image::RadianceImage map = image::read_exr(args.input);
  const image::RadianceImage input_map = args.convergence.empty() ? image::RadianceImage{} : map;
  skyfill::FillReport report = [&] {
    try {
      return skyfill::fill_sky(map, in);
    } catch (const Error& e) {
      ErrorContext c = e.context();
      if (c.file.empty() || c.file == "sphere map")
        c.file = args.input;
      throw Error(std::move(c), e.description());
    }
  }();
  if (!args.convergence.empty())
    report.json["convergence"] = disk_convergence(input_map, in, args.convergence);
  report.json["input"] = args.input;
  report.json["output"] = args.output;
  report.json["time"] = args.time;
  map.metadata()["sky_fill"] = {{"schema", skyfill::kFillReportSchema},
                                {"stages", report.json["stages"]},
                                {"bands", args.bands}};
  image::write_exr(args.output, map);
  if (!args.report.empty())
    write_file_atomically(args.report, report.json.dump(2) + "\n");
  print_result(options, report.json, [&] {
    for (const auto& s : report.stages)
      fmt::print("{:<12} {:<4} {}\n", s.stage, s.ran ? "ran" : "skip", s.reason);
    const auto& closure = report.json["closure"]["bands"];
    for (auto it = closure.begin(); it != closure.end(); ++it) {
      const auto& b = it.value();
      fmt::print("band {}: GHI filled {:.5g}, model {:.5g} (W m-2 nm-1)\n", it.key(),
                 b["ghi_filled"].get<double>(), b["ghi_model"].get<double>());
    }
    fmt::print("filled sphere written to {}\n", args.output);
  });
}

}  // namespace

void add_sky_commands(CLI::App& app, const GlobalOptions& options) {
  CLI::App* group =
      app.add_subcommand("sky", "Sun disk, aureole and blind-spot fill of a sphere map; closure");
  group->require_subcommand(1);
  auto args = std::make_shared<SkyFillArgs>();
  CLI::App* cmd =
      group->add_subcommand("fill", "Fill the saturated sun and the blind spots of a sphere map");
  cmd->add_option("sphere", args->input, "Sphere map (rv.sphere/1 EXR)")->required();
  cmd->add_option("-o,--output", args->output, "Filled sphere map (EXR)")->required();
  cmd->add_option("--report", args->report, "Also write the fill report as JSON");
  cmd->add_option("--time", args->time, "Capture time, ISO 8601 with a UTC offset")->required();
  cmd->add_option("--lat", args->latitude, "Latitude, degrees north")->required();
  cmd->add_option("--lon", args->longitude, "Longitude, degrees east")->required();
  cmd->add_option("--elevation", args->elevation, "Site elevation, m")->required();
  cmd->add_option("--bands", args->bands,
                  "Band responses: nikon-d70, FILE.csv, ... (names must match the map's)")
      ->required();
  cmd->add_option("--pressure", args->pressure,
                  "Station pressure, hPa (default: standard atmosphere)");
  CLI::Option* temperature =
      cmd->add_option("--temperature", args->temperature, "Air temperature, deg C");
  CLI::Option* humidity = cmd->add_option("--humidity", args->humidity, "Relative humidity, %");
  CLI::Option* water = cmd->add_option("--water", args->water, "Precipitable water, cm");
  water->excludes(humidity);
  humidity->needs(temperature);
  cmd->add_option("--ozone", args->ozone, "Ozone column, atm-cm (default 0.3)");
  cmd->add_option("--turbidity", args->turbidity,
                  "Aerosol optical depth at 500 nm (default: from the sky)");
  cmd->add_option("--angstrom", args->angstrom, "Angstrom exponent of the aerosol")
      ->capture_default_str();
  cmd->add_option(
      "--albedo", args->albedo,
      "Ground albedo for SPECTRL2 (default: measured from the sphere's ground, else 0.2)");
  cmd->add_option("--pyranometer", args->pyranometer, "Measured broadband GHI, W/m2 (closure)");
  cmd->add_option("--convergence", args->convergence,
                  "Also write STEM.json/.csv/.png: the disk's conservation error against its "
                  "sub-pixels and the fill's run time");
  cmd->add_option("--pyrheliometer", args->pyrheliometer,
                  "Measured broadband DNI, W/m2 (scales the beam)");
  cmd->callback([&options, args] { run_sky_fill(options, *args); });
}

}  // namespace rv::cli
