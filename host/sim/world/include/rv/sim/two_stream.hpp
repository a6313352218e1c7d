#pragma once
// The virtual rig's diffuse skylight from its own atmosphere: a delta-Eddington two-stream
// solution for one homogeneous, plane-parallel scattering layer over a Lambertian surface.
//   Delta-Eddington: Joseph, Wiscombe & Weinman (1976), J. Atmos. Sci. 33, 2452–2459 — the
//     forward peak (fraction f = g²) is treated as unscattered: τ' = (1 − ω f) τ,
//     ω' = (1 − f) ω / (1 − ω f), g' = g / (1 + g).
//   Two-stream equations and the Eddington coefficients γ1…γ4: Meador & Weaver (1980),
//     J. Atmos. Sci. 37, 630–643 (its Table 1, Eddington row):
//       dF↑/dτ = γ1 F↑ − γ2 F↓ − ω F₀ γ3 e^{−τ/μ0},  dF↓/dτ = γ2 F↑ − γ1 F↓ + ω F₀ γ4 e^{−τ/μ0},
//       γ1 = [7 − ω(4 + 3g)]/4, γ2 = −[1 − ω(4 − 3g)]/4, γ3 = (2 − 3 g μ0)/4, γ4 = 1 − γ3.
// This is deliberately NOT the pipeline's diffuse model (SPECTRL2's empirical Rayleigh and
// aerosol diffuse terms, Bird & Riordan 1986, eqs. 3-1, 3-5 … 3-7): the sky fill that estimates
// the turbidity from the sky must meet a sky it does not describe exactly.
namespace rv::sim {

// One layer's bulk optical properties.
struct ScatteringLayer {
  double optical_depth = 0.0;             // τ ≥ 0 (extinction)
  double single_scattering_albedo = 1.0;  // ω ∈ [0, 1]
  double asymmetry = 0.0;                 // g ∈ [0, 1) (Henyey–Greenstein-like forward peak)
};

// Rayleigh (ω = 1, g = 0) and aerosol (ω_a, g_a) mixed in one layer:
// τ = τ_R + τ_a, ω = (τ_R + ω_a τ_a) / τ, g = ω_a τ_a g_a / (τ_R + ω_a τ_a).
ScatteringLayer mixed_layer(double rayleigh_optical_depth, double aerosol_optical_depth,
                            double aerosol_single_scattering_albedo, double aerosol_asymmetry);

// Fluxes on horizontal surfaces per unit incident flux normal to the beam at the layer's top.
struct TwoStreamFluxes {
  double direct_down_surface = 0.0;   // μ0 e^{−τ/μ0}: the beam, unscaled optical depth
  double diffuse_down_surface = 0.0;  // everything else reaching the surface (incl. the
                                      // forward peak the delta scaling removed from the beam)
  double up_top = 0.0;                // reflected to space (the layer and the surface)
};

// μ0 ∈ (0, 1] is the cosine of the beam's zenith angle (the world passes 1 / air mass, a
// pseudo-spherical correction); surface_albedo ∈ [0, 1]. rv::Error on bad input. Finite for
// τ up to 1e3; conservative layers (ω' → 1) are solved at ω' ≤ 1 − 1e-9.
TwoStreamFluxes delta_eddington(const ScatteringLayer& layer, double mu0, double surface_albedo);

}  // namespace rv::sim
