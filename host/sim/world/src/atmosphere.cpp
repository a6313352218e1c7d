#include "rv/sim/atmosphere.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "rv/core/error.hpp"

namespace rv::sim {
namespace {

// Serdyuchenko et al. (2014), 233 K, averaged over 10 nm bins [360 + 10 i, 370 + 10 i) nm;
// m² per molecule. Bin averages as tabulated in Bruneton's "Precomputed Atmospheric
// Scattering" demo (2017, BSD-3), which cites the IUP Bremen o3spectra2011 data set.
constexpr double kOzoneFirstBinCentreNm = 365.0;
constexpr double kOzoneBinWidthNm = 10.0;
constexpr std::array<double, 48> kOzoneCrossSectionM2 = {
    1.18e-27,  2.182e-28, 2.818e-28, 6.636e-28, 1.527e-27, 2.763e-27, 5.52e-27,  8.451e-27,
    1.582e-26, 2.316e-26, 3.669e-26, 4.924e-26, 7.752e-26, 9.016e-26, 1.48e-25,  1.602e-25,
    2.139e-25, 2.755e-25, 3.091e-25, 3.5e-25,   4.266e-25, 4.672e-25, 4.398e-25, 4.701e-25,
    5.019e-25, 4.305e-25, 3.74e-25,  3.215e-25, 2.662e-25, 2.238e-25, 1.852e-25, 1.473e-25,
    1.209e-25, 9.423e-26, 7.455e-26, 6.566e-26, 5.105e-26, 4.15e-26,  4.228e-26, 3.237e-26,
    2.451e-26, 2.801e-26, 2.534e-26, 1.624e-26, 1.465e-26, 2.078e-26, 1.383e-26, 7.105e-27};
constexpr double kOzoneTaperEndNm = 900.0;
constexpr double kDobsonUnitMoleculesPerM2 = 2.687e20;
constexpr double kStandardPressureHpa = 1013.25;

void require_wavelength(double wavelength_nm, const char* what) {
  if (!std::isfinite(wavelength_nm) || wavelength_nm <= 0.0) {
    throw Error({.field = "wavelength_nm",
                 .expected = "a finite wavelength > 0 nm",
                 .got = std::to_string(wavelength_nm)},
                what);
  }
}

}  // namespace

double kasten_young_air_mass(double zenith_deg) {
  if (!std::isfinite(zenith_deg) || zenith_deg < 0.0 || zenith_deg > 90.0) {
    throw Error({.field = "zenith_deg",
                 .expected = "a solar zenith angle in [0, 90] degrees",
                 .got = std::to_string(zenith_deg)},
                "air mass undefined");
  }
  // Kasten & Young (1989) eq. (3): m = 1 / [cos Z + 0.50572 (96.07995° − Z)^−1.6364].
  const double zenith_rad = zenith_deg * (std::numbers::pi / 180.0);
  return 1.0 / (std::cos(zenith_rad) + 0.50572 * std::pow(96.07995 - zenith_deg, -1.6364));
}

double rayleigh_optical_depth(double wavelength_nm, double pressure_hpa) {
  require_wavelength(wavelength_nm, "Rayleigh optical depth undefined");
  // Bodhaine et al. (1999) eq. (30), λ in µm, US standard atmosphere at 1013.25 hPa, 360 ppm
  // CO2: τ_R = 0.0021520 (1.0455996 − 341.29061 λ⁻² − 0.90230850 λ²) /
  //                        (1 + 0.0027059889 λ⁻² − 85.968563 λ²).
  const double um = wavelength_nm * 1e-3;
  const double um2 = um * um;
  const double inv_um2 = 1.0 / um2;
  const double tau_sea_level = 0.0021520 * (1.0455996 - 341.29061 * inv_um2 - 0.90230850 * um2) /
                               (1.0 + 0.0027059889 * inv_um2 - 85.968563 * um2);
  return tau_sea_level * pressure_hpa / kStandardPressureHpa;
}

double aerosol_optical_depth(double wavelength_nm, double beta, double alpha) {
  require_wavelength(wavelength_nm, "aerosol optical depth undefined");
  return beta * std::pow(wavelength_nm / 1000.0, -alpha);
}

double ozone_cross_section_m2(double wavelength_nm) {
  require_wavelength(wavelength_nm, "ozone cross-section undefined");
  const double last_centre_nm =
      kOzoneFirstBinCentreNm +
      kOzoneBinWidthNm * static_cast<double>(kOzoneCrossSectionM2.size() - 1);
  if (wavelength_nm <= kOzoneFirstBinCentreNm)
    return kOzoneCrossSectionM2.front();
  if (wavelength_nm >= kOzoneTaperEndNm)
    return 0.0;
  if (wavelength_nm >= last_centre_nm) {
    return kOzoneCrossSectionM2.back() * (kOzoneTaperEndNm - wavelength_nm) /
           (kOzoneTaperEndNm - last_centre_nm);
  }
  const double position = (wavelength_nm - kOzoneFirstBinCentreNm) / kOzoneBinWidthNm;
  const auto i = static_cast<std::size_t>(position);
  const double t = position - static_cast<double>(i);
  return kOzoneCrossSectionM2[i] + t * (kOzoneCrossSectionM2[i + 1] - kOzoneCrossSectionM2[i]);
}

double ozone_optical_depth(double wavelength_nm, double ozone_column_du) {
  return ozone_cross_section_m2(wavelength_nm) * ozone_column_du * kDobsonUnitMoleculesPerM2;
}

double direct_transmittance(double wavelength_nm, double air_mass,
                            const AtmosphereParameters& atmosphere) {
  const double tau =
      rayleigh_optical_depth(wavelength_nm, atmosphere.pressure_hpa) +
      aerosol_optical_depth(wavelength_nm, atmosphere.angstrom_beta, atmosphere.angstrom_alpha) +
      ozone_optical_depth(wavelength_nm, atmosphere.ozone_column_du);
  const double transmittance = std::exp(-air_mass * tau);
  if (!std::isfinite(transmittance)) {
    throw Error({.field = "air_mass", .got = std::to_string(air_mass)},
                "direct transmittance is not finite");
  }
  return transmittance;
}

}  // namespace rv::sim
