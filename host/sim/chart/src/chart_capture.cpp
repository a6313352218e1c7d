#include "rv/sim/chart_capture.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <opencv2/imgproc.hpp>

#include "rv/core/error.hpp"
#include "rv/sim/cfa_layout.hpp"
#include "rv/sim/channel_conversion.hpp"
#include "rv/sim/sensor_exposure.hpp"
#include "rv/sim/sensor_response.hpp"
#include "rv/spectral/band.hpp"
#include "rv/spectral/band_average.hpp"
#include "rv/spectral/spectral_library.hpp"

namespace rv::sim {
namespace {

constexpr int kColumns = 6;
constexpr int kRows = 4;
constexpr int kPatches = kColumns * kRows;
// Material indices: background, surround lit / shadowed, then 24 lit and 24 shadowed patches.
constexpr std::size_t kBackground = 0;
constexpr std::size_t kSurroundLit = 1;
constexpr std::size_t kSurroundShadow = 2;
constexpr std::size_t kFirstPatch = 3;
constexpr std::size_t kMaterialCount = kFirstPatch + 2 * kPatches;

void check_settings(const ChartCaptureSettings& s) {
  if (s.reflectances.size() != static_cast<std::size_t>(kPatches)) {
    throw Error({.field = "reflectances",
                 .expected = "24 patch spectra",
                 .got = std::to_string(s.reflectances.size())},
                "invalid chart capture settings");
  }
  if (!s.irradiance) {
    throw Error({.field = "irradiance", .expected = "the irradiance on the chart"},
                "invalid chart capture settings");
  }
  if (s.width_px < 8 || s.height_px < 8 || s.supersamples < 1 ||
      !(s.brightest_fraction_of_saturation > 0.0) ||
      !std::isfinite(s.brightest_fraction_of_saturation) || !(s.shadow_factor >= 0.0) ||
      !(s.surround_reflectance >= 0.0) || !(s.background_reflectance >= 0.0)) {
    throw Error({.field = "chart capture settings",
                 .expected = "size ≥ 8 px, supersamples ≥ 1, exposure fraction > 0, "
                             "non-negative reflectances and shadow factor"},
                "invalid chart capture settings");
  }
  for (const auto& c : s.corners_px) {
    if (!std::isfinite(c[0]) || !std::isfinite(c[1])) {
      throw Error({.field = "corners_px", .expected = "finite pixel coordinates"},
                  "invalid chart capture settings");
    }
  }
}

// Radiance ρ s E / π on E's grid where ρ covers it (W m⁻² sr⁻¹ nm⁻¹).
spectral::Spectrum patch_radiance(const spectral::Spectrum& reflectance,
                                  const spectral::Spectrum& irradiance, double scale,
                                  const std::string& name) {
  std::vector<double> grid, values;
  for (std::size_t i = 0; i < irradiance.size(); ++i) {
    const double w = irradiance.wavelengths_nm()[i];
    if (!reflectance.covers(w))
      continue;
    grid.push_back(w);
    values.push_back(reflectance.value_at(w) * scale * irradiance.values()[i] / std::numbers::pi);
  }
  return {name, std::move(grid), std::move(values), "W m-2 sr-1 nm-1", "chart capture"};
}

spectral::Spectrum flat(double value, const spectral::Spectrum& like) {
  return {"flat", {like.min_nm(), like.max_nm()}, {value, value}, "1", "chart capture"};
}

// Material seen at chart coordinates (u, v), pitches.
std::size_t material_at(double u, double v, const ChartCaptureSettings& s) {
  const double w = kColumns - kChartGapFraction;
  const double h = kRows - kChartGapFraction;
  const double b = kChartBorderPitches;
  if (u < -b || v < -b || u > w + b || v > h + b)
    return kBackground;
  const bool shadow = u > s.shadow_from_u;
  const int c = static_cast<int>(std::floor(u));
  const int r = static_cast<int>(std::floor(v));
  if (c >= 0 && c < kColumns && r >= 0 && r < kRows && u - c <= 1.0 - kChartGapFraction &&
      v - r <= 1.0 - kChartGapFraction) {
    const std::size_t patch = static_cast<std::size_t>(r * kColumns + c);
    return kFirstPatch + patch + (shadow ? kPatches : 0);
  }
  return shadow ? kSurroundShadow : kSurroundLit;
}

// The sphere calibration's responsivity R_k = ṅ_k / L_k for a CIE A source (see header).
std::array<double, 3> sphere_responsivity(const SensorParams& params) {
  const auto a = spectral::load_spectrum("a");
  std::vector<double> grid, values;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double w = a.wavelengths_nm()[i];
    if (w < 360.0 || w > 830.0)
      continue;
    grid.push_back(w);
    values.push_back(a.values()[i] * 1e-4);  // W m⁻² sr⁻¹ nm⁻¹: scale cancels in R_k
  }
  const spectral::Spectrum source("sphere", grid, values, "W m-2 sr-1 nm-1", "CIE A");
  const std::vector<spectral::Spectrum> components{source};
  const auto conversion = make_channel_conversion(params, components, flat(1.0, source));
  std::array<double, 3> responsivity{};
  const std::array<float, 1> unit{1.0f};
  for (int c = 0; c < kChannelCount; ++c) {
    const auto band =
        spectral::make_band("c", params.sensitivities.at(static_cast<std::size_t>(c)));
    const double band_radiance = spectral::band_average(source, band).value;
    responsivity[static_cast<std::size_t>(c)] = conversion.electrons_per_s(c, unit) / band_radiance;
  }
  return responsivity;
}

}  // namespace

