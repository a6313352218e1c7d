#pragma once
// The composite's error budget (issue 21): every uncertain input of the composite carried to
// the vehicle's and the background's mean radiance on the final grid and to their Weber
// contrast C = (L_v − L_b) / L_b, term by term (docs/reference/compositing.md, "Error
// budget").
//
// Both means are linear in the eye-grid composite O (compositor.hpp),
//   L_v = Σ_q a_q O_q,  L_b = Σ_q b_q O_q,
// with a, b the adjoint of the blur and decimation (eye_sampling.hpp) applied to the final
// regions' indicators over their pixel counts (the Gaussian is symmetric: its adjoint is
// itself, exactly away from the image's border). Per band, with
//   O = m B + (1 − m) [(1 − α)(r (B − P) + P) + τ V + α P],
// the terms are
//   render noise      V and α per pixel (σ_V, σ_α and their covariance from the render,
//                     independent between pixels): Var(L_v) = Σ a² (1 − m)² [τ² σ_V²
//                     − 2 τ c cov + c² σ_α²], c = r (B − P), and alike for L_b and their
//                     covariance — the noise that survives the eye's blur and decimation;
//   atmosphere        τ and P at the vehicle's range with their covariance (PathModel);
//   shadow            the shadow ratio's systematic error: δr = −(1 − r) ε for the physical
//                     shadow (ε its sky estimate's relative σ in the umbra), δr = (1 − v_sun)
//                     σ_ratio for the empirical one;
//   lighting scale    the bundle's radiometric scale (σ of its horizontal irradiance, relative),
//                     which scales V;
//   photograph scale  the at-range camera's (its responsivity's and shutter ratio's σ), which
//                     scales B and P.
// A scale common to both calibrations (the integrating source's certificate, when both were
// calibrated against one source) cancels in C and is not a term. Terms are independent of
// each other; σ_C² = Σ_t g_tᵀ Σ_t g_t with g = (1 / L_b, −L_v / L_b²). The luminance contrast
// through the colour calibration's Y row adds the row's own covariance (colour_calibration);
// its other terms take each band's error as fully correlated across bands (an upper bound
// where they are not).
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/composite/compositor.hpp"
#include "rv/composite/terrain_shadow.hpp"
#include "rv/image/radiance_image.hpp"

namespace rv::composite {

// The uncertain inputs of one band. NaN: unknown (the term is listed as not evaluated).
struct BandUncertainty {
  double variance_transmittance = 0, variance_path_radiance = 0,
         covariance = 0;                 // at the vehicle's range
  double shadow_relative_sigma = 0;      // physical: ε as above
  double empirical_ratio_sigma = 0;      // empirical: σ of the marked patches' ratio
  double lighting_relative_sigma = 0;    // the bundle's scale
  double photograph_relative_sigma = 0;  // the at-range calibration's scale
};

// The luminance Y = Σ_k y_k L_k (the colour model's Y row over its input scale) and the row's
// covariance, when the scene has a colour calibration.
struct LuminanceRow {
  std::array<double, 3> y{};
  std::optional<std::array<std::array<double, 3>, 3>> covariance{};
};

struct BudgetInputs {
  const image::RadianceImage* background = nullptr;  // eye grid: the photograph (bands R, G, B)
  // The render's window (premultiplied bands, "coverage", "sigma.<band>", "sigma.coverage",
  // "covariance.<band>"), at (x0, y0) of the eye grid.
  const image::RadianceImage* vehicle = nullptr;
  std::size_t vehicle_x0 = 0, vehicle_y0 = 0;
  const ShadowField* shadow = nullptr;  // or null
  // Per band: the empirical ratio when it sets the shadow's depth (compositor.hpp:
  // r = 1 − (1 − v_sun)(1 − ratio)); empty for the physical shadow.
  std::vector<double> empirical_ratio{};
  const std::vector<float>* vegetation = nullptr;  // eye grid, or null
  AirToVehicle air{};
  std::vector<BandUncertainty> bands{};  // one per background band
  double blur_sigma_px = 0;
  // The final grid's coverage (blurred and decimated) and the noise-free final image.
  const image::RadianceImage* final_image = nullptr;
  const std::vector<float>* final_coverage = nullptr;
  std::optional<LuminanceRow> luminance{};
};

// composite.json's "error_budget": per band {"vehicle_radiance", "background_radiance",
// "contrast"} each {value, sigma, terms {name: σ or null}}, the terms' inputs, and with a
// luminance row "Y" likewise with colour_calibration. rv::Error when the planes the render
// noise needs are missing or sizes disagree. Without contrast regions: {"note"}.
nlohmann::json error_budget(const BudgetInputs& inputs);

}  // namespace rv::composite
