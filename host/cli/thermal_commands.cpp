// rview thermal: blackbody band radiance and brightness temperature (rv_thermal).
//   rview thermal radiance    --band 8:12um --temperature 300K
//   rview thermal temperature --band 8:12um (--radiance W_M2_SR | --log-radiance LN)
// Units are part of the values and parsed strictly: a band is "LO:HIum" or "LO:HInm", a
// temperature "300K"; the radiance is in W m⁻² sr⁻¹.
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "cli_support.hpp"
#include "rv/core/error.hpp"
#include "rv/core/parse.hpp"
#include "rv/thermal/planck.hpp"

namespace rv::cli {
namespace {

struct ThermalArgs {
  std::string band;
  std::string temperature;
  std::string radiance;
  std::string log_radiance;
};

bool ends_with(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

// "8:12um", "8:12µm" or "8000:12000nm" → the band in nm.
thermal::WavelengthBand parse_band(const std::string& text) {
  const ErrorContext bad{.field = "--band",
                         .expected = "LO:HI with a unit, e.g. 8:12um or 8000:12000nm",
                         .got = "'" + text + "'"};
  std::string_view body = trim(text);
  double scale_nm = 0.0;
  for (const auto& [suffix, scale] :
       {std::pair<std::string_view, double>{"um", 1000.0}, {"\u00b5m", 1000.0}, {"nm", 1.0}}) {
    if (ends_with(body, suffix)) {
      body.remove_suffix(suffix.size());
      scale_nm = scale;
      break;
    }
  }
  const std::size_t colon = body.find(':');
  if (scale_nm == 0.0 || colon == std::string_view::npos)
    throw Error(bad, "malformed band");
  const double lo =
      parse_finite_double(trim(body.substr(0, colon)), ErrorContext{.field = "--band"});
  const double hi =
      parse_finite_double(trim(body.substr(colon + 1)), ErrorContext{.field = "--band"});
  if (!(lo > 0.0 && lo < hi))
    throw Error(ErrorContext{.field = "--band", .expected = "0 < LO < HI", .got = "'" + text + "'"},
                "bad band limits");
  return {lo * scale_nm, hi * scale_nm};
}

// "300K" → 300.
double parse_temperature_k(const std::string& text) {
  std::string_view body = trim(text);
  if (!ends_with(body, "K"))
    throw Error(ErrorContext{.field = "--temperature",
                             .expected = "a temperature in kelvin with its unit, e.g. 300K",
                             .got = "'" + text + "'"},
                "malformed temperature");
  body.remove_suffix(1);
  return parse_finite_double(trim(body), ErrorContext{.field = "--temperature"});
}

// Library errors name the library's field; on the command line name the option.
template <typename F>
auto with_option_names(F&& f) {
  try {
    return f();
  } catch (const Error& error) {
    ErrorContext context = error.context();
    if (context.field == "temperature_k")
      context.field = "--temperature";
    if (context.field == "radiance_w_m2_sr" || context.field == "log_radiance")
      context.field = "--radiance";
    if (context.field == "band")
      context.field = "--band";
    throw Error(std::move(context), error.description());
  }
}

nlohmann::json band_json(const thermal::WavelengthBand& band) {
  return {band.lower_nm / 1000.0, band.upper_nm / 1000.0};
}

void run_radiance(const GlobalOptions& options, const ThermalArgs& args) {
  const thermal::WavelengthBand band = parse_band(args.band);
  const double temperature_k = parse_temperature_k(args.temperature);
  const double log_l =
      with_option_names([&] { return thermal::log_band_radiance(band, temperature_k); });
  const double radiance = std::exp(log_l);
  const bool underflow = radiance < 2.2250738585072014e-308;  // below the smallest normal
  const nlohmann::json result = {{"band_um", band_json(band)},
                                 {"temperature_k", temperature_k},
                                 {"radiance_w_m2_sr", radiance},
                                 {"log_radiance", log_l},
                                 {"underflow", underflow}};
  print_result(options, result, [&] {
    fmt::print("blackbody at {} K, {}-{} um: {:.10g} W m-2 sr-1 (ln L = {:.12g}){}\n",
               temperature_k, band.lower_nm / 1000.0, band.upper_nm / 1000.0, radiance, log_l,
               underflow ? " - below the smallest double; use ln L" : "");
  });
}

void run_temperature(const GlobalOptions& options, const ThermalArgs& args) {
  const thermal::WavelengthBand band = parse_band(args.band);
  double temperature_k = 0.0;
  nlohmann::json result = {{"band_um", band_json(band)}};
  if (!args.log_radiance.empty()) {
    const double log_l =
        parse_finite_double(args.log_radiance, ErrorContext{.field = "--log-radiance"});
    temperature_k =
        with_option_names([&] { return thermal::brightness_temperature_from_log_k(band, log_l); });
    result["log_radiance"] = log_l;
  } else {
    const double radiance = parse_finite_double(args.radiance, ErrorContext{.field = "--radiance"});
    temperature_k =
        with_option_names([&] { return thermal::brightness_temperature_k(band, radiance); });
    result["radiance_w_m2_sr"] = radiance;
  }
  result["temperature_k"] = temperature_k;
  print_result(options, result, [&] {
    fmt::print("brightness temperature in {}-{} um: {:.12g} K\n", band.lower_nm / 1000.0,
               band.upper_nm / 1000.0, temperature_k);
  });
}

}  // namespace

void add_thermal_commands(CLI::App& app, const GlobalOptions& options) {
  CLI::App* thermal = app.add_subcommand(
      "thermal", "Blackbody band radiance and brightness temperature (exact Planck integrals)");
  thermal->require_subcommand(1);

  auto radiance_args = std::make_shared<ThermalArgs>();
  CLI::App* radiance = thermal->add_subcommand(
      "radiance", "Band radiance of a blackbody, W m-2 sr-1 (and its natural log)");
  radiance->add_option("--band", radiance_args->band, "Wavelength band, e.g. 8:12um or 3000:5000nm")
      ->required();
  radiance->add_option("--temperature", radiance_args->temperature, "Temperature, e.g. 300K")
      ->required();
  radiance->callback([&options, radiance_args] { run_radiance(options, *radiance_args); });

  auto temperature_args = std::make_shared<ThermalArgs>();
  CLI::App* temperature =
      thermal->add_subcommand("temperature", "Brightness temperature of a band radiance, K");
  temperature->add_option("--band", temperature_args->band, "Wavelength band, e.g. 8:12um")
      ->required();
  CLI::Option* value = temperature->add_option("--radiance", temperature_args->radiance,
                                               "Band radiance, W m-2 sr-1");
  CLI::Option* log_value = temperature->add_option(
      "--log-radiance", temperature_args->log_radiance,
      "Natural log of the band radiance in W m-2 sr-1 (for radiances below 1e-308)");
  value->excludes(log_value);
  temperature->callback([&options, temperature_args, value, log_value] {
    if (value->count() == 0 && log_value->count() == 0)
      throw CLI::RequiredError("--radiance or --log-radiance");
    run_temperature(options, *temperature_args);
  });
}

}  // namespace rv::cli
