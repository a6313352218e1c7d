#pragma once
// The built-in spectral library: reference tables copied into calib/data/spectra with their
// provenance (calib/data/PROVENANCE.md), loaded by name at run time.
//
// A reference is one of
//   NAME            a built-in table (all its columns), e.g. "d65", "colorchecker-babelcolor"
//   NAME/COLUMN     one column of it, e.g. "nikon-d70/g", "colorchecker-ohta/dark_skin"
//   FILE.csv        a user table in the same CSV format (all columns)
//   FILE.csv:COLUMN one column of a user table
#include <string>
#include <string_view>
#include <vector>

#include "rv/spectral/spectrum.hpp"

namespace rv::spectral {

enum class SpectrumKind { reflectance, illuminant, colour_matching, camera_sensitivity };

struct CatalogueEntry {
  std::string name;  // e.g. "nikon-d70"
  std::string file;  // relative to the data directory, e.g. "spectra/…csv"
  SpectrumKind kind;
  std::string unit;         // "1" (reflectance factor), "relative" (SPD, sensitivity)
  std::string description;  // one line for `rview spectrum list`
};

const std::vector<CatalogueEntry>& catalogue();
std::string to_string(SpectrumKind kind);

// Loads every spectrum a reference names (one for NAME/COLUMN and FILE:COLUMN).
std::vector<Spectrum> load_spectra(std::string_view reference);

// Loads a reference that must name exactly one spectrum; rv::Error listing the columns
// otherwise (e.g. "colorchecker-babelcolor has 24 columns: pick one with NAME/COLUMN").
Spectrum load_spectrum(std::string_view reference);

}  // namespace rv::spectral
