// rview spectrum …: the built-in spectral library, band averaging, and the error-versus-run-
// time report of spectral integration.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "rv/core/error.hpp"
#include "rv/spectral/band.hpp"
#include "rv/spectral/band_average.hpp"
#include "rv/spectral/spectral_library.hpp"
#include "spectral_convergence.hpp"

namespace rv::cli {
namespace {

struct BandAverageArgs {
  std::string spectrum;
  std::string bands;
  std::string illuminant;
  double max_uncovered_percent = 1.0;
};

nlohmann::json band_set_json(const spectral::BandSet& set) {
  nlohmann::json bands = nlohmann::json::array();
  for (const auto& band : set.bands) {
    bands.push_back({{"name", band.name},
                     {"centre_nm", band.centre_nm()},
                     {"range_nm", {band.response.min_nm(), band.response.max_nm()}}});
  }
  return {{"name", set.name}, {"kind", spectral::to_string(set.kind)}, {"bands", bands}};
}

void run_band_average(const BandAverageArgs& args, const GlobalOptions& options) {
  const auto spectra = spectral::load_spectra(args.spectrum);
  const auto band_set = spectral::load_band_set(args.bands);
  std::optional<spectral::Spectrum> illuminant;
  if (!args.illuminant.empty())
    illuminant = spectral::load_spectrum(args.illuminant);
  const spectral::BandAverageOptions average_options{
      .illuminant = illuminant ? &*illuminant : nullptr,
      .max_uncovered_fraction = args.max_uncovered_percent / 100.0};

  nlohmann::json results = nlohmann::json::array();
  for (const auto& spectrum : spectra) {
    nlohmann::json per_band = nlohmann::json::object();
    for (const auto& band : band_set.bands) {
      const auto average = spectral::band_average(spectrum, band, average_options);
      per_band[band.name] = {{"value", average.value},
                             {"uncovered_weight_fraction", average.uncovered_weight_fraction},
                             {"range_nm", {average.range.lo_nm, average.range.hi_nm}}};
    }
    results.push_back(
        {{"spectrum", spectrum.name()}, {"unit", spectrum.unit()}, {"band_averages", per_band}});
  }
  const nlohmann::json result{
      {"spectrum_reference", args.spectrum},
      {"illuminant",
       args.illuminant.empty() ? nlohmann::json(nullptr) : nlohmann::json(args.illuminant)},
      {"formula", std::string(illuminant ? "∫ S E r_k dλ / ∫ E r_k dλ" : "∫ S r_k dλ / ∫ r_k dλ")},
      {"band_set", band_set_json(band_set)},
      {"spectra", results}};
  print_result(options, result, [&] {
    std::cout << std::left << std::setw(28) << "spectrum";
    for (const auto& band : band_set.bands)
      std::cout << std::right << std::setw(12) << band.name;
    std::cout << '\n';
    for (const auto& entry : results) {
      std::cout << std::left << std::setw(28) << entry["spectrum"].get<std::string>();
      for (const auto& band : band_set.bands) {
        std::cout << std::right << std::setw(12) << std::setprecision(6)
                  << entry["band_averages"][band.name]["value"].get<double>();
      }
      std::cout << '\n';
    }
  });
}

void run_list(const GlobalOptions& options) {
  nlohmann::json entries = nlohmann::json::array();
  for (const auto& entry : spectral::catalogue()) {
    entries.push_back({{"name", entry.name},
                       {"kind", spectral::to_string(entry.kind)},
                       {"file", entry.file},
                       {"unit", entry.unit},
                       {"description", entry.description}});
  }
  print_result(
      options,
      {{"spectra", entries}, {"generated_band_sets", {"hyperspectral:FIRST:LAST:STEP", "lwir"}}},
      [&] {
        for (const auto& entry : spectral::catalogue()) {
          std::cout << std::left << std::setw(26) << entry.name << std::setw(20)
                    << spectral::to_string(entry.kind) << entry.description << '\n';
        }
        std::cout << "band sets are also generated: hyperspectral:FIRST:LAST:STEP, lwir\n";
      });
}

}  // namespace

void add_spectrum_commands(CLI::App& app, const GlobalOptions& options) {
  auto* spectrum = app.add_subcommand("spectrum", "Spectral library and band averaging");
  spectrum->require_subcommand(1);

  auto* list = spectrum->add_subcommand("list", "List the built-in spectra");
  list->callback([&options] { run_list(options); });

  auto args = std::make_shared<BandAverageArgs>();
  auto* average = spectrum->add_subcommand(
      "band-average", "Band-average a spectrum (or each column of a table) over a band set");
  average
      ->add_option("--spectrum", args->spectrum, "NAME, NAME/COLUMN, FILE.csv or FILE.csv:COLUMN")
      ->required();
  average
      ->add_option("--bands", args->bands,
                   "nikon-d70 | nikon-d200 | nikon-d700 | cie1931-xyz | "
                   "hyperspectral:FIRST:LAST:STEP | lwir | FILE.csv")
      ->required();
  average->add_option("--illuminant", args->illuminant,
                      "Weight by an illuminant E(λ): rho_k = ∫rho E r_k / ∫E r_k");
  average
      ->add_option("--max-uncovered-percent", args->max_uncovered_percent,
                   "Refuse when more of a band's response lies outside the data")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  average->callback([args, &options] { run_band_average(*args, options); });

  add_spectral_convergence_command(*spectrum, options);
}

}  // namespace rv::cli
