#pragma once
// The renderer's built-in validations (issue 10; `rview validate furnace|thermal`), the
// seed's section 2.5 and Table 1 tests, each run on a scene built here from first
// principles, compared with answers derived independently of the integrator.
//
// Furnace (seed §2.5): a perfectly diffuse cube of reflectance R in a uniform field of
// radiance B must look uniformly R·B from every direction (a convex body sees only the
// field; ∫ (R/π) B cos θ dω = R·B). Checked for the reference quadrature (to 1e-6) and the
// sampled estimator (within its stated error), at normal to grazing views, and for a whole
// reference image.
//
// Thermal (Table 1 analogue): a facet at temperature T under a field of brightness
// temperatures T_sky above and T_ground below the horizon. (a) Isothermal: T_sky = T_ground =
// T gives L = ε B(T) + (1 − ε) B(T) = B(T): apparent temperature exactly T for any coating.
// (b) A cold sky: the apparent temperature B⁻¹(L) falls below T by an amount set by the
// reflected field — for a diffuse coating the view factors of sky and ground, F_sky =
// (1 + sin e_n)/2 for a facet whose normal has elevation e_n, for a specular coating the
// field in the mirror direction — so the sign of T_apparent − T depends on the coating and the
// facet's tilt. Both coatings have the same ε at the view angle (the diffuse one's ρ is the
// specular one's ρ_dh there). The predictions use ε(θ) = 1 − ρ_dh(θ) from the coating, the
// share of the reflection from the sky (analytic for the diffuse coating, an independent
// quadrature of the BRDF around the mirror direction for the specular one) and B⁻¹.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/core/error.hpp"

namespace rv::render {

struct FurnaceRow {
  double reflectance = 0;
  double view_angle_deg = 0;  // from the face normal
  double expected = 0;        // R·B
  double reference = 0;
  double reference_relative_error = 0;
  double sampled = 0;
  double sampled_standard_error = 0;
  double sampled_relative_error = 0;
  std::size_t samples = 0;
  bool passed = false;
};

struct FurnaceValidation {
  double field_radiance = 0;
  std::vector<FurnaceRow> rows{};
  // The whole-image check: largest relative deviation of a fully covered pixel from R·B.
  std::size_t image_pixels_checked = 0;
  double image_max_relative_error = 0;
  double reference_tolerance = 1e-6;
  double sampled_sigma_tolerance = 4.0;    // |sampled − R·B| ≤ 4 σ
  double sampled_precision_target = 1e-3;  // σ / (R·B) ≤ 1e-3: three figures, as the seed
  bool passed = false;
  nlohmann::json to_json() const;
  std::string to_table() const;
};

struct FurnaceOptions {
  std::size_t samples = 200000;  // per sampled row
  std::size_t image_size_px = 48;
  std::size_t map_height = 32;
  double sampled_precision_target = 1e-3;
};
FurnaceValidation validate_furnace(const FurnaceOptions& options = {});

struct ThermalRow {
  std::string coating{};  // "diffuse" or "specular"
  std::string facet{};    // "isothermal", "glacis 45°", "side wall"
  double physical_k = 0;
  double sky_k = 0, ground_k = 0;
  double view_angle_deg = 0;  // from the facet normal
  double emissivity = 0;      // ε(θ) of the coating at the view angle
  double sky_share = 0;       // share of the reflection that comes from the sky
  double predicted_k = 0;     // from ε, the field and B⁻¹ alone
  double rendered_k = 0;
  double rendered_sigma_k = 0;  // sampled mode: the standard error in kelvin; 0 for the reference
  std::string method{};         // "reference" or "sampled"
  double error_k = 0;           // rendered − predicted
  double tolerance_k = 0;
  bool passed = false;
};

struct ThermalValidation {
  double lower_um = 8, upper_um = 12;
  std::vector<ThermalRow> rows{};
  // Table 1's sign check: on the glacis the specular coating reads colder than the diffuse
  // one (it mirrors the cold sky); on the side wall seen from above it reads warmer (it
  // mirrors the warmer ground).
  bool signs_as_expected = false;
  bool passed = false;
  nlohmann::json to_json() const;
  std::string to_table() const;
};

struct ThermalOptions {
  std::size_t samples = 20000;
};
ThermalValidation validate_thermal(const ThermalOptions& options = {});

// The error estimate against the error (issue 21; `rview validate error-estimate`): per
// scene and sample count, a set of renders with independent seeds; the error each states
// (integrator.cpp: the two stratified halves of every pixel) against the error measured as
// their scatter, sqrt(Σ_p s_p² / Σ_p m̄_p²) with s_p² pixel p's variance over the seeds and m̄_p
// its mean. The scenes: the built-in tank under a sky-and-ground field and a 40° sun, coated
// Lambertian (the control variate's case), Sandford–Robertson (the demo's camouflage paint),
// GGX at α = 0.005 with the tiny bright sun (the stiff case), and in the LWIR band (emission
// at 300 K under a 240 K sky).
struct ErrorCalibrationRow {
  std::string scene{};
  std::size_t spp = 0;
  std::size_t seeds = 0;
  double covered_pixels = 0;
  double predicted = 0;              // RMS over the seeds of each render's stated relative error
  double independent_predicted = 0;  // the same from s²/n, as if the samples were independent
  double measured = 0;               // the seeds' scatter, as above
  double measured_sigma = 0;         // its standard error (jackknife over the seeds)
  double ratio = 0;                  // predicted / measured
  double seconds = 0;                // per render
  bool passed = false;               // |ratio − 1| ≤ tolerance
};

struct ErrorCalibration {
  double tolerance = 0.2;
  std::vector<ErrorCalibrationRow> rows{};
  bool passed = false;
  nlohmann::json to_json() const;
  std::string to_table() const;
  // predicted.csv-style rows for the plot: scene, spp, predicted, measured, ratio.
  std::string to_csv() const;
};

struct ErrorCalibrationOptions {
  std::size_t seeds = 8;
  std::vector<std::size_t> spp{8, 32};
  std::size_t width_px = 64, height_px = 48;
  double tolerance = 0.2;
  unsigned threads = 0;
};
ErrorCalibration validate_error_estimate(const ErrorCalibrationOptions& options = {});

}  // namespace rv::render
