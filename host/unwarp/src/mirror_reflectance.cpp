#include "rv/unwarp/mirror_reflectance.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include "rv/core/error.hpp"
#include "rv/core/parse.hpp"

namespace rv::unwarp {
namespace {

double fresnel_unpolarised(double theta) {
  const std::complex<double> n(1.0, 6.7);
  const double c = std::cos(theta), s = std::sin(theta);
  const std::complex<double> n2 = n * n;
  const std::complex<double> q = std::sqrt(n2 - s * s);
  const std::complex<double> rs = (c - q) / (c + q);
  const std::complex<double> rp = (n2 * c - q) / (n2 * c + q);
  return 0.5 * (std::norm(rs) + std::norm(rp));
}

}  // namespace

double fresnel_angle_factor(double incidence_rad) {
  if (!(incidence_rad >= 0.0 && incidence_rad <= 0.5 * std::numbers::pi))
    throw Error({.field = "incidence angle",
                 .expected = "0 to pi/2 rad",
                 .got = std::to_string(incidence_rad)},
                "mirror reflectance outside its domain");
  static const double f0 = fresnel_unpolarised(0.0);
  return fresnel_unpolarised(incidence_rad) / f0;
}

MirrorReflectance parse_mirror_reflectance(const std::string& text, const std::string& field) {
  MirrorReflectance r;
  const auto colon = text.find(':');
  const auto bad = [&] {
    return Error({.field = field,
                  .expected = "R0 or R0:SIGMA with 0 < R0 <= 1, 0 <= SIGMA < R0",
                  .got = "'" + text + "'"},
                 "invalid mirror reflectance");
  };
  double value = 0, sigma = 0;
  try {
    value = parse_finite_double(text.substr(0, colon), {.field = field});
    sigma = colon == std::string::npos
                ? 0.0
                : parse_finite_double(text.substr(colon + 1), {.field = field});
  } catch (const Error&) {
    throw bad();
  }
  if (!(value > 0.0 && value <= 1.0 && sigma >= 0.0 && sigma < value))
    throw bad();
  r.r0 = value;
  r.r0_rel_sigma = sigma / value;
  r.source = "given: " + text;
  return r;
}

nlohmann::json to_json(const MirrorReflectance& r) {
  return {{"r0", r.r0}, {"r0_rel_sigma", r.r0_rel_sigma}, {"source", r.source}};
}

}  // namespace rv::unwarp
