#pragma once
// RadianceImage <-> OpenEXR (single part, scan lines, ZIP, lossless). The layout is
// documented in docs/formats/radiance-image.md:
//   one FLOAT channel per band, named as the band ("R", "b550", ...);
//   one FLOAT channel per extra plane, named as the plane ("uncertainty.R", "provenance");
//   UINT channels "mask.saturated" and "mask.invalid" (0 or 1);
//   string attributes "renderview.bands" (JSON list of bands) and "renderview.metadata"
//   (JSON), int attribute "renderview.format_version" (kExrFormatVersion).
// A plain EXR from another tool (no renderview attributes) is readable too: every channel
// becomes a band with unit "unknown", and the masks are clear unless it has mask channels.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/image/radiance_image.hpp"

namespace rv::image {

inline constexpr int kExrFormatVersion = 1;
inline constexpr std::string_view kSaturatedMaskChannel = "mask.saturated";
inline constexpr std::string_view kInvalidMaskChannel = "mask.invalid";
inline constexpr std::string_view kBandsAttribute = "renderview.bands";
inline constexpr std::string_view kMetadataAttribute = "renderview.metadata";
inline constexpr std::string_view kFormatVersionAttribute = "renderview.format_version";

// What the header alone says, without reading pixels.
struct ExrHeaderInfo {
  std::size_t width = 0;
  std::size_t height = 0;
  int format_version = 0;  // 0: a plain EXR without renderview attributes
  std::vector<BandInfo> bands{};
  std::vector<std::string> extra_planes{};  // channels that are neither bands nor masks
  bool has_masks = false;
  nlohmann::json metadata = nlohmann::json::object();
};

// Writes `image` atomically (a temporary beside `path`, renamed when complete), after
// image.check_layout(). Non-finite values are stored as they are. rv::Error names `path`.
void write_exr(const std::filesystem::path& path, const RadianceImage& image);
// renderview: the layout above. plain: only the band channels (FLOAT), no masks, no extra
// planes and no renderview attributes — for other tools (Blender reads "R", "G", "B" as an
// RGB image); read back, it is a plain EXR (units "unknown").
enum class ExrLayout { renderview, plain };
void write_exr(const std::filesystem::path& path, const RadianceImage& image, ExrLayout layout);

// Reads and validates a file (see the format document for what is checked); every failure
// is an rv::Error naming the file, and the channel or attribute where there is one.
RadianceImage read_exr(const std::filesystem::path& path);

// Reads and validates only the header (cheap: no pixel data is decoded).
ExrHeaderInfo read_exr_header(const std::filesystem::path& path);

}  // namespace rv::image