SensorParams default_chart_sensor() {
  SensorParams params;
  params.vignetting.cos4_law = false;
  params.exposure_error.sigma_rel = 0.0;  // the calibration's shutter table corrects it
  return params;
}

ChartCapture simulate_chart_capture(const ChartCaptureSettings& s) {
  check_settings(s);
  s.sensor.validate();
  const auto& e = *s.irradiance;

  std::vector<spectral::Spectrum> materials;
  materials.push_back(patch_radiance(flat(s.background_reflectance, e), e, 1.0, "background"));
  materials.push_back(patch_radiance(flat(s.surround_reflectance, e), e, 1.0, "surround"));
  materials.push_back(
      patch_radiance(flat(s.surround_reflectance, e), e, s.shadow_factor, "surround-shadow"));
  for (int shadow = 0; shadow < 2; ++shadow) {
    for (const auto& rho : s.reflectances) {
      materials.push_back(patch_radiance(rho, e, shadow ? s.shadow_factor : 1.0, rho.name()));
    }
  }
  const auto conversion = make_channel_conversion(s.sensor, materials, flat(1.0, e));

  // Exposure from the brightest lit patch.
  double brightest_e_per_s = 0.0;
  for (std::size_t m = kFirstPatch; m < kFirstPatch + kPatches; ++m) {
    for (int c = 0; c < kChannelCount; ++c) {
      brightest_e_per_s = std::max(brightest_e_per_s, conversion.k_e_per_s(c, m));
    }
  }
  if (!(brightest_e_per_s > 0.0))
    throw Error("chart capture: the chart receives no light");
  const double exposure_s =
      s.brightest_fraction_of_saturation * saturation_capacity_e(s.sensor) / brightest_e_per_s;

  // Chart (u, v) → pixel homography, inverted to map photosites onto the chart.
  const double w = kColumns - kChartGapFraction, h = kRows - kChartGapFraction;
  const std::vector<cv::Point2f> chart_pts{{0.0f, 0.0f},
                                           {static_cast<float>(w), 0.0f},
                                           {static_cast<float>(w), static_cast<float>(h)},
                                           {0.0f, static_cast<float>(h)}};
  std::vector<cv::Point2f> image_pts;
  for (const auto& c : s.corners_px) {
    image_pts.emplace_back(static_cast<float>(c[0]), static_cast<float>(c[1]));
  }
  const cv::Mat to_image = cv::getPerspectiveTransform(chart_pts, image_pts);
  cv::Mat to_chart;
  if (cv::invert(to_image, to_chart, cv::DECOMP_SVD) == 0.0) {
    throw Error({.field = "corners_px", .expected = "four corners of a non-degenerate quad"},
                "invalid chart capture settings");
  }
  const auto H = [&](int r, int c) { return to_chart.at<double>(r, c); };

  const int mw = 2 * s.width_px, mh = 2 * s.height_px;
  ExposureInput input{.width = mw,
                      .height = mh,
                      .electron_rate_e_per_s = {},
                      .nominal_exposure_s = exposure_s,
                      .seed = s.seed};
  const auto site = [mw](int px, int py) {
    return static_cast<std::size_t>(py) * static_cast<std::size_t>(mw) +
           static_cast<std::size_t>(px);
  };
  input.electron_rate_e_per_s.assign(site(0, mh), 0.0f);
  const int n = s.supersamples;
  std::vector<float> weights(kMaterialCount);
  for (int py = 0; py < mh; ++py) {
    for (int px = 0; px < mw; ++px) {
      std::fill(weights.begin(), weights.end(), 0.0f);
      for (int sy = 0; sy < n; ++sy) {
        for (int sx = 0; sx < n; ++sx) {
          // Photosite px spans output pixel coordinates [px/2 − 0.5, px/2] (pixel centres on
          // integers), sampled at n × n stratified points.
          const double x = px / 2.0 - 0.5 + (sx + 0.5) / (2.0 * n);
          const double y = py / 2.0 - 0.5 + (sy + 0.5) / (2.0 * n);
          const double d = H(2, 0) * x + H(2, 1) * y + H(2, 2);
          const double u = (H(0, 0) * x + H(0, 1) * y + H(0, 2)) / d;
          const double v = (H(1, 0) * x + H(1, 1) * y + H(1, 2)) / d;
          weights[material_at(u, v, s)] += 1.0f / static_cast<float>(n * n);
        }
      }
      const int channel = cfa_channel(s.sensor.cfa, px, py);
      input.electron_rate_e_per_s[site(px, py)] =
          static_cast<float>(conversion.electrons_per_s(channel, weights));
    }
  }

  // Electrons per photosite: the sensor's exposure (dark mean subtracted, as the calibration's
  // dark model does) or, without noise, the expected photo-electrons.
  std::vector<double> electrons(input.electron_rate_e_per_s.size());
  std::vector<std::uint8_t> saturated(electrons.size(), 0);
  double actual_exposure_s = exposure_s;
  if (s.noise) {
    const RawFrame frame = expose(s.sensor, input);
    actual_exposure_s = frame.actual_exposure_s;
    const double dark_e = frame.dark_current_e_per_s * frame.actual_exposure_s;
    for (std::size_t i = 0; i < electrons.size(); ++i) {
      electrons[i] = (frame.dn[i] - frame.black_level_dn) * s.sensor.gain_e_per_dn - dark_e;
      saturated[i] = frame.dn[i] >= frame.white_level_dn ? 1 : 0;
    }
  } else {
    const double capacity = saturation_capacity_e(s.sensor);
    for (std::size_t i = 0; i < electrons.size(); ++i) {
      electrons[i] = static_cast<double>(input.electron_rate_e_per_s[i]) * exposure_s;
      saturated[i] = electrons[i] >= capacity ? 1 : 0;
      electrons[i] = std::min(electrons[i], capacity);
    }
  }

  const auto responsivity = sphere_responsivity(s.sensor);
  ChartCapture out;
  out.image = image::RadianceImage(static_cast<std::size_t>(s.width_px),
                                   static_cast<std::size_t>(s.height_px),
                                   {{.name = "R"}, {.name = "G"}, {.name = "B"}});
  for (int y = 0; y < s.height_px; ++y) {
    for (int x = 0; x < s.width_px; ++x) {
      std::array<double, 3> sum{};
      std::array<int, 3> count{};
      bool any_saturated = false;
      for (int dy = 0; dy < 2; ++dy) {
        for (int dx = 0; dx < 2; ++dx) {
          const int px = 2 * x + dx, py = 2 * y + dy;
          const std::size_t i = site(px, py);
          const auto c = static_cast<std::size_t>(cfa_channel(s.sensor.cfa, px, py));
          sum[c] += electrons[i];
          ++count[c];
          any_saturated = any_saturated || saturated[i] != 0;
        }
      }
      const std::size_t p =
          out.image.index(static_cast<std::size_t>(x), static_cast<std::size_t>(y));
      for (std::size_t c = 0; c < 3; ++c) {
        const double l = sum[c] / count[c] / (responsivity[c] * actual_exposure_s);
        out.image.plane(c)[p] = static_cast<float>(l);
      }
      out.image.saturated_mask()[p] = any_saturated ? 1 : 0;
    }
  }
  out.responsivity_e_per_s = responsivity;
  out.exposure_s = actual_exposure_s;
  nlohmann::json corners = nlohmann::json::array();
  for (const auto& c : s.corners_px)
    corners.push_back({c[0], c[1]});
  out.truth = {{"kind", "simulated ColorChecker capture"},
               {"corners_px", corners},
               {"exposure_s", actual_exposure_s},
               {"noise", s.noise},
               {"seed", s.seed},
               {"responsivity_e_per_s_per_radiance", responsivity},
               {"calibration_source", "CIE A"},
               {"camera_response", s.sensor.sensitivity_reference},
               {"shadow_from_u", s.shadow_from_u < 1e299 ? nlohmann::json(s.shadow_from_u)
                                                         : nlohmann::json(nullptr)},
               {"shadow_factor", s.shadow_factor}};
  out.image.metadata() = {{"kind", "calibrated band radiance"},
                          {"camera_response", s.sensor.sensitivity_reference},
                          {"simulation", out.truth}};
  out.image.validate();
  return out;
}

}  // namespace rv::sim
