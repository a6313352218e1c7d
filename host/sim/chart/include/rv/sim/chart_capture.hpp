#pragma once
// A ColorChecker photographed by the simulated sensor, delivered as calibrated band radiance
// (what `rview apply-calib` makes of a real capture). Per photosite of colour c:
//   L(λ) = ρ(λ) s E(λ) / π                 Lambertian board (Nicodemus et al., NBS Monograph
//                                          160, 1977), s = 1 lit or shadow_factor in shadow
//   ṅ_c  = A π/(4N²) ∫ L T QE_c λ/(hc) dλ  electrons per second (channel_conversion.hpp)
// then the sensor's exposure (shot noise, read noise, PRNU, ADC; sensor_exposure.hpp) or, with
// noise off, the expected electrons. The raw value becomes band radiance with a sphere
// calibration's responsivity: a source of spectrum A(λ) (CIE illuminant A) of band radiance
// L_k = ∫A r_k/∫r_k gives ṅ_k, so R_k = ṅ_k / L_k (e/s per W m⁻² sr⁻¹ nm⁻¹), with r_k the
// camera response the calibration names (the sensor's catalogue sensitivities s_k). Because
// the sensor counts photons (QE × λ) and the lens has its own transmittance, the calibrated
// value differs from ∫L r_k/∫r_k for any non-A spectrum: the mismatch a real camera has.
//
// Geometry: chart coordinates (u, v) in patch pitches, u ∈ [0, 6 − g], v ∈ [0, 4 − g] between
// the outer edges of the corner patches (g = gap fraction); patch (column c, row r) covers
// [c, c + 1 − g] × [r, r + 1 − g]; the black surround extends `border` pitches beyond. A
// homography maps the four corners (top-left, top-right, bottom-right, bottom-left, i.e. the
// outer corners of dark skin, bluish green, black, white as the chart is held) to pixels.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/image/radiance_image.hpp"
#include "rv/sim/sensor_params.hpp"
#include "rv/spectral/spectrum.hpp"

namespace rv::sim {

inline constexpr double kChartGapFraction = 0.15;  // gap between patches / pitch
inline constexpr double kChartBorderPitches = 0.35;

// SensorParams with vignetting off (the chart fills a small part of the frame near its centre).
SensorParams default_chart_sensor();

struct ChartCaptureSettings {
  int width_px = 320;  // output (superpixel) image; the mosaic is twice as large
  int height_px = 240;
  // Patch-grid corners in output pixels: top-left, top-right, bottom-right, bottom-left.
  std::array<std::array<double, 2>, 4> corners_px{{{60, 50}, {260, 50}, {260, 180}, {60, 180}}};
  std::vector<spectral::Spectrum> reflectances{};  // 24, row by row
  std::optional<spectral::Spectrum> irradiance{};  // E(λ) on the face, W m⁻² nm⁻¹ (required)
  double surround_reflectance = 0.03;              // the chart's black frame
  double background_reflectance = 0.25;            // what lies around the chart
  // Shadow: the part of the chart with u > shadow_from_u (chart pitches) receives
  // shadow_factor × E (a cast shadow edge across the chart). Infinity: no shadow.
  double shadow_from_u = 1e300;
  double shadow_factor = 1.0;
  // Exposure: the brightest patch (max over patches and channels) reaches this fraction of
  // the saturation capacity (> 1 saturates it).
  double brightest_fraction_of_saturation = 0.6;
  bool noise = true;
  std::uint64_t seed = 1;
  int supersamples = 3;  // per photosite and axis, for anti-aliased edges
  SensorParams sensor = default_chart_sensor();
};

struct ChartCapture {
  image::RadianceImage image;  // bands R, G, B (unit W m-2 sr-1 nm-1), saturated mask
  std::array<double, 3> responsivity_e_per_s{};  // R_k per unit band radiance
  double exposure_s = 0.0;
  nlohmann::json truth;  // settings, exposure, responsivities, patch centres in pixels
};

// rv::Error when the settings are invalid (not 24 reflectances, no irradiance, degenerate
// corners, non-positive exposure fraction, supersamples < 1).
ChartCapture simulate_chart_capture(const ChartCaptureSettings& settings);

// The illuminant of the virtual rig's at-range chart: E(λ) on the ColorChecker's face under
// the default world (CIE general sky type 12, sun 45° south) and at-range layout.
spectral::Spectrum at_range_chart_irradiance();

}  // namespace rv::sim
