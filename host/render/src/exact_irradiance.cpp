#include "rv/render/exact_irradiance.hpp"

#include <algorithm>

namespace rv::render {
namespace {
// The largest block size ≤ 16 that divides the map's height (rows and columns of a block
// grid then coincide with the map's pixel edges).
std::size_t block_size(std::size_t height) {
  for (std::size_t k = 16; k > 1; --k)
    if (height % k == 0 && height / k >= 2)
      return k;
  return 1;
}
}  // namespace

ExactIrradiance::ExactIrradiance(const EnvironmentLight& field)
    : field_(&field),
      bands_(field.band_count()),
      block_(block_size(field.grid().height())),
      fine_(field.grid()),
      blocks_(sphere::LatLongGrid::with_height(field.grid().height() /
                                               block_size(field.grid().height()))) {
  const std::size_t w = field.grid().width(), h = field.grid().height();
  const std::size_t bw = blocks_.grid().width();
  moments_.assign(blocks_.grid().pixel_count() * bands_, Vec3{});
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const Vec3 terms = fine_.linear_terms(x, y);
      const float* value = field.pixel_radiance(y * w + x);
      const std::size_t b = (y / block_) * bw + x / block_;
      for (std::size_t k = 0; k < bands_; ++k)
        moments_[b * bands_ + k] += terms * static_cast<double>(value[k]);
    }
}

void ExactIrradiance::irradiance(const Vec3& n, std::span<double> out) const {
  std::fill(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(bands_), 0.0);
  const std::size_t w = field_->grid().width();
  const std::size_t bw = blocks_.grid().width(), bh = blocks_.grid().height();
  for (std::size_t by = 0; by < bh; ++by)
    for (std::size_t bx = 0; bx < bw; ++bx) {
      const std::size_t b = by * bw + bx;
      if (!blocks_.straddles(b, n)) {
        if (dot(n, blocks_.centre(b)) <= 0.0)
          continue;  // wholly below the facet's horizon
        for (std::size_t k = 0; k < bands_; ++k)
          out[k] += dot(n, moments_[b * bands_ + k]);
        continue;
      }
      for (std::size_t y = by * block_; y < (by + 1) * block_; ++y)
        for (std::size_t x = bx * block_; x < (bx + 1) * block_; ++x) {
          const double weight = fine_.of_pixel_fixed_rule(x, y, n);
          if (!(weight > 0.0))
            continue;
          const float* value = field_->pixel_radiance(y * w + x);
          for (std::size_t k = 0; k < bands_; ++k)
            out[k] += weight * static_cast<double>(value[k]);
        }
    }
  for (std::size_t k = 0; k < bands_; ++k)
    out[k] = std::max(0.0, out[k]);
}

}  // namespace rv::render
