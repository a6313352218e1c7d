// rview clear-sky spectrum: the SPECTRL2 clear-sky solar spectrum (rv_atmosphere) from the
// sun's zenith and the site's meteorology.
//   rview clear-sky spectrum --zenith DEG --day-of-year N --ozone ATM_CM --turbidity TAU500
//        (--water CM | --temperature C --humidity PCT) [--pressure HPA] [--air-mass M]
//        [--tilt DEG --aoi DEG] [--albedo A] [-o spectra.csv]
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "rv/atmosphere/air_mass.hpp"
#include "rv/atmosphere/spectrl2.hpp"
#include "rv/core/error.hpp"
#include "rv/core/parse.hpp"
#include "rv/spectral/spectrum_csv.hpp"

namespace rv::cli {
namespace {

struct ClearSkyArgs {
  std::string zenith, aoi, tilt = "0", albedo = "0.2", pressure = "1013.25";
  std::string water, temperature, humidity, ozone, turbidity, day_of_year, air_mass;
  std::string output;
};

double number(const std::string& text, const char* option) {
  return parse_finite_double(text, ErrorContext{.field = option});
}

const char* option_for_field(const std::string& field) {
  if (field == "apparent_zenith_deg")
    return "--zenith";
  if (field == "incidence_deg")
    return "--aoi";
  if (field == "tilt_deg")
    return "--tilt";
  if (field == "ground_albedo")
    return "--albedo";
  if (field == "pressure_pa")
    return "--pressure";
  if (field == "precipitable_water_cm")
    return "--water";
  if (field == "ozone_atm_cm")
    return "--ozone";
  if (field == "aerosol_turbidity_500nm")
    return "--turbidity";
  if (field == "day_of_year")
    return "--day-of-year";
  if (field == "relative_air_mass")
    return "--air-mass";
  if (field == "temperature_c")
    return "--temperature";
  if (field == "relative_humidity_pct")
    return "--humidity";
  return nullptr;
}

template <typename F>
auto with_option_names(F&& f) {
  try {
    return f();
  } catch (const Error& error) {
    ErrorContext context = error.context();
    if (const char* option = option_for_field(context.field))
      context.field = option;
    throw Error(std::move(context), error.description());
  }
}

int day_of_year(const std::string& text) {
  const double value = number(text, "--day-of-year");
  if (value != static_cast<double>(static_cast<int>(value)) || value < 1.0 || value > 366.0)
    throw Error(
        ErrorContext{
            .field = "--day-of-year", .expected = "a whole day 1 ... 366", .got = "'" + text + "'"},
        "bad day of year");
  return static_cast<int>(value);
}

void run_clear_sky(const GlobalOptions& options, const ClearSkyArgs& args) {
  atmosphere::Spectrl2Input in;
  in.apparent_zenith_deg = number(args.zenith, "--zenith");
  in.incidence_deg = args.aoi.empty() ? in.apparent_zenith_deg : number(args.aoi, "--aoi");
  in.tilt_deg = number(args.tilt, "--tilt");
  in.ground_albedo = number(args.albedo, "--albedo");
  in.pressure_pa = number(args.pressure, "--pressure") * 100.0;  // hPa → Pa
  std::string water_source = "given";
  if (!args.water.empty()) {
    in.precipitable_water_cm = number(args.water, "--water");
  } else {
    in.precipitable_water_cm = with_option_names([&] {
      return atmosphere::precipitable_water_gueymard94_cm(number(args.temperature, "--temperature"),
                                                          number(args.humidity, "--humidity"));
    });
    water_source = "gueymard94 from temperature and humidity";
  }
  in.ozone_atm_cm = number(args.ozone, "--ozone");
  in.aerosol_turbidity_500nm = number(args.turbidity, "--turbidity");
  in.day_of_year = day_of_year(args.day_of_year);
  if (!args.air_mass.empty())
    in.relative_air_mass = number(args.air_mass, "--air-mass");

  const atmosphere::Spectrl2Spectra s = with_option_names([&] { return atmosphere::spectrl2(in); });
  const auto spectrum = [&](const std::vector<double>& values, const char* name) {
    return atmosphere::spectrl2_spectrum(s, values, name);
  };
  const std::vector<spectral::Spectrum> spectra = {
      spectrum(s.extraterrestrial, "extraterrestrial"), spectrum(s.direct_normal, "direct_normal"),
      spectrum(s.diffuse_horizontal, "diffuse_horizontal"),
      spectrum(s.global_horizontal, "global_horizontal"),
      spectrum(s.global_on_plane, "global_on_plane")};
  if (!args.output.empty())
    spectral::write_spectra_csv(args.output, spectra);

  nlohmann::json integrals = nlohmann::json::object();
  for (const spectral::Spectrum& sp : spectra)
    integrals[sp.name()] = sp.integral();
  nlohmann::json result = {
      {"model", "SPECTRL2 (Bird & Riordan 1986)"},
      {"wavelength_range_nm", {s.wavelength_nm.front(), s.wavelength_nm.back()}},
      {"wavelengths", s.wavelength_nm.size()},
      {"relative_air_mass", s.relative_air_mass},
      {"air_mass_source", in.relative_air_mass ? "given" : "kasten-young 1989"},
      {"precipitable_water_cm", in.precipitable_water_cm},
      {"precipitable_water_source", water_source},
      {"sun_below_horizon", s.sun_below_horizon},
      {"integrated_irradiance_w_m2", integrals},
      {"output", args.output.empty() ? nlohmann::json(nullptr) : nlohmann::json(args.output)},
  };
  if (args.output.empty() && options.json) {
    result["spectra_w_m2_nm"] = {
        {"wavelength_nm", s.wavelength_nm},         {"extraterrestrial", s.extraterrestrial},
        {"direct_normal", s.direct_normal},         {"diffuse_horizontal", s.diffuse_horizontal},
        {"global_horizontal", s.global_horizontal}, {"global_on_plane", s.global_on_plane}};
  }
  print_result(options, result, [&] {
    if (s.sun_below_horizon) {
      fmt::print("sun below the horizon (zenith {} deg): no direct or diffuse irradiance\n",
                 in.apparent_zenith_deg);
      return;
    }
    fmt::print(
        "SPECTRL2 clear sky, zenith {} deg, air mass {:.4f}, water {:.3f} cm, "
        "ozone {} atm-cm, turbidity {}\n",
        in.apparent_zenith_deg, s.relative_air_mass, in.precipitable_water_cm, in.ozone_atm_cm,
        in.aerosol_turbidity_500nm);
    fmt::print(
        "300-4000 nm: direct normal {:.2f} W/m2, diffuse {:.2f} W/m2, global horizontal "
        "{:.2f} W/m2, global on plane {:.2f} W/m2\n",
        integrals["direct_normal"].get<double>(), integrals["diffuse_horizontal"].get<double>(),
        integrals["global_horizontal"].get<double>(), integrals["global_on_plane"].get<double>());
    if (!args.output.empty())
      fmt::print("spectra written to {}\n", args.output);
  });
}

}  // namespace

void add_clear_sky_commands(CLI::App& app, const GlobalOptions& options) {
  CLI::App* group = app.add_subcommand(
      "clear-sky", "Clear-sky solar spectrum (SPECTRL2) from the sun's zenith and the met data");
  group->require_subcommand(1);
  auto args = std::make_shared<ClearSkyArgs>();
  CLI::App* cmd = group->add_subcommand(
      "spectrum", "Direct normal, diffuse and global spectral irradiance, 300-4000 nm");
  cmd->add_option("--zenith", args->zenith, "Apparent (refracted) solar zenith, degrees")
      ->required();
  cmd->add_option("--day-of-year", args->day_of_year, "Day of year 1 ... 366 (Earth-Sun distance)")
      ->required();
  cmd->add_option("--ozone", args->ozone, "Total ozone column, atm-cm (e.g. 0.3)")->required();
  cmd->add_option("--turbidity", args->turbidity, "Aerosol optical depth at 500 nm (e.g. 0.1)")
      ->required();
  CLI::Option* water = cmd->add_option("--water", args->water, "Precipitable water, cm");
  CLI::Option* temperature =
      cmd->add_option("--temperature", args->temperature,
                      "Air temperature, deg C (precipitable water, Gueymard 1994)");
  CLI::Option* humidity =
      cmd->add_option("--humidity", args->humidity, "Relative humidity, % (with --temperature)");
  water->excludes(temperature)->excludes(humidity);
  temperature->needs(humidity);
  humidity->needs(temperature);
  cmd->add_option("--pressure", args->pressure, "Surface pressure, hPa")->capture_default_str();
  cmd->add_option("--air-mass", args->air_mass,
                  "Relative air mass (default: Kasten & Young 1989 from the zenith)");
  CLI::Option* tilt = cmd->add_option("--tilt", args->tilt, "Plane tilt from horizontal, degrees")
                          ->capture_default_str();
  CLI::Option* aoi = cmd->add_option("--aoi", args->aoi,
                                     "Angle of incidence on the plane, degrees (default: zenith)");
  tilt->needs(aoi);
  cmd->add_option("--albedo", args->albedo, "Ground albedo 0 ... 1")->capture_default_str();
  cmd->add_option("-o,--output", args->output, "Write the spectra as CSV (W m-2 nm-1)");
  cmd->callback([&options, args, water, temperature] {
    if (water->count() == 0 && temperature->count() == 0)
      throw CLI::RequiredError("--water or --temperature with --humidity");
    run_clear_sky(options, *args);
  });
}

}  // namespace rv::cli
