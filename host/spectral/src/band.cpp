#include "rv/spectral/band.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "rv/core/error.hpp"
#include "rv/core/parse.hpp"
#include "rv/spectral/spectral_library.hpp"
#include "rv/spectral/spectrum_csv.hpp"

namespace rv::spectral {
namespace {

// The identity function λ as a spectrum over [lo, hi]: ∫ λ r dλ is then an exact product.
Spectrum wavelength_ramp(double lo_nm, double hi_nm) {
  return Spectrum("wavelength", {lo_nm, hi_nm}, {lo_nm, hi_nm}, "nm", "built-in");
}

std::string format_nm(double nm) {
  const double rounded = std::round(nm);
  if (std::abs(nm - rounded) < 1e-9)
    return std::to_string(static_cast<long long>(rounded));
  return std::to_string(nm);
}

}  // namespace

std::string to_string(BandSetKind kind) {
  switch (kind) {
    case BandSetKind::camera_rgb:
      return "camera-rgb";
    case BandSetKind::hyperspectral:
      return "hyperspectral";
    case BandSetKind::lwir:
      return "lwir";
    case BandSetKind::custom:
      return "custom";
  }
  return "unknown";
}

double Band::centre_nm() const {
  const Spectrum ramp = wavelength_ramp(response.min_nm(), response.max_nm());
  const std::array<const Spectrum*, 2> factors{&ramp, &response};
  return integrate_product(factors, response.min_nm(), response.max_nm()) / response.integral();
}

const Band& BandSet::band(std::string_view band_name) const {
  for (const auto& b : bands) {
    if (b.name == band_name)
      return b;
  }
  std::string names;
  for (const auto& b : bands)
    names += (names.empty() ? "" : ", ") + b.name;
  throw Error({.field = std::string(band_name), .expected = "one of " + names},
              "band set '" + name + "' has no such band");
}

Band make_band(std::string name, Spectrum response) {
  for (std::size_t i = 0; i < response.size(); ++i) {
    if (response.values()[i] < 0.0) {
      throw Error({.file = response.source(), .field = name, .expected = "a response ≥ 0"},
                  "negative response at " + std::to_string(response.wavelengths_nm()[i]) + " nm");
    }
  }
  if (!(response.integral() > 0.0)) {
    throw Error({.file = response.source(), .field = name, .expected = "a positive response"},
                "band response is zero everywhere");
  }
  return Band{std::move(name), std::move(response)};
}

BandSet camera_rgb_band_set(std::string name, std::vector<Spectrum> rgb_sensitivities) {
  if (rgb_sensitivities.size() != 3) {
    throw Error({.field = name,
                 .expected = "three sensitivity curves (r, g, b)",
                 .got = std::to_string(rgb_sensitivities.size())},
                "a camera RGB band set needs three curves");
  }
  BandSet set{std::move(name), BandSetKind::camera_rgb, {}};
  for (auto& s : rgb_sensitivities) {
    std::string band_name = s.name();
    set.bands.push_back(make_band(std::move(band_name), std::move(s)));
  }
  return set;
}

BandSet hyperspectral_band_set(double first_nm, double last_nm, double step_nm) {
  if (!(step_nm > 0.0) || !(last_nm >= first_nm) || !(first_nm > 0.0)) {
    throw Error({.field = "hyperspectral", .expected = "0 < FIRST ≤ LAST, STEP > 0"},
                "invalid hyperspectral band set " + std::to_string(first_nm) + ":" +
                    std::to_string(last_nm) + ":" + std::to_string(step_nm));
  }
  BandSet set{
      "hyperspectral:" + format_nm(first_nm) + ":" + format_nm(last_nm) + ":" + format_nm(step_nm),
      BandSetKind::hyperspectral,
      {}};
  const std::vector<double> centres = uniform_grid_nm(first_nm, last_nm + 0.5 * step_nm, step_nm);
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const double centre = centres[i];
    if (centre > last_nm + 1e-9)
      break;
    // The end bands are half triangles, so that the set covers exactly FIRST–LAST: a table
    // measured from FIRST to LAST (e.g. 400–700 nm) is enough for every band, and the sum of
    // the responses is still 1 everywhere in between. One band (FIRST = LAST) is a full one.
    const bool first = i == 0 && centres.size() > 1 && centre + step_nm <= last_nm + 1e-9;
    const bool last = i + 1 == centres.size() || centres[i + 1] > last_nm + 1e-9;
    std::vector<double> nm{centre - step_nm, centre, centre + step_nm};
    std::vector<double> value{0.0, 1.0, 0.0};
    if (first) {
      nm.erase(nm.begin());
      value.erase(value.begin());
    } else if (last && i > 0) {
      nm.pop_back();
      value.pop_back();
    }
    Spectrum triangle("b" + format_nm(centre), nm, value, "relative", "built-in");
    set.bands.push_back(make_band(triangle.name(), triangle));
  }
  return set;
}

BandSet lwir_band_set() {
  Spectrum response("lwir", {7500.0, 8000.0, 14000.0, 14500.0}, {0.0, 1.0, 1.0, 0.0}, "relative",
                    "built-in nominal");
  return BandSet{"lwir", BandSetKind::lwir, {make_band("lwir", std::move(response))}};
}

BandSet load_band_set(std::string_view reference) {
  if (reference == "lwir")
    return lwir_band_set();
  if (reference.starts_with("hyperspectral:")) {
    std::string list(reference.substr(std::string_view("hyperspectral:").size()));
    std::replace(list.begin(), list.end(), ':', ',');
    const auto values = parse_double_list(list, 3, {.field = "hyperspectral:FIRST:LAST:STEP"});
    return hyperspectral_band_set(values[0], values[1], values[2]);
  }
  auto spectra = load_spectra(reference);
  const bool is_camera = [&] {
    for (const auto& entry : catalogue()) {
      if (entry.name == reference)
        return entry.kind == SpectrumKind::camera_sensitivity;
    }
    return false;
  }();
  if (is_camera)
    return camera_rgb_band_set(std::string(reference), std::move(spectra));
  BandSet set{std::string(reference), BandSetKind::custom, {}};
  for (auto& s : spectra) {
    std::string band_name = s.name();
    set.bands.push_back(make_band(std::move(band_name), std::move(s)));
  }
  return set;
}

}  // namespace rv::spectral
