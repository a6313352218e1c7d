#include "rv/sim/sensor_exposure.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>

#include "rv/core/error.hpp"
#include "rv/core/parallel_for.hpp"
#include "rv/sim/sensor_noise.hpp"
#include "rv/sim/sensor_response.hpp"

namespace rv::sim {
namespace {

constexpr int kMaxSide = 65535;

struct RowStats {
  std::array<std::int64_t, 3> count{};
  std::array<double, 3> expected_e{};
  std::array<double, 3> collected_e{};
  std::array<double, 3> dn{};
  std::int64_t saturated = 0;
  std::int64_t full_well_clipped = 0;
  std::int64_t zero_clipped = 0;
};

void check_size(int width, int height) {
  if (width < 1 || width > kMaxSide) {
    throw Error(
        {.field = "width", .expected = "1 to 65535 photosites", .got = std::to_string(width)},
        "invalid frame size");
  }
  if (height < 1 || height > kMaxSide) {
    throw Error(
        {.field = "height", .expected = "1 to 65535 photosites", .got = std::to_string(height)},
        "invalid frame size");
  }
}

}  // namespace

SensorSimulator::SensorSimulator(SensorParams params, int width, int height)
    : params_(std::move(params)), width_(width), height_(height) {
  params_.validate();
  check_size(width, height);
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  photo_gain_.resize(n);
  if (params_.dsnu_sigma_rel > 0.0)
    dark_gain_.resize(n);
  const std::uint64_t seed = serial_seed(params_);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                            static_cast<std::size_t>(x);
      const FixedPattern pattern = fixed_pattern(params_, seed, x, y);
      photo_gain_[i] = static_cast<float>(vignetting_factor(params_, width, height, x, y) *
                                          pattern.photo_response);
      if (!dark_gain_.empty())
        dark_gain_[i] = static_cast<float>(pattern.dark);
    }
  }
}

double SensorSimulator::expected_electrons(int x, int y, double rate_e_per_s,
                                           double actual_exposure_time_s,
                                           double dark_e_per_s) const {
  if (x < 0 || x >= width_ || y < 0 || y >= height_) {
    throw Error({.field = "x, y",
                 .expected = "inside the frame",
                 .got = std::to_string(x) + ", " + std::to_string(y)},
                "photosite outside the frame");
  }
  const std::size_t i =
      static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
  const double dark_gain = dark_gain_.empty() ? 1.0 : static_cast<double>(dark_gain_[i]);
  return rate_e_per_s * static_cast<double>(photo_gain_[i]) * actual_exposure_time_s +
         dark_e_per_s * actual_exposure_time_s * dark_gain;
}

