#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/spectral/band.hpp"
#include "rv/spectral/band_average.hpp"
#include "rv/spectral/spectral_library.hpp"

using namespace rv::spectral;

namespace {

// --- An independent hand computation, sharing no code with the library. ---
struct Table {
  std::vector<std::string> names;
  std::vector<double> wl;
  std::vector<std::vector<double>> columns;
};

Table read_table(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  Table t;
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  std::string cell;
  std::getline(header, cell, ',');
  while (std::getline(header, cell, ','))
    t.names.push_back(cell);
  t.columns.resize(t.names.size());
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::getline(row, cell, ',');
    t.wl.push_back(std::stod(cell));
    for (auto& column : t.columns) {
      std::getline(row, cell, ',');
      column.push_back(std::stod(cell));
    }
  }
  return t;
}

double lerp_at(const Table& t, std::size_t column, double x) {
  std::size_t i = 0;
  while (i + 2 < t.wl.size() && t.wl[i + 1] < x)
    ++i;
  const double f = (x - t.wl[i]) / (t.wl[i + 1] - t.wl[i]);
  return t.columns[column][i] * (1 - f) + t.columns[column][i + 1] * f;
}

// Trapezoid at step h of a function over [lo, hi].
template <class F>
double trapezoid(F f, double lo, double hi, double h) {
  const int n = static_cast<int>(std::lround((hi - lo) / h));
  double sum = 0.5 * (f(lo) + f(hi));
  for (int i = 1; i < n; ++i)
    sum += f(lo + i * h);
  return sum * h;
}

// The integrand ρ·E·r is a cubic between data knots, which all lie on the 1-nm grid, so by
// Euler–Maclaurin T(h) = I + c₁h² + c₂h⁴ exactly; two Richardson steps (Romberg with 1, ½
// and ¼ nm) remove both terms and leave I up to rounding.
template <class F>
double romberg_from_1nm(F f, double lo, double hi) {
  const double t1 = trapezoid(f, lo, hi, 1.0);
  const double t2 = trapezoid(f, lo, hi, 0.5);
  const double t4 = trapezoid(f, lo, hi, 0.25);
  return (64.0 * t4 - 20.0 * t2 + t1) / 45.0;
}

}  // namespace

TEST_CASE("ColorChecker × D70 under D65 matches an independent 1-nm hand computation") {
  const std::string dir = std::string(RV_SOURCE_DATA_DIR) + "/spectra/";
  const Table patches = read_table(dir + "colorchecker-babelcolor-average.csv");
  const Table camera = read_table(dir + "camera-nikon-d70-rgb-sensitivity.csv");
  const Table d65 = read_table(dir + "cie-illuminant-d65.csv");
  REQUIRE(patches.names.size() == 24);
  const double lo = 380.0;  // common range of the three tables
  const double hi = 730.0;

  const auto reflectances = load_spectra("colorchecker-babelcolor");
  const BandSet bands = load_band_set("nikon-d70");
  const Spectrum illuminant = load_spectrum("d65");

  double worst_romberg = 0.0;
  double worst_trapezoid = 0.0;
  for (std::size_t p = 0; p < 24; ++p) {
    for (std::size_t k = 0; k < 3; ++k) {
      const auto weight = [&](double x) { return lerp_at(d65, 0, x) * lerp_at(camera, k, x); };
      const auto numerator = [&](double x) { return lerp_at(patches, p, x) * weight(x); };
      const double hand = romberg_from_1nm(numerator, lo, hi) / romberg_from_1nm(weight, lo, hi);
      const double hand_trapezoid =
          trapezoid(numerator, lo, hi, 1.0) / trapezoid(weight, lo, hi, 1.0);

      const BandAverage got =
          band_average(reflectances[p], bands.bands[k], {.illuminant = &illuminant});
      CHECK(got.range.lo_nm == lo);
      CHECK(got.range.hi_nm == hi);
      worst_romberg = std::max(worst_romberg, std::abs(got.value / hand - 1.0));
      worst_trapezoid = std::max(worst_trapezoid, std::abs(got.value / hand_trapezoid - 1.0));
    }
  }
  // The exact integral against the extrapolated hand computation: rounding only.
  CHECK(worst_romberg < 1e-9);
  // The plain 1-nm trapezoid differs by its h²/12·Σ[f'] term (measured 1.5e-4 for the
  // darkest patches, where the relative error is largest): small, but far above rounding,
  // which shows the 1e-9 agreement above is not a coincidence of identical methods.
  CHECK(worst_trapezoid < 1e-3);
  CHECK(worst_trapezoid > 1e-9);
}

TEST_CASE("band averages of a constant are that constant, with and without illuminant") {
  const Spectrum flat("flat", {300, 900}, {0.37, 0.37});
  const Spectrum a = load_spectrum("a");
  for (const char* set : {"nikon-d700", "hyperspectral:400:700:20"}) {
    for (const auto& band : load_band_set(set).bands) {
      CAPTURE(band.name);
      CHECK(band_average(flat, band).value == doctest::Approx(0.37).epsilon(1e-14));
      CHECK(band_average(flat, band, {.illuminant = &a}).value ==
            doctest::Approx(0.37).epsilon(1e-14));
    }
  }
}

TEST_CASE("the illuminant weight matters: a red-sloped reflectance under A versus D65") {
  // ρ rises with wavelength; illuminant A is redder than D65, so ρ_k(A) > ρ_k(D65) in every
  // band, which the unweighted (seed) formula cannot see.
  const Spectrum ramp("ramp", {380, 780}, {0.1, 0.9});
  const Spectrum a = load_spectrum("a");
  const Spectrum d65 = load_spectrum("d65");
  for (const auto& band : load_band_set("nikon-d70").bands) {
    CAPTURE(band.name);
    CHECK(band_average(ramp, band, {.illuminant = &a}).value >
          band_average(ramp, band, {.illuminant = &d65}).value);
  }
}

TEST_CASE("a spectrum that misses much of a band is refused, a small tail is reported") {
  const BandSet d70 = load_band_set("nikon-d70");
  const Spectrum half("half", {380, 550}, {0.5, 0.5});
  CHECK_THROWS_WITH_AS(band_average(half, d70.band("r")),
                       doctest::Contains("does not cover band 'r'"), rv::Error);
  const Spectrum babel = load_spectrum("colorchecker-babelcolor/white_9.5_(.05_D)");
  const BandAverage red = band_average(babel, d70.band("r"));
  CHECK(red.uncovered_weight_fraction > 0.0);
  CHECK(red.uncovered_weight_fraction < 0.01);
  CHECK_THROWS_AS(band_average(babel, d70.band("r"), {.max_uncovered_fraction = 0.0}), rv::Error);
}

TEST_CASE("a zero illuminant over the band is an error, not a NaN") {
  const Spectrum dark("dark", {380, 780}, {0.0, 0.0});
  const Spectrum grey("grey", {380, 780}, {0.5, 0.5});
  const BandSet d70 = load_band_set("nikon-d70");
  CHECK_THROWS_WITH_AS(band_average(grey, d70.band("g"), {.illuminant = &dark}),
                       doctest::Contains("no weight"), rv::Error);
}

TEST_CASE("LWIR band averaging far from the visible data is refused") {
  const Spectrum visible("visible", {380, 780}, {1.0, 1.0});
  CHECK_THROWS_WITH_AS(band_average(visible, lwir_band_set().bands[0]),
                       doctest::Contains("do not overlap"), rv::Error);
}
