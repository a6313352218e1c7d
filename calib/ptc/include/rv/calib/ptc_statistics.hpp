#pragma once
// Photon-transfer statistics from raw flat-field frames, per CFA channel (EMVA Standard 1288,
// Release 3.1, 2016). Everything is in DN as the ADC delivers it; no black level is
// subtracted here (the dark pairs carry it).
//
// Temporal statistics of a pair of frames A, B of the same exposure (§6.6, the photon
// transfer method; the pair difference removes every fixed pattern):
//   μ_y  = 1/(2n) Σ (y_A + y_B)
//   σ²_y = 1/(2(n − 1)) Σ ((y_A − y_B) − (μ_A − μ_B))²
// over the n photosites of the channel that neither frame's saturation mask flags.
// Spatial statistics of L ≥ 2 frames (§8.2, spatial non-uniformity): the average frame ⟨y⟩,
// its spatial variance s²_y.measured (n − 1 in the divisor), and the mean temporal variance
// σ²_y.stack of the L frames per photosite (L − 1 in the divisor).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "rv/raw/raw_mosaic.hpp"

namespace rv::calib {

// Channels of a Bayer mosaic: 0 red, 1 green (both green sites together), 2 blue, numbered
// as rv::raw numbers CFA colours.
inline constexpr int kPtcChannelCount = 3;
std::string_view ptc_channel_name(int channel);  // "r", "g", "b"

struct PairChannelStats {
  double mean_dn = 0.0;          // μ_y over the unmasked photosites
  double variance_dn2 = 0.0;     // σ²_y, temporal
  std::size_t used_pixels = 0;   // n
  std::size_t total_pixels = 0;  // photosites of the channel
  // Photosites excluded because either frame reached its white level (or its decoder mask
  // flagged it). When every photosite is saturated the pair reads as the ADC delivers it:
  // mean = the white level, variance 0, as the standard's unmasked statistics would.
  std::size_t saturated_pixels = 0;
  // Photosites at DN 0 in either frame (the ADC floor: the dark signal is clipped, which
  // biases mean and variance; EMVA 1288 §6.5 requires an offset that avoids it). Counted,
  // not excluded: a warning for the analysis.
  std::size_t floor_pixels = 0;
  double saturated_fraction() const noexcept;
};
using PairStats = std::array<PairChannelStats, kPtcChannelCount>;

// The pair statistics of two frames of one exposure. `saturated_a` / `saturated_b` are
// optional decoder masks (empty, or one entry per photosite, non-zero = saturated); a
// photosite at or above the frame's white level is always masked. rv::Error if the frames
// are invalid (RawMosaic::validate), differ in size, CFA, black or white level, or a mask
// has the wrong length.
PairStats pair_statistics(const raw::RawMosaic& a, const raw::RawMosaic& b,
                          const std::vector<std::uint8_t>& saturated_a = {},
                          const std::vector<std::uint8_t>& saturated_b = {});

struct SpatialChannelStats {
  double mean_dn = 0.0;                      // μ_y of the average frame
  double spatial_variance_dn2 = 0.0;         // s²_y.measured of the average frame
  double stack_temporal_variance_dn2 = 0.0;  // σ²_y.stack
  int frame_count = 0;                       // L
  std::size_t used_pixels = 0;               // photosites unsaturated in every frame
};
using SpatialStats = std::array<SpatialChannelStats, kPtcChannelCount>;

// Spatial statistics of L ≥ 2 frames of one exposure (all the same size, CFA and levels).
// A photosite saturated in any frame is left out. rv::Error for fewer than two frames, a
// mismatch, or a channel with fewer than two usable photosites.
SpatialStats spatial_statistics(const std::vector<raw::RawMosaic>& frames);

}  // namespace rv::calib
