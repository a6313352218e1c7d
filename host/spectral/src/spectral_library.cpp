#include "rv/spectral/spectral_library.hpp"

#include <algorithm>

#include "rv/core/data_path.hpp"
#include "rv/core/error.hpp"
#include "rv/spectral/spectrum_csv.hpp"

namespace rv::spectral {
namespace {

const CatalogueEntry* find_entry(std::string_view name) {
  const auto& entries = catalogue();
  const auto it = std::find_if(entries.begin(), entries.end(),
                               [&](const CatalogueEntry& e) { return e.name == name; });
  return it == entries.end() ? nullptr : &*it;
}

std::string catalogue_names() {
  std::string names;
  for (const auto& e : catalogue())
    names += (names.empty() ? "" : ", ") + e.name;
  return names;
}

bool looks_like_file(std::string_view reference) {
  return reference.find(".csv") != std::string_view::npos || reference.find('/') == 0 ||
         reference.starts_with("./") || reference.starts_with("../");
}

std::vector<Spectrum> select_column(std::vector<Spectrum> spectra, std::string_view column,
                                    std::string_view table) {
  if (column.empty())
    return spectra;
  for (auto& s : spectra) {
    if (s.name() == column)
      return {std::move(s)};
  }
  std::string names;
  for (const auto& s : spectra)
    names += (names.empty() ? "" : ", ") + s.name();
  throw Error(
      {.file = std::string(table), .field = std::string(column), .expected = "one of " + names},
      "no such column");
}

}  // namespace

std::string to_string(SpectrumKind kind) {
  switch (kind) {
    case SpectrumKind::reflectance:
      return "reflectance";
    case SpectrumKind::illuminant:
      return "illuminant";
    case SpectrumKind::colour_matching:
      return "colour-matching";
    case SpectrumKind::camera_sensitivity:
      return "camera-sensitivity";
  }
  return "unknown";
}

const std::vector<CatalogueEntry>& catalogue() {
  static const std::vector<CatalogueEntry> entries{
      {"colorchecker-babelcolor", "spectra/colorchecker-babelcolor-average.csv",
       SpectrumKind::reflectance, "1",
       "ColorChecker 24 patches, 380–730 nm, 10 nm, average of 30 charts (BabelColor)"},
      {"colorchecker-ohta", "spectra/colorchecker-n-ohta.csv", SpectrumKind::reflectance, "1",
       "ColorChecker 24 patches, 380–780 nm, 5 nm (N. Ohta)"},
      {"cie1931-xyz", "spectra/cie1931-2deg-xyz-cmf.csv", SpectrumKind::colour_matching, "1",
       "CIE 1931 2° colour-matching functions x̄ ȳ z̄, 360–830 nm, 1 nm"},
      {"d65", "spectra/cie-illuminant-d65.csv", SpectrumKind::illuminant, "relative",
       "CIE standard illuminant D65, 300–780 nm, 5 nm"},
      {"d50", "spectra/cie-illuminant-d50.csv", SpectrumKind::illuminant, "relative",
       "CIE illuminant D50, 300–780 nm, 5 nm"},
      {"a", "spectra/cie-illuminant-a.csv", SpectrumKind::illuminant, "relative",
       "CIE standard illuminant A (2856 K Planckian), 300–780 nm, 5 nm"},
      {"nikon-d70", "spectra/camera-nikon-d70-rgb-sensitivity.csv",
       SpectrumKind::camera_sensitivity, "relative",
       "Nikon D70 RGB spectral sensitivities, 380–780 nm, 5 nm (CCD generation of the D100)"},
      {"nikon-d200", "spectra/camera-nikon-d200-rgb-sensitivity.csv",
       SpectrumKind::camera_sensitivity, "relative",
       "Nikon D200 RGB spectral sensitivities, 380–780 nm, 5 nm"},
      {"nikon-d700", "spectra/camera-nikon-d700-rgb-sensitivity.csv",
       SpectrumKind::camera_sensitivity, "relative",
       "Nikon D700 RGB spectral sensitivities, 380–780 nm, 5 nm"},
  };
  return entries;
}

std::vector<Spectrum> load_spectra(std::string_view reference) {
  if (reference.empty()) {
    throw Error({.expected = "a built-in name (" + catalogue_names() + ") or a CSV file"},
                "empty spectrum reference");
  }
  if (looks_like_file(reference)) {
    // FILE.csv or FILE.csv:COLUMN
    const auto colon = reference.rfind(':');
    const bool has_column = colon != std::string_view::npos && colon > reference.rfind(".csv");
    const auto file = has_column ? reference.substr(0, colon) : reference;
    const auto column = has_column ? reference.substr(colon + 1) : std::string_view{};
    return select_column(read_spectra_csv(std::string(file)), column, file);
  }
  const auto slash = reference.find('/');
  const auto name = reference.substr(0, slash);
  const auto column =
      slash == std::string_view::npos ? std::string_view{} : reference.substr(slash + 1);
  const CatalogueEntry* entry = find_entry(name);
  if (entry == nullptr) {
    throw Error({.field = std::string(name),
                 .expected = "a built-in name (" + catalogue_names() + ") or a .csv file"},
                "unknown spectrum");
  }
  return select_column(read_spectra_csv(data_file(entry->file), entry->unit), column, entry->name);
}

Spectrum load_spectrum(std::string_view reference) {
  auto spectra = load_spectra(reference);
  if (spectra.size() != 1) {
    std::string names;
    for (const auto& s : spectra)
      names += (names.empty() ? "" : ", ") + s.name();
    throw Error({.field = std::string(reference),
                 .expected = "a single spectrum: pick a column with NAME/COLUMN or FILE:COLUMN",
                 .got = std::to_string(spectra.size()) + " columns (" + names + ")"},
                "reference names several spectra");
  }
  return std::move(spectra.front());
}

}  // namespace rv::spectral
