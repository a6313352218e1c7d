#pragma once
// A picture of a sphere map for people (reports, docs/validation): the latitude–longitude map
// tone-mapped to 8-bit sRGB (linear radiance × exposure, clamped, IEC 61966-2-1 encoding;
// default exposure puts the 99th percentile of the valid green (or only) band at 0.9, so the
// sun does not darken the sky), with the provenance drawn over it: invalid pixels dark red
// (saturated ones magenta), sun-model pixels tinted yellow, filled pixels tinted blue, and
// a thin grey line at the horizon. Measured pixels are shown as they are.
#include <filesystem>
#include <optional>

#include "rv/image/radiance_image.hpp"

namespace rv::sphere {

struct PictureOptions {
  std::optional<double> exposure{};  // display value per unit radiance; > 0
  bool overlay = true;               // provenance tints and the horizon line
};

struct PictureResult {
  double exposure = 1.0;
  std::size_t width = 0, height = 0;
};

// Writes a PNG atomically; rv::Error naming `name` when the map is not a sphere map and
// naming `path` when the file cannot be written.
PictureResult write_sphere_picture(const std::filesystem::path& path,
                                   const image::RadianceImage& map, const std::string& name,
                                   const PictureOptions& options = {});

}  // namespace rv::sphere
