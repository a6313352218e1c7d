#include "rv/calib/sphere_blocks.hpp"

#include <algorithm>
#include <string>

#include "rv/core/error.hpp"

namespace rv::calib {
namespace {

int channel_of(raw::CfaPattern cfa, std::size_t x, std::size_t y) {
  const int colour = raw::cfa_color_at(cfa, x, y);
  return colour == raw::kCfaRed ? 0 : colour == raw::kCfaGreen ? 1 : 2;
}

void check_frame(const SphereFrame& frame, const SphereFrame& first) {
  frame.mosaic.validate();
  const raw::RawMosaic& m = frame.mosaic;
  const raw::RawMosaic& f = first.mosaic;
  if (m.width != f.width || m.height != f.height || m.cfa != f.cfa ||
      m.white_level_dn != f.white_level_dn)
    throw Error({.file = frame.name,
                 .expected = "the size, CFA and white level of " + first.name,
                 .got = std::to_string(m.width) + " × " + std::to_string(m.height)},
                "sphere series frames differ");
  if (!frame.saturated.empty() && frame.saturated.size() != m.pixel_count())
    throw Error({.file = frame.name, .field = "saturated", .expected = "one byte per photosite"},
                "saturation mask has the wrong size");
}

}  // namespace

BlockTable block_means(const std::vector<SphereFrame>& frames, std::size_t block_px) {
  if (frames.empty())
    throw Error({.field = "series", .expected = "raw frames"}, "empty sphere series");
  const raw::RawMosaic& first = frames.front().mosaic;
  if (block_px < 2 || block_px % 2 != 0 || block_px > first.width || block_px > first.height)
    throw Error({.field = "block_px",
                 .expected = "an even block size ≤ the frame's sides",
                 .got = std::to_string(block_px)},
                "invalid block size");
  BlockTable table;
  table.width = first.width;
  table.height = first.height;
  table.block_px = block_px;
  const std::size_t nx = first.width / block_px;
  const std::size_t ny = first.height / block_px;
  table.blocks_per_frame = nx * ny;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const SphereFrame& frame = frames[f];
    check_frame(frame, frames.front());
    const raw::RawMosaic& m = frame.mosaic;
    for (std::size_t by = 0; by < ny; ++by) {
      for (std::size_t bx = 0; bx < nx; ++bx) {
        // Positions relative to the block's corner (small numbers: no cancellation below).
        const double x0 = static_cast<double>(bx * block_px),
                     y0 = static_cast<double>(by * block_px);
        std::array<double, 3> sum{}, sum2{}, sx{}, sy{}, sxx{}, syy{}, sxy{}, sxv{}, syv{};
        std::array<std::size_t, 3> count{};
        std::array<bool, 3> saturated{};
        for (std::size_t y = by * block_px; y < (by + 1) * block_px; ++y) {
          for (std::size_t x = bx * block_px; x < (bx + 1) * block_px; ++x) {
            const auto c = static_cast<std::size_t>(channel_of(m.cfa, x, y));
            const std::size_t i = m.index(x, y);
            const bool sat =
                frame.saturated.empty() ? m.dn[i] >= m.white_level_dn : frame.saturated[i] != 0;
            if (sat)
              saturated[c] = true;
            const double v = m.dn[i];
            sum[c] += v;
            sum2[c] += v * v;
            const double px = static_cast<double>(x) + 0.5 - x0,
                         py = static_cast<double>(y) + 0.5 - y0;
            sx[c] += px;
            sy[c] += py;
            sxx[c] += px * px;
            syy[c] += py * py;
            sxy[c] += px * py;
            sxv[c] += px * v;
            syv[c] += py * v;
            ++count[c];
          }
        }
        for (std::size_t c = 0; c < 3; ++c) {
          if (saturated[c]) {
            ++table.saturated_blocks[c];
            continue;
          }
          const auto n = static_cast<double>(count[c]);
          const double mean = sum[c] / n;
          const double mx = sx[c] / n, my = sy[c] / n;
          // Variance about the least-squares plane DN ≈ mean + a (x − mx) + b (y − my), not
          // about the mean: the vignetting's slope across a block would otherwise add
          // (S ∂V/∂x)² terms that look like PRNU (linear regression with two predictors,
          // residual sum of squares on n − 3 degrees of freedom: Draper & Smith, "Applied
          // Regression Analysis", 3rd ed., §5.2). Sums in DN ≤ 65535 over ≤ a few thousand
          // photosites: no cancellation worth a second pass.
          const double cxx = sxx[c] - n * mx * mx, cyy = syy[c] - n * my * my,
                       cxy = sxy[c] - n * mx * my;
          const double cxv = sxv[c] - n * mx * mean, cyv = syv[c] - n * my * mean;
          const double ss = sum2[c] - n * mean * mean;
          const double det = cxx * cyy - cxy * cxy;
          double variance = 0.0;
          if (count[c] > 3 && det > 1e-12 * (cxx * cyy + 1.0)) {
            const double a = (cyy * cxv - cxy * cyv) / det, b = (cxx * cyv - cxy * cxv) / det;
            variance = std::max(0.0, (ss - a * cxv - b * cyv) / (n - 3.0));
          } else if (count[c] > 1) {
            variance = std::max(0.0, ss / (n - 1.0));
          }
          table.blocks.push_back(
              {.frame = f,
               .channel = static_cast<int>(c),
               .block = by * nx + bx,
               .x_px = mx + x0,
               .y_px = my + y0,
               .mean_dn = mean,
               .position_variance_px2 = 0.5 * ((sxx[c] + syy[c]) / n - mx * mx - my * my),
               .variance_dn2 = variance,
               .pixels = count[c]});
        }
      }
    }
  }
  return table;
}

}  // namespace rv::calib
