// SPECTRL2 against the reference spectra of NREL's C code (tests/data/spectrl2-example-
// spectra.csv, from pvlib's test data; inputs from its README): extraterrestrial, diffuse,
// direct normal and global, W m⁻² µm⁻¹ at 0.3 … 4.0 µm.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rv/atmosphere/spectrl2.hpp"

namespace {

struct ReferenceRow {
  double wavelength_um, diffuse, direct, extraterrestrial, global;
};

std::vector<ReferenceRow> read_reference() {
  const std::string path = std::string(RV_TEST_DATA_DIR) + "/spectrl2-example-spectra.csv";
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "cannot open " << path);
  std::string line;
  std::getline(in, line);
  REQUIRE(line == ",wavelength,specdif,specdir,specetr,specglo");
  std::vector<ReferenceRow> rows;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(cells, cell, ','))
      v.push_back(std::stod(cell));
    REQUIRE(v.size() == 6);
    rows.push_back({v[1], v[2], v[3], v[4], v[5]});
  }
  return rows;
}

rv::atmosphere::Spectrl2Input reference_input() {
  rv::atmosphere::Spectrl2Input in;
  in.relative_air_mass = 1.4899535986910446;
  in.apparent_zenith_deg = 47.912086486816406;
  in.incidence_deg = 47.91208648681641;
  in.tilt_deg = 0.0;
  in.ground_albedo = 0.2;
  in.pressure_pa = 101300.0;
  in.ozone_atm_cm = 0.344;
  in.precipitable_water_cm = 1.42;
  in.aerosol_turbidity_500nm = 0.1;
  in.day_of_year = 75;
  return in;
}

// Largest relative error over the wavelengths whose reference value is not ~0. The
// reference holds float32 values (relative resolution 6e-8); values below 1e-3 W m⁻² µm⁻¹
// (the 2.6–2.8 µm water band, where the reference is 1e-12 … 3e-6) carry only round-off of
// exp() of large optical depths and are compared absolutely instead.
double max_relative_error(const std::vector<double>& model_w_m2_nm,
                          const std::vector<ReferenceRow>& rows, double ReferenceRow::*column,
                          int& excluded) {
  double worst = 0.0;
  excluded = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double reference = rows[i].*column;
    const double model = model_w_m2_nm[i] * 1000.0;  // W m⁻² nm⁻¹ → W m⁻² µm⁻¹
    REQUIRE(std::isfinite(model));
    if (reference < 1e-3) {
      ++excluded;
      CHECK(std::abs(model - reference) < 1e-6);
      continue;
    }
    worst = std::max(worst, std::abs(model - reference) / reference);
  }
  return worst;
}

}  // namespace

TEST_CASE("spectrl2 reproduces the NREL reference spectra per wavelength") {
  const std::vector<ReferenceRow> rows = read_reference();
  REQUIRE(rows.size() == 122);
  const rv::atmosphere::Spectrl2Spectra s = rv::atmosphere::spectrl2(reference_input());
  REQUIRE(s.wavelength_nm.size() == 122);
  for (std::size_t i = 0; i < rows.size(); ++i)
    REQUIRE(s.wavelength_nm[i] == doctest::Approx(rows[i].wavelength_um * 1000.0).epsilon(1e-6));

  int excluded = 0;
  // The issue asks for 0.5 %. The reference was computed in float32 (the C code's floats,
  // float32 inputs and output): the same equations in double agree with it to 4.1e-6 at
  // worst (diffuse), so 1e-5 passes with margin and still catches a wrong table entry or a
  // wrong constant in any equation (the report's 1.335 in eq. 2-4 alone moves 300 nm by 3e-4).
  constexpr double kTolerance = 1e-5;
  const double etr =
      max_relative_error(s.extraterrestrial, rows, &ReferenceRow::extraterrestrial, excluded);
  MESSAGE("extraterrestrial max relative error " << etr);
  CHECK(excluded == 0);
  CHECK(etr < kTolerance);
  const double direct = max_relative_error(s.direct_normal, rows, &ReferenceRow::direct, excluded);
  MESSAGE("direct normal max relative error " << direct << " (" << excluded << " ~0 excluded)");
  CHECK(excluded == 3);
  CHECK(direct < kTolerance);
  const double diffuse =
      max_relative_error(s.diffuse_horizontal, rows, &ReferenceRow::diffuse, excluded);
  MESSAGE("diffuse max relative error " << diffuse << " (" << excluded << " ~0 excluded)");
  CHECK(excluded == 3);
  CHECK(diffuse < kTolerance);
  const double global =
      max_relative_error(s.global_on_plane, rows, &ReferenceRow::global, excluded);
  MESSAGE("global max relative error " << global << " (" << excluded << " ~0 excluded)");
  CHECK(excluded == 3);
  CHECK(global < kTolerance);
  // Tilt 0: the plane is the horizontal.
  for (std::size_t i = 0; i < rows.size(); ++i)
    CHECK(s.global_on_plane[i] == doctest::Approx(s.global_horizontal[i]).epsilon(1e-12));
}

TEST_CASE("spectrl2 integrated irradiances match the reference spectra's integrals") {
  const std::vector<ReferenceRow> rows = read_reference();
  const rv::atmosphere::Spectrl2Spectra s = rv::atmosphere::spectrl2(reference_input());
  double reference_direct = 0.0, reference_global = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double dl = rows[i].wavelength_um - rows[i - 1].wavelength_um;
    reference_direct += 0.5 * dl * (rows[i].direct + rows[i - 1].direct);
    reference_global += 0.5 * dl * (rows[i].global + rows[i - 1].global);
  }
  const double direct =
      rv::atmosphere::spectrl2_spectrum(s, s.direct_normal, "direct_normal").integral();
  const double global =
      rv::atmosphere::spectrl2_spectrum(s, s.global_on_plane, "global").integral();
  MESSAGE("direct normal " << direct << " W/m2, global " << global << " W/m2");
  // Trapezoid of the same samples: equal to the per-wavelength agreement (1e-5).
  CHECK(direct == doctest::Approx(reference_direct).epsilon(1e-5));
  CHECK(global == doctest::Approx(reference_global).epsilon(1e-5));
}
