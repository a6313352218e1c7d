#include "sphere_sim.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rv/calib/source_certificate.hpp"
#include "rv/sim/scene_render.hpp"
#include "rv/sim/sensor_exposure.hpp"
#include "rv/sim/sensor_response.hpp"
#include "rv/spectral/spectral_library.hpp"

namespace rv::test {

sim::SensorParams test_sensor(std::uint64_t seed) {
  sim::SensorParams p;
  p.serial = "TEST-" + std::to_string(seed);  // a fresh PRNU pattern per trial
  p.vignetting.cos4_law = true;
  // Half diagonal of 96 × 64 photosites of 7.8 µm: 0.45 mm; tanθ at the corner ≈ 0.3.
  p.vignetting.exit_pupil_distance_m = 1.5e-3;
  p.vignetting.k2 = -0.08;
  p.vignetting.k4 = 0.01;
  p.vignetting.centre_offset_x_px = 3.0;
  p.vignetting.centre_offset_y_px = -2.0;
  p.exposure_error.sigma_rel = 0.005;
  p.exposure_error.seed = seed * 7919 + 13;
  return p;
}

SphereSim simulate_sphere_series(const SphereSimSetup& setup, sim::SensorParams params) {
  SphereSim out;
  out.params = params;
  const spectral::Spectrum lamp = spectral::load_spectrum("a");
  const spectral::Spectrum unit = lamp.scaled(1.0 / lamp.value_at(560.0), "W m-2 sr-1 nm-1");
  const auto response = calib::load_camera_response("nikon-d70");
  const sim::ElectronRateImage unit_rate = sim::render_uniform_source(
      unit, params, static_cast<std::size_t>(setup.width), static_cast<std::size_t>(setup.height));
  std::array<double, 3> rate_unit{};  // on-axis e/s of each colour at unit level
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x)
      rate_unit[static_cast<std::size_t>(sim::cfa_channel(params.cfa, x, y))] = static_cast<double>(
          unit_rate.rate_e_per_s[static_cast<std::size_t>(y * setup.width + x)]);
  std::array<double, 3> band_unit{};
  for (std::size_t c = 0; c < 3; ++c)
    band_unit[c] = calib::band_radiance(unit, response[c], "test");
  for (std::size_t c = 0; c < 3; ++c)
    out.responsivity_true[c] = rate_unit[c] / params.gain_e_per_dn / band_unit[c];
  const double span = sim::white_level_dn(params) - params.black_level_dn;
  const double longest = *std::max_element(setup.exposures_s.begin(), setup.exposures_s.end());
  const double level0 =
      setup.first_level_fraction * span / (out.responsivity_true[1] * band_unit[1] * longest);
  const sim::SensorSimulator sensor(params, setup.width, setup.height);
  std::uint64_t frame_seed = setup.seed * 1000003;
  const auto add = [&](const std::vector<float>& rates, double t, int setting) {
    sim::ExposureInput in;
    in.width = setup.width;
    in.height = setup.height;
    in.electron_rate_e_per_s = rates;
    in.nominal_exposure_s = t;
    in.seed = ++frame_seed;
    const sim::RawFrame f = sensor.expose(in);
    calib::SphereFrame frame;
    frame.name = (setting < 0 ? "dark-" : "sphere-") + std::to_string(out.frames.size());
    frame.mosaic.width = static_cast<std::size_t>(f.width);
    frame.mosaic.height = static_cast<std::size_t>(f.height);
    frame.mosaic.cfa = f.cfa;
    frame.mosaic.dn = f.dn;
    frame.mosaic.black_level_dn = static_cast<std::uint16_t>(f.black_level_dn);
    frame.mosaic.white_level_dn = static_cast<std::uint16_t>(f.white_level_dn);
    frame.mosaic.bits_per_sample = params.adc_bits;
    frame.nominal_exposure_s = t;
    frame.setting = setting;
    out.frames.push_back(std::move(frame));
  };
  std::vector<std::size_t> hot;
  for (int i = 0; i < setup.hot_pixels; ++i)
    hot.push_back(static_cast<std::size_t>((i * 7919 + 17) % (setup.width * setup.height)));
  const double hot_rate_e = setup.hot_pixel_dn_per_s * params.gain_e_per_dn;
  for (int s = 0; s < setup.settings; ++s) {
    const double level = level0 * std::pow(setup.level_step, s);
    const spectral::Spectrum radiance =
        unit.scaled(level, "W m-2 sr-1 nm-1").renamed("setting-" + std::to_string(s));
    out.certificate.push_back(radiance);
    out.band_radiance.push_back({band_unit[0] * level, band_unit[1] * level, band_unit[2] * level});
    std::vector<float> rates = unit_rate.rate_e_per_s;
    for (float& r : rates)
      r = static_cast<float>(static_cast<double>(r) * level);
    for (const std::size_t i : hot)
      rates[i] += static_cast<float>(hot_rate_e);
    for (const double t : setup.exposures_s)
      for (int k = 0; k < setup.frames_per_step; ++k)
        add(rates, t, s);
  }
  if (setup.dark_frames) {
    std::vector<float> dark(static_cast<std::size_t>(setup.width * setup.height), 0.0f);
    for (const std::size_t i : hot)
      dark[i] = static_cast<float>(hot_rate_e);
    for (const double t : setup.exposures_s)
      for (int k = 0; k < setup.frames_per_step; ++k)
        add(dark, t, -1);
  }
  out.exposures_s = setup.exposures_s;
  std::sort(out.exposures_s.begin(), out.exposures_s.end());
  for (const double t : out.exposures_s)
    out.actual_over_nominal.push_back(sim::actual_exposure_s(params, t) / t);
  return out;
}

double gauge_ratio(const SphereSim& sim, double gauge_exposure_s) {
  for (std::size_t k = 0; k < sim.exposures_s.size(); ++k)
    if (std::abs(sim.exposures_s[k] - gauge_exposure_s) <= 1e-9 * gauge_exposure_s)
      return sim.actual_over_nominal[k];
  return 1.0;
}

}  // namespace rv::test