RawFrame SensorSimulator::expose(const ExposureInput& input) const {
  if (input.width != width_ || input.height != height_) {
    throw Error({.field = "width, height",
                 .expected = std::to_string(width_) + " × " + std::to_string(height_) +
                             " (the simulator's frame size)",
                 .got = std::to_string(input.width) + " × " + std::to_string(input.height)},
                "exposure input has the wrong size");
  }
  const std::size_t n = photo_gain_.size();
  if (input.electron_rate_e_per_s.size() != n) {
    throw Error({.field = "electron_rate_e_per_s",
                 .expected = std::to_string(n) + " rates",
                 .got = std::to_string(input.electron_rate_e_per_s.size())},
                "one electron rate per photosite needed");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const float rate = input.electron_rate_e_per_s[i];
    if (!std::isfinite(rate) || rate < 0.0F) {
      throw Error({.field = "electron_rate_e_per_s[" + std::to_string(i) + "]",
                   .expected = "a finite rate ≥ 0 e/s",
                   .got = std::to_string(rate)},
                  "invalid electron rate");
    }
  }
  if (!std::isfinite(input.nominal_exposure_s) || input.nominal_exposure_s <= 0.0 ||
      input.nominal_exposure_s > 1.0e5) {
    throw Error({.field = "nominal_exposure_s",
                 .expected = "a finite time in (0, 1e5] s",
                 .got = std::to_string(input.nominal_exposure_s)},
                "invalid exposure time");
  }
  if (input.threads < 0 || input.threads > 1024) {
    throw Error({.field = "threads",
                 .expected = "0 (all cores) to 1024",
                 .got = std::to_string(input.threads)},
                "invalid thread count");
  }

  RawFrame frame;
  frame.width = width_;
  frame.height = height_;
  frame.cfa = params_.cfa;
  frame.black_level_dn = params_.black_level_dn;
  frame.white_level_dn = white_level_dn(params_);
  frame.nominal_exposure_s = input.nominal_exposure_s;
  frame.actual_exposure_s = actual_exposure_s(params_, input.nominal_exposure_s);
  frame.seed = input.seed;
  frame.sensor_temperature_c = input.sensor_temperature_c;
  frame.dark_current_e_per_s = dark_current_e_per_s(params_, input.sensor_temperature_c);
  frame.dn.resize(n);

  const double t_s = frame.actual_exposure_s;
  const double dark_e = frame.dark_current_e_per_s * t_s;
  const double full_well = params_.full_well_e;
  const double read_noise = params_.read_noise_e;
  const double inv_gain = 1.0 / params_.gain_e_per_dn;
  const double black = params_.black_level_dn;
  const double white = frame.white_level_dn;
  const std::uint64_t frame_seed = mix64(input.seed ^ 0x7e3a9c1d5b2f4e68ULL);
  std::vector<RowStats> rows(static_cast<std::size_t>(height_));

  const auto simulate_row = [&](int y) {
    NoiseStream noise(hash_combine(frame_seed, static_cast<std::uint64_t>(y)));
    RowStats& stats = rows[static_cast<std::size_t>(y)];
    const std::size_t row_start = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_);
    for (int x = 0; x < width_; ++x) {
      const std::size_t i = row_start + static_cast<std::size_t>(x);
      const auto c = static_cast<std::size_t>(cfa_channel(params_.cfa, x, y));
      const double dark_gain = dark_gain_.empty() ? 1.0 : static_cast<double>(dark_gain_[i]);
      const double mean_e = static_cast<double>(input.electron_rate_e_per_s[i]) *
                                static_cast<double>(photo_gain_[i]) * t_s +
                            dark_e * dark_gain;
      double electrons = noise.poisson(mean_e);
      if (electrons > full_well) {
        electrons = full_well;
        ++stats.full_well_clipped;
      }
      const double level = black + (electrons + read_noise * noise.normal()) * inv_gain;
      double dn = std::floor(level + 0.5);
      if (dn >= white) {
        dn = white;
        ++stats.saturated;
      } else if (dn <= 0.0) {
        if (dn < 0.0)
          ++stats.zero_clipped;
        dn = 0.0;
      }
      frame.dn[i] = static_cast<std::uint16_t>(dn);
      ++stats.count[c];
      stats.expected_e[c] += mean_e;
      stats.collected_e[c] += electrons;
      stats.dn[c] += dn;
    }
  };

  // 0: the CPUs the job was given (the core's parallel-for); rows are independent.
  parallel_for(static_cast<std::size_t>(height_), static_cast<unsigned>(std::max(0, input.threads)),
               [&](std::size_t y) { simulate_row(static_cast<int>(y)); });

  // Reduce in row order so the sums do not depend on the thread count.
  std::array<double, 3> expected{};
  std::array<double, 3> collected{};
  std::array<double, 3> dn_sum{};
  for (const RowStats& row : rows) {
    for (std::size_t c = 0; c < 3; ++c) {
      frame.channel_pixel_count[c] += row.count[c];
      expected[c] += row.expected_e[c];
      collected[c] += row.collected_e[c];
      dn_sum[c] += row.dn[c];
    }
    frame.saturated_pixel_count += row.saturated;
    frame.full_well_clipped_count += row.full_well_clipped;
    frame.zero_clipped_count += row.zero_clipped;
  }
  for (std::size_t c = 0; c < 3; ++c) {
    const auto count = static_cast<double>(frame.channel_pixel_count[c]);
    if (count > 0.0) {
      frame.channel_mean_expected_e[c] = expected[c] / count;
      frame.channel_mean_collected_e[c] = collected[c] / count;
      frame.channel_mean_dn[c] = dn_sum[c] / count;
    }
  }
  return frame;
}

RawFrame expose(const SensorParams& params, const ExposureInput& input) {
  return SensorSimulator(params, input.width, input.height).expose(input);
}

}  // namespace rv::sim
