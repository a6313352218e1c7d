#pragma once
// The SPECTRL2 data table: 122 wavelengths from 300 to 4000 nm with the extraterrestrial
// spectral irradiance at the mean Earth–Sun distance and the absorption coefficients of
// water vapour, ozone and the uniformly mixed gases (Bird & Riordan 1986, Table 1; the same
// values as NREL's spectrl2_2.c).
#include <array>
#include <cstddef>

namespace rv::atmosphere::detail {

inline constexpr std::size_t kSpectrl2Wavelengths = 122;

struct Spectrl2Table {
  std::array<double, kSpectrl2Wavelengths> wavelength_nm;
  std::array<double, kSpectrl2Wavelengths> extraterrestrial_w_m2_nm;  // at 1 AU
  std::array<double, kSpectrl2Wavelengths> water_vapour_per_cm;       // a_w(λ), cm⁻¹
  std::array<double, kSpectrl2Wavelengths> ozone_per_atm_cm;          // a_o(λ), (atm-cm)⁻¹
  std::array<double, kSpectrl2Wavelengths> mixed_gas_per_air_mass;    // a_u(λ)
};

const Spectrl2Table& spectrl2_table();

}  // namespace rv::atmosphere::detail
