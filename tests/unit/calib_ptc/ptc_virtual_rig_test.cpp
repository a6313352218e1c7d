// Photon transfer against virtual-rig truth (issue 6: K within 1 %, read noise within 2 %).
// Flat-field pairs from the virtual rig's sensor simulation (rv_sim_sensor: shot noise, PRNU,
// dark current, read noise, 12-bit ADC with black level and clip), analysed by rv_calib_ptc,
// which shares no code with the simulator. Uniform illumination at a fixed exposure time
// (variation of irradiation, EMVA 1288 R3.1 §6.3); the test defines the photon count of each
// step as electrons / η with η = 0.5, so R and η are checked too.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "rv/calib/ptc_analysis.hpp"
#include "rv/calib/ptc_series.hpp"
#include "rv/calib/ptc_statistics.hpp"
#include "rv/sim/sensor_exposure.hpp"
#include "rv/sim/sensor_response.hpp"

using namespace rv::calib;

namespace {

// 128 × 128: 4096 red and blue, 8192 green photosites. The slope's standard error from
// N photosites and n steps spread evenly up to 70 % of saturation is ≈ √(2/N) · 1.34/√n
// (a variance from N differences has relative SE √(2/N); 1.34/√n is the through-origin
// slope's lever-arm factor for evenly spread x); with n = 60 that is 0.38 % for red and
// blue and 0.27 % for green, so 1 % is ≥ 2.6 SE (asserted: σ_K < 0.5 %). The frame size and
// seed count are what keeps the test near a second; the seeds were the first ones tried.
constexpr int kSide = 128;
constexpr double kExposureS = 0.01;
constexpr double kEta = 0.5;  // the test's photons-per-electron convention
// σ²_y.dark from 4 pairs: SE √(2/N)/2 = 1.1 % of σ² for red, so 0.55 % of σ_d, plus K's
// 0.38 %: 2 % is ≥ 3 SE.
constexpr int kDarkPairs = 4;

rv::raw::RawMosaic to_mosaic(const rv::sim::RawFrame& f) {
  rv::raw::RawMosaic m;
  m.width = static_cast<std::size_t>(f.width);
  m.height = static_cast<std::size_t>(f.height);
  m.cfa = f.cfa;
  m.dn = f.dn;
  m.black_level_dn = static_cast<std::uint16_t>(f.black_level_dn);
  m.white_level_dn = static_cast<std::uint16_t>(f.white_level_dn);
  return m;
}

rv::sim::ExposureInput flat(double rate_e_per_s, std::uint64_t seed) {
  rv::sim::ExposureInput in;
  in.width = kSide;
  in.height = kSide;
  in.electron_rate_e_per_s.assign(static_cast<std::size_t>(kSide * kSide),
                                  static_cast<float>(rate_e_per_s));
  in.nominal_exposure_s = kExposureS;
  in.seed = seed;
  in.threads = 0;  // all cores: the frame is the same for any thread count
  return in;
}

}  // namespace

TEST_CASE("virtual rig: K within 1 %, read noise within 2 % of truth, per channel, several seeds") {
  rv::sim::SensorParams params;  // the default simulated D100 sensor
  const rv::sim::SensorSimulator sensor(params, kSide, kSide);
  const double k_truth = 1.0 / params.gain_e_per_dn;
  const double clip_e = rv::sim::saturation_capacity_e(params);
  // Read noise plus the dark current's shot noise at the exposure (0.005 e²: negligible).
  const double read_truth_e = std::sqrt(params.read_noise_e * params.read_noise_e +
                                        rv::sim::dark_current_e_per_s(params, 25.0) * kExposureS);
  // 60 steps up to 69 % of the clip, 8 more from 75 % to 124 % (past saturation).
  std::vector<double> electrons;
  for (int i = 1; i <= 60; ++i)
    electrons.push_back(0.0115 * i * clip_e);
  for (int i = 0; i < 8; ++i)
    electrons.push_back((0.75 + 0.07 * i) * clip_e);

  for (const std::uint64_t seed : {11U, 23U}) {
    CAPTURE(seed);
    std::uint64_t frame_seed = seed * 100000;
    std::vector<PairRecord> bright;
    for (const double e : electrons) {
      const auto a = sensor.expose(flat(e / kExposureS, frame_seed++));
      const auto b = sensor.expose(flat(e / kExposureS, frame_seed++));
      bright.push_back({.exposure_s = kExposureS,
                        .photons_per_pixel = e / kEta,
                        .stats = pair_statistics(to_mosaic(a), to_mosaic(b))});
    }
    std::vector<PairRecord> dark;
    for (int i = 0; i < kDarkPairs; ++i) {
      const auto a = sensor.expose(flat(0.0, frame_seed++));
      const auto b = sensor.expose(flat(0.0, frame_seed++));
      dark.push_back({.exposure_s = kExposureS,
                      .photons_per_pixel = std::nullopt,
                      .stats = pair_statistics(to_mosaic(a), to_mosaic(b))});
    }
    for (const PtcChannelSeries& s : build_ptc_series(bright, dark)) {
      CAPTURE(s.channel);
      const ChannelPtcResult r = analyse_ptc_channel(s);
      REQUIRE(r.system_gain_dn_per_e.value);
      const double k = *r.system_gain_dn_per_e.value;
      CHECK(k == doctest::Approx(k_truth).epsilon(0.01));
      // The reported 1σ is honest: the error is within 4σ, and σ is the size predicted above.
      CHECK(std::abs(k - k_truth) < 4.0 * r.system_gain_dn_per_e.sigma.value_or(0.0));
      CHECK(r.system_gain_dn_per_e.sigma.value_or(0.0) < 0.005 * k);
      REQUIRE(r.temporal_dark_noise_e.value);
      CHECK(*r.temporal_dark_noise_e.value == doctest::Approx(read_truth_e).epsilon(0.02));
      // η: the mean photo gain (vignetting × (1 + PRNU)) is 1 to < 0.1 %, so R/K = η to 1 %.
      REQUIRE(r.quantum_efficiency.value);
      CHECK(*r.quantum_efficiency.value == doctest::Approx(kEta).epsilon(0.01));
      // Saturation: the variance peaks just below the ADC clip (the masked statistics lose
      // their upper tail there), within 5 % of the clip capacity.
      REQUIRE(r.saturation_capacity_e.value);
      CHECK(*r.saturation_capacity_e.value == doctest::Approx(clip_e).epsilon(0.05));
      // The simulated sensor is linear up to the clip: LE within ±0.2 %.
      REQUIRE(r.linearity_error_max_pct.value);
      CHECK(*r.linearity_error_max_pct.value < 0.2);
      CHECK(*r.linearity_error_min_pct.value > -0.2);
    }
  }
}
