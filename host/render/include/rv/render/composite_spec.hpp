#pragma once
// The [composite] table of a scene file (issue 11): how the rendered vehicle is inserted into
// the bundle's at-range photograph — the at-range camera's pointing, the vehicle's place on
// the terrain, the terrain shadow, the atmosphere, foreground vegetation, the eye's sampling
// and the sensor noise. Plain data; rv_composite does the work (docs/formats/scene-file.md).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rv::render {

// A rectangle of at-range.exr pixels, [x0, x1) × [y0, y1).
struct PixelRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// One feature seen in the foreground and at range (the seed's aerial-perspective pairs).
struct FeaturePairSpec {
  std::string name{};
  PixelRect near{}, far{};
  double near_range_m = 0, far_range_m = 0;
};

enum class ShadowMethod { physical, empirical };

struct CompositeSpec {
  // The at-range camera's optical axis: azimuth clockwise from north and depression below
  // the horizon; its height above the (level) terrain.
  double camera_azimuth_deg = 0, camera_depression_deg = 0, camera_height_m = 1.5;
  // Placement, exactly one of: an at-range.exr pixel (its column gives the azimuth) plus the
  // horizontal range; or geographic coordinates (geodesic range and azimuth from the rig).
  std::optional<double> pixel_x{}, pixel_y{};
  std::optional<double> range_m{};
  std::optional<double> latitude_deg{}, longitude_deg{};
  double depression_m = 0;  // sunk this far into the terrain (the part below is clipped)
  // Eye sampling: the vehicle is rendered and the photograph resampled at this many pixels
  // per degree (twice the eye's Nyquist rate), blurred, then decimated by two.
  double eye_px_per_deg = 240, blur_sigma_px = 0.6;
  // Terrain shadow.
  ShadowMethod shadow = ShadowMethod::physical;
  std::optional<PixelRect> shadowed_patch{}, lit_patch{};  // the empirical ratio's patches
  std::size_t shadow_sky_samples = 256, shadow_sun_samples = 16;
  // Atmosphere: the pair fit when pairs are given, else Koschmieder from a visibility.
  std::vector<FeaturePairSpec> pairs{};
  std::optional<double> visibility_m{};
  std::filesystem::path vegetation_mask{};  // PNG, white = foreground vegetation in front
  bool noise = true;                        // sensor noise from the at-range calibration
  std::uint64_t noise_seed = 1;
};

}  // namespace rv::render
