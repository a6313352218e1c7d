#pragma once
// A coating's reflection and emission as the renderer sees it (issue 10): the BRDF f_r per
// band, a sampling routine with its density, the directional-hemispherical reflectance and
// the directional emissivity.
//
// Frame: every direction is a unit vector in the local shading frame, z along the surface
// normal, pointing away from the surface (wi towards the light, wo towards the viewer).
// Directions below the surface (z <= 0) have f_r = 0 and pdf = 0.
//
// Bands: a Brdf holds its parameters for a fixed list of bands (the render's bands, in the
// order the coating database resolved them); evaluate() fills one value per band. Sampling
// is band-independent (one density for all bands, e.g. a mixture weighted by the
// band-averaged lobe albedos), so one sampled direction serves every band.
#include <cstddef>
#include <span>
#include <string_view>

#include "rv/core/vec3.hpp"

namespace rv::brdf {

struct BrdfSample {
  Vec3 wi{};          // sampled incident direction (unit, local frame)
  double pdf_sr = 0;  // density per steradian of wi; 0 means no sample (wi unused)
};

class Brdf {
 public:
  virtual ~Brdf() = default;

  virtual std::string_view model() const noexcept = 0;
  virtual std::size_t band_count() const noexcept = 0;
  // True when f_r(wi, wo) = f_r(wo, wi) (Helmholtz reciprocity holds for the model).
  virtual bool reciprocal() const noexcept = 0;

  // f_r(wi, wo) in sr⁻¹ for every band; out.size() == band_count(). Finite and >= 0.
  virtual void evaluate(const Vec3& wi, const Vec3& wo, std::span<double> out) const = 0;
  // A direction wi drawn for the outgoing direction wo from two uniforms in [0, 1).
  virtual BrdfSample sample(const Vec3& wo, double u1, double u2) const = 0;
  // The density sample() draws wi with, per steradian.
  virtual double pdf_sr(const Vec3& wi, const Vec3& wo) const = 0;

  // ρ_dh(θ) = ∫ f_r(wi, wo) cos θi dωi over the hemisphere, for wo at cos θ = cos_theta.
  virtual double directional_hemispherical_reflectance(double cos_theta,
                                                       std::size_t band) const = 0;
  // ε(θ) for an opaque coating: Kirchhoff's law, ε(θ) = 1 − ρ_dh(θ).
  virtual double directional_emissivity(double cos_theta, std::size_t band) const {
    return 1.0 - directional_hemispherical_reflectance(cos_theta, band);
  }
};

}  // namespace rv::brdf
