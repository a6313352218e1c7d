#pragma once
// 16-bit previews of a RadianceImage for people (not for measurement): PNG or TIFF, picked by
// the extension (.png, .tif, .tiff). Rules (docs/formats/radiance-image.md):
//   display value v = radiance * exposure, clamped to [0, 1], then encoded with the sRGB
//   transfer function (IEC 61966-2-1) or left linear, and stored as round(v * 65535);
//   saturated pixels are shown at full scale (65535 in every channel) and invalid pixels
//   as 0 (invalid wins when both are set); a non-finite value shows as 0 (NaN, -inf) or
//   full scale (+inf).
// The default exposure maps the 99th percentile of the chosen bands' valid pixels
// (RadianceImage::is_valid) to 0.9, so that a few hot pixels do not darken the picture.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rv/image/radiance_image.hpp"

namespace rv::image {

enum class PreviewEncoding { srgb, linear };

struct PreviewOptions {
  // Three bands shown as red, green, blue, or one shown as grey. Empty: "R", "G", "B" when
  // the image has them, its only band when it has one, its three bands when it has three
  // (longest centre wavelength as red when all centres are known); otherwise an error.
  std::vector<std::string> bands{};
  // Display value per unit radiance; empty: automatic (see above). Must be finite and > 0.
  std::optional<double> exposure{};
  PreviewEncoding encoding = PreviewEncoding::srgb;
};

// What a preview was made with, for reports and the CLI.
struct PreviewResult {
  std::vector<std::string> bands{};  // as shown: red, green, blue (or the grey band)
  double exposure = 1.0;             // the exposure used
  bool automatic_exposure = false;
};

// The bands `options` would show, resolving the default (rv::Error when none fits).
std::vector<std::string> preview_bands(const RadianceImage& image, const PreviewOptions& options);

// Writes the preview atomically; rv::Error naming `path` for a bad extension, option or
// failed write.
PreviewResult write_preview(const std::filesystem::path& path, const RadianceImage& image,
                            const PreviewOptions& options = {});

}  // namespace rv::image
