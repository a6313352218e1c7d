#pragma once
// A sphere of radiance (sky.exr of a bundle, an unwarped mirror, a stitched LWIR panorama):
// a RadianceImage on a LatLongGrid with, per pixel, where its value came from (provenance)
// and a standard uncertainty per band. Layout, codes and metadata:
// docs/formats/sphere-map.md.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "rv/image/radiance_image.hpp"
#include "rv/sphere/lat_long_grid.hpp"

namespace rv::sphere {

inline constexpr std::string_view kSphereSchema = "rv.sphere/1";
inline constexpr std::string_view kProvenancePlane = "provenance";
inline constexpr std::string_view kUncertaintyPrefix = "uncertainty.";

// Stored as float in the "provenance" plane. invalid pixels are also set in mask.invalid.
enum class Provenance : std::uint8_t {
  invalid = 0,    // no value: a blind spot or the mount not yet filled, or nothing seen
  measured = 1,   // from calibrated pixels
  sun_model = 2,  // the sun disk or aureole from the clear-sky model
  filled = 3,     // filled from the surrounding measurement (angular model or inpainting)
};
inline constexpr std::size_t kProvenanceCount = 4;
std::string_view provenance_name(Provenance p) noexcept;

// Zero radiance and uncertainty, every pixel invalid, the sphere metadata set.
image::RadianceImage make_sphere_map(const LatLongGrid& grid, std::vector<image::BandInfo> bands);

// The grid of an image that claims to be a sphere map; rv::Error naming `name` and the
// field when it is not: width ≠ 2 height, no or another "sphere" schema, no provenance plane
// or a code outside 0–3, a band without its uncertainty plane, mask.invalid disagreeing
// with provenance, a non-finite value or a negative uncertainty at a valid pixel.
LatLongGrid check_sphere_map(const image::RadianceImage& map, std::string_view name);

Provenance provenance_at(const image::RadianceImage& map, std::size_t pixel);
void set_pixel(image::RadianceImage& map, std::size_t pixel, Provenance p);

struct SphereStatistics {
  std::array<double, kProvenanceCount> solid_angle_sr{};  // by provenance; sums to 4π
  // Per band: ∫ L sin(e) dΩ over the upper hemisphere's valid pixels (W m⁻² nm⁻¹ for
  // band-averaged spectral radiance): the irradiance on a horizontal plane, and its
  // standard uncertainty with pixel errors taken as independent.
  std::vector<double> horizontal_irradiance{};
  std::vector<double> horizontal_irradiance_sigma{};
  double upper_invalid_projected_sr = 0;  // ∫ sin(e) dΩ of invalid pixels above the horizon
};
SphereStatistics sphere_statistics(const image::RadianceImage& map);

}  // namespace rv::sphere
