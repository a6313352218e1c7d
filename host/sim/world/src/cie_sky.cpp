#include "rv/sim/cie_sky.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "rv/core/error.hpp"

namespace rv::sim {
namespace {

// ISO 15469:2004 Table 1: gradation groups I–VI (a, b) and indicatrix groups 1–6 (c, d, e).
struct Gradation {
  double a, b;
};
struct Indicatrix {
  double c, d, e;
};
constexpr std::array<Gradation, 6> kGradation{
    {{4.0, -0.70}, {1.1, -0.80}, {0.0, -1.00}, {-1.0, -0.55}, {-1.0, -0.32}, {-1.0, -0.15}}};
constexpr std::array<Indicatrix, 6> kIndicatrix{{{0.0, -1.0, 0.00},
                                                 {2.0, -1.5, 0.15},
                                                 {5.0, -2.5, 0.30},
                                                 {10.0, -3.0, 0.45},
                                                 {16.0, -3.0, 0.30},
                                                 {24.0, -2.8, 0.15}}};
struct StandardType {
  std::size_t gradation;   // 0-based group
  std::size_t indicatrix;  // 0-based group
  const char* description;
};
constexpr std::array<StandardType, 15> kTypes{{
    {0, 0, "overcast, steep gradation, azimuthal uniformity (CIE standard overcast)"},
    {0, 1, "overcast, steep gradation, slight brightening towards the sun"},
    {1, 0, "overcast, moderate gradation, azimuthal uniformity"},
    {1, 1, "overcast, moderate gradation, slight brightening towards the sun"},
    {2, 0, "sky of uniform luminance"},
    {2, 1, "partly cloudy, no gradation towards zenith, slight brightening towards the sun"},
    {2, 2, "partly cloudy, no gradation towards zenith, brighter circumsolar region"},
    {2, 3, "partly cloudy, no gradation towards zenith, distinct solar corona"},
    {3, 1, "partly cloudy, obscured sun"},
    {3, 2, "partly cloudy, brighter circumsolar region"},
    {3, 3, "white-blue sky, distinct solar corona"},
    {4, 3, "CIE standard clear sky, low luminance turbidity"},
    {4, 4, "CIE standard clear sky, polluted atmosphere"},
    {5, 4, "cloudless turbid sky, broad solar corona"},
    {5, 5, "white-blue turbid sky, broad solar corona"},
}};

const StandardType& standard_type(int type) {
  if (type < 1 || type > 15) {
    throw Error({.field = "cie_sky_type",
                 .expected = "a CIE standard sky type 1 to 15",
                 .got = std::to_string(type)},
                "unknown sky type");
  }
  return kTypes[static_cast<std::size_t>(type - 1)];
}

}  // namespace

CieSkyParameters cie_standard_sky(int type) {
  const auto& t = standard_type(type);
  const auto& g = kGradation[t.gradation];
  const auto& i = kIndicatrix[t.indicatrix];
  return {g.a, g.b, i.c, i.d, i.e};
}

const char* cie_standard_sky_description(int type) {
  return standard_type(type).description;
}

double cie_gradation(const CieSkyParameters& p, double cos_zenith) {
  if (!(cos_zenith > 0.0))
    return 1.0;  // lim_{Z→π/2} exp(b / cos Z) = 0 for b < 0
  return 1.0 + p.a * std::exp(p.b / cos_zenith);
}

double cie_indicatrix(const CieSkyParameters& p, double chi_rad) {
  const double cos_chi = std::cos(chi_rad);
  return 1.0 + p.c * (std::exp(p.d * chi_rad) - std::exp(p.d * std::numbers::pi / 2)) +
         p.e * cos_chi * cos_chi;
}

double cie_indicatrix_circumsolar(const CieSkyParameters& p, double chi_rad) {
  return p.c * std::exp(p.d * chi_rad);
}

double cie_relative_luminance(const CieSkyParameters& p, double zenith_rad, double chi_rad,
                              double sun_zenith_rad) {
  if (!std::isfinite(zenith_rad) || !std::isfinite(chi_rad) || !std::isfinite(sun_zenith_rad) ||
      sun_zenith_rad < 0.0 || sun_zenith_rad > std::numbers::pi / 2) {
    throw Error({.field = "sun_zenith_rad",
                 .expected = "finite angles, sun zenith in [0, π/2]",
                 .got = std::to_string(sun_zenith_rad)},
                "CIE relative luminance undefined");
  }
  return cie_indicatrix(p, chi_rad) * cie_gradation(p, std::cos(zenith_rad)) /
         (cie_indicatrix(p, sun_zenith_rad) * cie_gradation(p, 1.0));
}

}  // namespace rv::sim
