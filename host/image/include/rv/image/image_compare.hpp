#pragma once
// The error of one radiance image against a reference (the renderer's benchmark against
// Blender Cycles, issue 10): per band the relative RMS error
//   e = sqrt(Σ_p (t_p − r_p)²) / sqrt(Σ_p r_p²)
// over the pixels the reference covers — where its mask plane (e.g. "coverage" of a render,
// "A" of a Cycles EXR with a transparent film) is above zero, or every valid pixel without
// a mask. Same size and the named bands in both, else rv::Error naming the file.
#include <optional>
#include <string>
#include <vector>

#include "rv/image/radiance_image.hpp"

namespace rv::image {

struct BandError {
  std::string band{};
  double relative_rms_error = 0;
  double test_mean = 0, reference_mean = 0;  // over the compared pixels
};

struct ImageComparison {
  std::vector<BandError> bands{};
  std::size_t pixels = 0;
  double worst_relative_rms_error = 0;
};

// `mask_plane`: a band or extra plane of the reference; empty: every valid pixel.
ImageComparison compare_images(const RadianceImage& test, const RadianceImage& reference,
                               const std::vector<std::string>& bands, const std::string& mask_plane,
                               const std::string& test_name = "test",
                               const std::string& reference_name = "reference");

}  // namespace rv::image
