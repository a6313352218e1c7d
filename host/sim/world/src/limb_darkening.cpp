#include "rv/sim/limb_darkening.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "rv/core/error.hpp"
#include "rv/sim/gauss_legendre.hpp"

namespace rv::sim {
namespace {

// Neckel (2005) Table II: a00, a01, a20, a30, a40, a50, a25, a35, a45, a55 for one range.
struct NeckelRange {
  double a00, a01, a20, a30, a40, a50, a25, a35, a45, a55;
};
constexpr NeckelRange kUltraviolet{0.35601, -0.085217, -0.67237,  0.18696,  0.00038,
                                   0.01373, 0.003589,  -0.002415, 0.000897, -0.000200};
constexpr NeckelRange kViolet{0.09900, 0.010643, -2.80511,  3.32780,  -2.17878,
                              0.58825, 0.024873, -0.029317, 0.018273, -0.004663};
constexpr NeckelRange kVisible{0.75267, -0.265577, -1.89287,  2.42234,  -1.71150,
                               0.49062, 0.012582,  -0.017117, 0.011977, -0.003347};
// (a55 = −0.003347 for 422.57–1100 nm: with this sign the two fits meet at 422.57 nm to 1e-4
// in every A_k, and I(μ) agrees with the tabulated fits of Neckel & Labs 1994 to 0.7 % at
// μ = 0.5; a public transcription with +0.003347 misses both by several per cent.)
constexpr double kUltravioletEndNm = 372.98;
constexpr double kVioletStartNm = 385.0;
constexpr double kVisibleStartNm = 422.57;

// Neckel (2005) eqs. (5)–(6), λ in µm: A0 = a00 + a01/λ, A1 = a10 + a11/λ + a15/λ⁵,
// A_k = a_k0 + a_k5/λ⁵ (k = 2…5), with a10, a11, a15 fixed so that Σ A_k = 1.
LimbDarkeningCoefficients evaluate(const NeckelRange& r, double wavelength_nm) {
  const double inv_um = 1000.0 / wavelength_nm;
  const double inv_um5 = std::pow(inv_um, 5);
  const double a10 = 1.0 - (r.a00 + r.a20 + r.a30 + r.a40 + r.a50);
  const double a11 = -r.a01;
  const double a15 = -(r.a25 + r.a35 + r.a45 + r.a55);
  return {r.a00 + r.a01 * inv_um,  a10 + a11 * inv_um + a15 * inv_um5,
          r.a20 + r.a25 * inv_um5, r.a30 + r.a35 * inv_um5,
          r.a40 + r.a45 * inv_um5, r.a50 + r.a55 * inv_um5};
}

}  // namespace

LimbDarkeningCoefficients neckel_limb_darkening(double wavelength_nm) {
  if (!std::isfinite(wavelength_nm) || wavelength_nm < 300.0 || wavelength_nm > 1100.0) {
    throw Error({.field = "wavelength_nm",
                 .expected = "a wavelength in [300, 1100] nm (Neckel 2005)",
                 .got = std::to_string(wavelength_nm)},
                "limb darkening undefined");
  }
  if (wavelength_nm < kUltravioletEndNm)
    return evaluate(kUltraviolet, wavelength_nm);
  if (wavelength_nm < kVioletStartNm) {
    const auto lo = evaluate(kUltraviolet, kUltravioletEndNm);
    const auto hi = evaluate(kViolet, kVioletStartNm);
    const double t = (wavelength_nm - kUltravioletEndNm) / (kVioletStartNm - kUltravioletEndNm);
    LimbDarkeningCoefficients out{};
    for (std::size_t k = 0; k < kLimbDarkeningTerms; ++k)
      out[k] = lo[k] + t * (hi[k] - lo[k]);
    return out;
  }
  if (wavelength_nm < kVisibleStartNm)
    return evaluate(kViolet, wavelength_nm);
  return evaluate(kVisible, wavelength_nm);
}

double limb_darkening_profile(double wavelength_nm, double mu) {
  if (!std::isfinite(mu) || mu < 0.0 || mu > 1.0) {
    throw Error(
        {.field = "mu", .expected = "cos(heliocentric angle) in [0, 1]", .got = std::to_string(mu)},
        "limb darkening undefined");
  }
  const auto a = neckel_limb_darkening(wavelength_nm);
  double value = 0.0;
  for (std::size_t k = kLimbDarkeningTerms; k-- > 0;)
    value = value * mu + a[k];  // Horner
  return value;
}

std::array<double, kLimbDarkeningTerms> disk_mu_moments_sr(double angular_radius_rad) {
  if (!std::isfinite(angular_radius_rad) || angular_radius_rad <= 0.0 ||
      angular_radius_rad >= std::numbers::pi / 2) {
    throw Error({.field = "angular_radius_rad",
                 .expected = "in (0, π/2)",
                 .got = std::to_string(angular_radius_rad)},
                "disk moments undefined");
  }
  const double sin_alpha = std::sin(angular_radius_rad);
  const double sin2 = sin_alpha * sin_alpha;
  const QuadratureRule rule = gauss_legendre_unit_interval(24);
  std::array<double, kLimbDarkeningTerms> moments{};
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
    const double u = rule.nodes[i];
    const double common = rule.weights[i] * u / std::sqrt(1.0 - sin2 * (1.0 - u * u));
    double power = 1.0;
    for (std::size_t k = 0; k < kLimbDarkeningTerms; ++k) {
      moments[k] += common * power;
      power *= u;
    }
  }
  for (auto& m : moments)
    m *= 2.0 * std::numbers::pi * sin2;
  return moments;
}

double sun_angular_radius_rad(double earth_sun_distance_au) {
  if (!std::isfinite(earth_sun_distance_au) || earth_sun_distance_au <= 0.0) {
    throw Error({.field = "earth_sun_distance_au",
                 .expected = "a finite distance > 0 AU",
                 .got = std::to_string(earth_sun_distance_au)},
                "sun angular radius undefined");
  }
  return 0.2666 * (std::numbers::pi / 180.0) / earth_sun_distance_au;
}

}  // namespace rv::sim
