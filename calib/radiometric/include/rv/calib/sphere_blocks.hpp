#pragma once
// Block means of a sphere series: each frame's mosaic is cut into square blocks of
// block_px × block_px photosites, and per block and CFA colour (r, g, b; both greens
// pooled) the mean DN and the sample variance of that colour's photosites are kept. The fit
// works on these (a 16 × 16 block of an RGGB mosaic holds 64 r, 128 g and 64 b photosites),
// which makes a 50-frame fit of full-size frames take seconds: the vignetting varies by
// < 0.1 % across a block, so nothing the model resolves is lost.
//
// Saturation: a block is left out of a frame when any of its photosites of that colour is
// flagged saturated (the decoder's mask: DN ≥ the white level). The mask comes from the
// white level alone, never from a threshold tuned to the data.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rv/calib/radiometric_calibration.hpp"
#include "rv/raw/raw_mosaic.hpp"

namespace rv::calib {

// One raw frame of the series.
struct SphereFrame {
  std::string name{};  // for messages (the file)
  raw::RawMosaic mosaic{};
  std::vector<std::uint8_t> saturated{};  // one byte per photosite; empty: DN ≥ white level
  double nominal_exposure_s = 0.0;        // as recorded by the camera
  int setting = -1;                       // index of the source setting; -1: a dark frame
};

struct BlockMean {
  std::size_t frame = 0;
  int channel = 0;        // 0 r, 1 g, 2 b
  std::size_t block = 0;  // index of the block in the frame (same in every frame)
  double x_px = 0.0;      // mean position of the channel's photosite centres, pixels
  double y_px = 0.0;
  double mean_dn = 0.0;
  double position_variance_px2 = 0.0;  // ½ (var x + var y) of those photosite centres
  // Sample variance of the photosites (spatial + temporal) about a least-squares plane in
  // (x, y), so that the vignetting's slope across the block does not count as noise.
  double variance_dn2 = 0.0;
  std::size_t pixels = 0;
};

struct BlockTable {
  std::size_t width = 0, height = 0, block_px = 0, blocks_per_frame = 0;
  std::vector<BlockMean> blocks{};
  std::array<std::size_t, kRadiometricChannels> saturated_blocks{};  // left out
};

// rv::Error naming the frame when frames differ in size, CFA, black or white level, a mosaic
// is invalid, the mask has the wrong size, block_px is odd, < 2 or larger than the frame.
BlockTable block_means(const std::vector<SphereFrame>& frames, std::size_t block_px);

}  // namespace rv::calib
