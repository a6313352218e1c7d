#pragma once
// The bundle's one reader (issue 23): what a consumer (the renderer, the compositor) needs
// from BUNDLE/bundle.json and sky.exr, validated, without the chain that builds a bundle
// (rv_bundle: decode, calibrations, unwarp, sky fill). Format: docs/formats/bundle.md.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rv/image/radiance_image.hpp"

namespace rv::bundle {

inline constexpr const char* kBundleSchema = "rv.bundle";
inline constexpr int kBundleSchemaVersion = 1;

struct BandResponse {
  std::vector<double> wavelength_nm, response;  // equal length, non-empty, wavelengths rising
};

struct FilledSunDisk {
  double angular_radius_deg = 0;
  std::vector<double> mean_radiance;  // per band of BundleSummary::bands, finite, >= 0
};

// What a consumer (the renderer) needs from a bundle, validated: the schema and version,
// time, place, the sun, the bands with their responses, and sky.exr as a sphere map with
// those bands (check_sphere_map). rv::Error naming the file and field otherwise.
struct BundleSummary {
  std::filesystem::path dir;
  std::string utc;
  double latitude_deg = 0, longitude_deg = 0, height_m = 0;
  double sun_zenith_deg = 0, sun_azimuth_deg = 0;
  std::vector<std::string> bands;
  std::filesystem::path sky, at_range, at_range_camera;  // at_range empty when left out
  // The filled sphere's horizontal irradiance and its standard uncertainty per band
  // (closure.horizontal_irradiance[_sigma]): the bundle's radiometric scale and its σ (issue 21).
  // Empty when the bundle does not state them.
  std::vector<double> horizontal_irradiance{}, horizontal_irradiance_sigma{};
  // Each band's relative spectral response (bands[].spectral_response), in `bands`' order.
  std::vector<BandResponse> responses{};
  // The disk the sky fill painted (closure.sky_fill.sun, docs/formats/sky-fill-report.md):
  // its angular radius and mean radiance per band; absent when the fill left the sun's
  // measured pixels in the map.
  std::optional<FilledSunDisk> filled_sun{};
};
// With `sky_map`, the validated sky.exr is handed back too, so that a reader that needs its
// pixels (the renderer) does not read the file a second time. SkyCheck::header checks only
// sky.exr's header (it exists, is an EXR, holds the bands bundle.json lists) without decoding
// its pixels: for planning (a render's --plan, the compositor's placement), where the map is
// read — and validated whole — later or not at all; `sky_map` must then be null.
enum class SkyCheck { pixels, header };
BundleSummary read_bundle(const std::filesystem::path& dir, image::RadianceImage* sky_map = nullptr,
                          SkyCheck check = SkyCheck::pixels);

}  // namespace rv::bundle
