#pragma once
// The front-surface mirror's reflectance, divided out of the unwarped radiance (issue 8):
//   R_k(θ) = R0_k · F(θ) / F(0),
// R0_k the band's reflectance at normal incidence (the mirror maker's certificate; default
// 0.915, bare evaporated aluminium across the visible, Rakić et al., Appl. Opt. 37, 5271
// (1998), Fig. 6) and F the unpolarised Fresnel reflectance of an absorbing medium (Born &
// Wolf, Principles of Optics, 7th ed., §14.2):
//   r_s = (cos θ − q) / (cos θ + q),  r_p = (N² cos θ − q) / (N² cos θ + q),
//   q = √(N² − sin² θ),  F = (|r_s|² + |r_p|²) / 2,
// with N = 1.0 + 6.7 i, a representative index of aluminium in the visible. Only the ratio
// F(θ)/F(0) is used: over 0.6–1.2 for n and 5–7.3 for k it changes by less than 0.1 % at
// the 51° the rim is seen at, so the choice of N hardly matters while R0 carries the level.
// A protected (overcoated) mirror needs its certificate's R0 and a thin-film model that this
// leaves out (docs/reference/unwarping.md).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rv::unwarp {

inline constexpr double kDefaultMirrorReflectance = 0.915;
// Relative standard uncertainty given to R0 when it is the default rather than a certificate.
inline constexpr double kDefaultMirrorReflectanceRelSigma = 0.01;

// F(θ)/F(0) for N = 1.0 + 6.7 i; θ in [0, π/2] (rv::Error outside or not finite).
double fresnel_angle_factor(double incidence_rad);

struct MirrorReflectance {
  double r0 = kDefaultMirrorReflectance;
  double r0_rel_sigma = kDefaultMirrorReflectanceRelSigma;
  std::string source = "default: bare evaporated aluminium, 0.915 (Rakic et al. 1998)";
  double at(double incidence_rad) const { return r0 * fresnel_angle_factor(incidence_rad); }
};

// "0.915" or "0.915:0.005" (value:sigma, absolute); rv::Error naming `field` unless
// 0 < R0 ≤ 1 and 0 ≤ σ < R0.
MirrorReflectance parse_mirror_reflectance(const std::string& text, const std::string& field);

// {r0, r0_rel_sigma, source}: how the unwarp and the bundle record the reflectance used.
nlohmann::json to_json(const MirrorReflectance& reflectance);

}  // namespace rv::unwarp
