#include "rv/sim/aluminium_reflectance.hpp"

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "rv/core/error.hpp"

namespace rv::sim {
namespace {

using Complex = std::complex<double>;

// Rakić et al. 1998, Table 1, aluminium, Lorentz–Drude model (energies in eV).
constexpr double kPlasmaEnergyEv = 14.98;
constexpr double kDrudeStrength = 0.523;
constexpr double kDrudeDampingEv = 0.047;
struct LorentzTerm {
  double strength;
  double resonance_ev;
  double damping_ev;
};
constexpr std::array<LorentzTerm, 4> kLorentzTerms{{
    {0.227, 0.162, 0.333},
    {0.050, 1.544, 0.312},
    {0.166, 1.808, 1.351},
    {0.030, 3.473, 3.382},
}};
// h c in eV nm (CODATA 2018: h = 4.135667696e-15 eV s, c = 299792458 m/s).
constexpr double kPlanckTimesLightEvNm = 1239.8419843320026;

void check_wavelength(double wavelength_nm) {
  if (!(std::isfinite(wavelength_nm) && wavelength_nm >= kAluminiumMinWavelengthNm &&
        wavelength_nm <= kAluminiumMaxWavelengthNm)) {
    throw Error(ErrorContext{.field = "wavelength_nm",
                             .expected = "250 to 2500 nm (aluminium model range)",
                             .got = std::to_string(wavelength_nm)},
                "wavelength outside the aluminium reflectance model");
  }
}

// ε(ω) with the e^{−iωt} convention (Im ε > 0): Rakić et al. 1998, eq. 3 (free electrons,
// Ω_p = √f0 ω_p) plus eq. 4 (bound electrons); the sign of the damping terms is flipped
// with respect to the paper's e^{+iωt} form, which leaves every |r|² unchanged.
Complex aluminium_permittivity(double wavelength_nm) {
  const double omega = kPlanckTimesLightEvNm / wavelength_nm;
  const double plasma2 = kPlasmaEnergyEv * kPlasmaEnergyEv;
  Complex epsilon = 1.0 - kDrudeStrength * plasma2 / (omega * Complex(omega, kDrudeDampingEv));
  for (const LorentzTerm& term : kLorentzTerms) {
    epsilon +=
        term.strength * plasma2 /
        Complex(term.resonance_ev * term.resonance_ev - omega * omega, -omega * term.damping_ev);
  }
  return epsilon;
}

}  // namespace

ComplexIndex aluminium_refractive_index(double wavelength_nm) {
  check_wavelength(wavelength_nm);
  const Complex index = std::sqrt(aluminium_permittivity(wavelength_nm));  // principal root
  return {index.real(), index.imag()};
}

double aluminium_reflectance(double wavelength_nm, double incidence_rad) {
  check_wavelength(wavelength_nm);
  if (!(std::isfinite(incidence_rad) && incidence_rad >= 0.0 &&
        incidence_rad <= 0.5 * std::numbers::pi)) {
    throw Error(ErrorContext{.field = "incidence_rad",
                             .expected = "an angle in [0, pi/2]",
                             .got = std::to_string(incidence_rad)},
                "angle of incidence out of range");
  }
  const Complex epsilon = aluminium_permittivity(wavelength_nm);
  const double cos_i = std::cos(incidence_rad);
  const double sin_i = std::sin(incidence_rad);
  // N cos θ_t = √(ε − sin² θ_i) (Snell: N sin θ_t = sin θ_i), Born & Wolf §14.2.
  const Complex n_cos_t = std::sqrt(epsilon - sin_i * sin_i);
  const Complex r_s = (cos_i - n_cos_t) / (cos_i + n_cos_t);
  const Complex r_p = (epsilon * cos_i - n_cos_t) / (epsilon * cos_i + n_cos_t);
  return 0.5 * (std::norm(r_s) + std::norm(r_p));
}

spectral::Spectrum aluminium_reflectance_spectrum(double incidence_rad, double lo_nm, double hi_nm,
                                                  double step_nm) {
  check_wavelength(lo_nm);
  check_wavelength(hi_nm);
  const std::vector<double> grid = spectral::uniform_grid_nm(lo_nm, hi_nm, step_nm);
  std::vector<double> values;
  values.reserve(grid.size());
  for (const double wavelength_nm : grid) {
    values.push_back(aluminium_reflectance(wavelength_nm, incidence_rad));
  }
  return spectral::Spectrum("aluminium-rakic1998", grid, std::move(values), "1",
                            "built-in: Rakic et al. 1998 Lorentz-Drude aluminium + Fresnel");
}

}  // namespace rv::sim
