#include "rv/calib/ptc_statistics.hpp"

#include <cmath>
#include <string>

#include "rv/core/error.hpp"

namespace rv::calib {
namespace {

void check_same_layout(const raw::RawMosaic& a, const raw::RawMosaic& b, std::size_t index) {
  const std::string field = "frames[" + std::to_string(index) + "]";
  if (a.width != b.width || a.height != b.height) {
    throw Error({.field = field,
                 .expected = std::to_string(a.width) + " × " + std::to_string(a.height),
                 .got = std::to_string(b.width) + " × " + std::to_string(b.height)},
                "frames of one exposure differ in size");
  }
  if (a.cfa != b.cfa || a.black_level_dn != b.black_level_dn ||
      a.white_level_dn != b.white_level_dn) {
    throw Error(
        {.field = field,
         .expected = "the CFA pattern, black and white level of the first frame",
         .got = std::string(raw::cfa_pattern_name(b.cfa)) + ", black " +
                std::to_string(b.black_level_dn) + ", white " + std::to_string(b.white_level_dn)},
        "frames of one exposure differ in layout");
  }
}

void check_mask(const std::vector<std::uint8_t>& mask, const raw::RawMosaic& frame,
                const char* name) {
  if (!mask.empty() && mask.size() != frame.pixel_count()) {
    throw Error({.field = name,
                 .expected = "empty or " + std::to_string(frame.pixel_count()) + " entries",
                 .got = std::to_string(mask.size())},
                "saturation mask has the wrong size");
  }
}

bool masked(const std::vector<std::uint8_t>& mask, std::size_t i) {
  return !mask.empty() && mask[i] != 0;
}

}  // namespace

std::string_view ptc_channel_name(int channel) {
  switch (channel) {
    case raw::kCfaRed:
      return "r";
    case raw::kCfaGreen:
      return "g";
    case raw::kCfaBlue:
      return "b";
    default:
      break;
  }
  throw Error({.field = "channel", .expected = "0, 1 or 2", .got = std::to_string(channel)},
              "no such CFA channel");
}

double PairChannelStats::saturated_fraction() const noexcept {
  return total_pixels == 0
             ? 0.0
             : static_cast<double>(saturated_pixels) / static_cast<double>(total_pixels);
}

PairStats pair_statistics(const raw::RawMosaic& a, const raw::RawMosaic& b,
                          const std::vector<std::uint8_t>& saturated_a,
                          const std::vector<std::uint8_t>& saturated_b) {
  a.validate();
  b.validate();
  check_same_layout(a, b, 1);
  check_mask(saturated_a, a, "saturated_a");
  check_mask(saturated_b, b, "saturated_b");
  const std::uint16_t white = a.white_level_dn;

  // Two passes: the means first, then the centred squared differences (numerically stable
  // for large DN; a one-pass Σd² − (Σd)²/n loses digits).
  std::array<double, kPtcChannelCount> sum{};
  std::array<double, kPtcChannelCount> sum_difference{};
  PairStats stats{};
  const std::array<int, 4> block = raw::cfa_block_colors(a.cfa);
  const bool any_mask = !saturated_a.empty() || !saturated_b.empty();
  const auto excluded = [&](std::size_t i, std::uint16_t va, std::uint16_t vb) {
    return va >= white || vb >= white ||
           (any_mask && (masked(saturated_a, i) || masked(saturated_b, i)));
  };
  for (std::size_t y = 0; y < a.height; ++y) {
    for (std::size_t x = 0; x < a.width; ++x) {
      const std::size_t i = y * a.width + x;
      const auto c = static_cast<std::size_t>(block[(y & 1U) * 2U + (x & 1U)]);
      PairChannelStats& s = stats[c];
      ++s.total_pixels;
      const std::uint16_t va = a.dn[i];
      const std::uint16_t vb = b.dn[i];
      if (va == 0 || vb == 0)
        ++s.floor_pixels;
      if (excluded(i, va, vb)) {
        ++s.saturated_pixels;
        continue;
      }
      ++s.used_pixels;
      sum[c] += static_cast<double>(va) + static_cast<double>(vb);
      sum_difference[c] += static_cast<double>(va) - static_cast<double>(vb);
    }
  }
  std::array<double, kPtcChannelCount> mean_difference{};
  for (std::size_t c = 0; c < stats.size(); ++c) {
    const auto n = static_cast<double>(stats[c].used_pixels);
    if (stats[c].used_pixels > 0) {
      stats[c].mean_dn = sum[c] / (2.0 * n);
      mean_difference[c] = sum_difference[c] / n;
    } else {
      stats[c].mean_dn = static_cast<double>(white);  // fully saturated: what the ADC reads
    }
  }
  std::array<double, kPtcChannelCount> sum_squares{};
  for (std::size_t y = 0; y < a.height; ++y) {
    for (std::size_t x = 0; x < a.width; ++x) {
      const std::size_t i = y * a.width + x;
      const std::uint16_t va = a.dn[i];
      const std::uint16_t vb = b.dn[i];
      if (excluded(i, va, vb))
        continue;
      const auto c = static_cast<std::size_t>(block[(y & 1U) * 2U + (x & 1U)]);
      const double d = static_cast<double>(va) - static_cast<double>(vb) - mean_difference[c];
      sum_squares[c] += d * d;
    }
  }
  for (std::size_t c = 0; c < stats.size(); ++c) {
    if (stats[c].used_pixels > 1)
      stats[c].variance_dn2 =
          sum_squares[c] / (2.0 * static_cast<double>(stats[c].used_pixels - 1));
  }
  return stats;
}

SpatialStats spatial_statistics(const std::vector<raw::RawMosaic>& frames) {
  if (frames.size() < 2) {
    throw Error({.field = "frames",
                 .expected = "at least 2 frames of one exposure",
                 .got = std::to_string(frames.size())},
                "spatial non-uniformity needs a stack of frames");
  }
  const raw::RawMosaic& first = frames.front();
  first.validate();
  for (std::size_t k = 1; k < frames.size(); ++k) {
    frames[k].validate();
    check_same_layout(first, frames[k], k);
  }
  const auto frame_count = static_cast<double>(frames.size());
  const std::size_t n = first.pixel_count();
  // Per photosite: the average over the stack and the stack's temporal variance (L − 1).
  std::vector<double> average(n, 0.0);
  std::vector<std::uint8_t> usable(n, 1);
  std::array<double, kPtcChannelCount> temporal_sum{};
  std::array<double, kPtcChannelCount> average_sum{};
  SpatialStats stats{};
  for (std::size_t y = 0; y < first.height; ++y) {
    for (std::size_t x = 0; x < first.width; ++x) {
      const std::size_t i = first.index(x, y);
      double sum = 0.0;
      for (const raw::RawMosaic& frame : frames) {
        if (frame.dn[i] >= frame.white_level_dn)
          usable[i] = 0;
        sum += frame.dn[i];
      }
      if (usable[i] == 0)
        continue;
      average[i] = sum / frame_count;
      double squares = 0.0;
      for (const raw::RawMosaic& frame : frames) {
        const double d = static_cast<double>(frame.dn[i]) - average[i];
        squares += d * d;
      }
      const auto c = static_cast<std::size_t>(raw::cfa_color_at(first.cfa, x, y));
      temporal_sum[c] += squares / (frame_count - 1.0);
      average_sum[c] += average[i];
      ++stats[c].used_pixels;
    }
  }
  std::array<double, kPtcChannelCount> spatial_squares{};
  for (std::size_t c = 0; c < stats.size(); ++c) {
    if (stats[c].used_pixels < 2) {
      throw Error({.field = std::string(ptc_channel_name(static_cast<int>(c))),
                   .expected = "at least 2 unsaturated photosites",
                   .got = std::to_string(stats[c].used_pixels)},
                  "too few usable photosites for spatial statistics");
    }
    stats[c].mean_dn = average_sum[c] / static_cast<double>(stats[c].used_pixels);
  }
  for (std::size_t y = 0; y < first.height; ++y) {
    for (std::size_t x = 0; x < first.width; ++x) {
      const std::size_t i = first.index(x, y);
      if (usable[i] == 0)
        continue;
      const auto c = static_cast<std::size_t>(raw::cfa_color_at(first.cfa, x, y));
      const double d = average[i] - stats[c].mean_dn;
      spatial_squares[c] += d * d;
    }
  }
  for (std::size_t c = 0; c < stats.size(); ++c) {
    const auto used = static_cast<double>(stats[c].used_pixels);
    stats[c].spatial_variance_dn2 = spatial_squares[c] / (used - 1.0);
    stats[c].stack_temporal_variance_dn2 = temporal_sum[c] / used;
    stats[c].frame_count = static_cast<int>(frames.size());
  }
  return stats;
}

}  // namespace rv::calib
