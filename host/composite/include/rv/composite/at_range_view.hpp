#pragma once
// The bundle's at-range photograph as a camera in the rig's world frame (issue 11): the
// calibrated band radiance of at-range.exr in the renderer's bands (R, G, B; G the mean of the
// two green photosites), the pinhole model of at-range-camera.json converted to that image's
// pixels, the camera's pointing (azimuth, depression: a field survey, given by the scene), its
// height above the level terrain, and the photon-transfer noise model at the frame's exposure.
//
// Frames: world ENU metres with the camera at the origin (the rig; the bundle's sphere is
// measured there too), terrain the plane z = −height. Image pixels: (0, 0) the top-left corner
// of the top-left pixel of at-range.exr (one pixel per 2 × 2 CFA block).
#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/core/vec3.hpp"
#include "rv/image/radiance_image.hpp"
#include "rv/render/pinhole_camera.hpp"

namespace rv::composite {

struct CameraPointing {
  double azimuth_deg = 0;     // optical axis, clockwise from north
  double depression_deg = 0;  // below the horizon
  double height_m = 1.5;      // above the terrain plane
};

// var(DN) = read + K S + (prnu S)², S = signal_dn_per_radiance · L, per photosite
// (docs/formats/radiometric-calibration.md); `photosites` averaged into one image pixel.
struct BandNoise {
  double signal_dn_per_radiance = 0, shot_dn_per_e = 0, read_variance_dn2 = 0, prnu_rel = 0;
  double photosites = 1;
  // Standard deviation of the band radiance of one image pixel at radiance L.
  double sigma(double radiance) const noexcept;
};

class AtRangeView {
 public:
  // Reads BUNDLE/at-range.exr and at-range-camera.json; rv::Error naming the file and field
  // when either is missing or malformed, or when the bundle left the at-range frame out.
  static AtRangeView load(const std::filesystem::path& image_file,
                          const std::filesystem::path& camera_file, const CameraPointing& pointing);

  const image::RadianceImage& photo() const noexcept { return photo_; }  // bands R, G, B
  std::size_t width() const noexcept { return photo_.width(); }
  std::size_t height() const noexcept { return photo_.height(); }
  const render::PinholeCamera::Intrinsics& intrinsics() const noexcept { return intrinsics_; }
  const CameraPointing& pointing() const noexcept { return pointing_; }
  Vec3 forward() const noexcept { return forward_; }
  double terrain_z_m() const noexcept { return -pointing_.height_m; }
  double pixels_per_degree() const noexcept;
  // The camera on this image's grid.
  render::PinholeCamera camera() const;
  // The photograph's noise per band (R, G, B), or empty when the bundle has no noise model.
  const std::optional<std::array<BandNoise, 3>>& noise() const noexcept { return noise_; }
  // The calibration's relative scale σ per band (R, G, B; at-range-camera.json's
  // calibration_uncertainty), or empty for a bundle that does not state it.
  const std::optional<std::array<double, 3>>& calibration_relative_sigma() const noexcept {
    return calibration_sigma_;
  }
  nlohmann::json to_json() const;

 private:
  image::RadianceImage photo_;
  render::PinholeCamera::Intrinsics intrinsics_{};
  CameraPointing pointing_{};
  Vec3 forward_{0, 1, 0};
  std::optional<std::array<BandNoise, 3>> noise_{};
  std::optional<std::array<double, 3>> calibration_sigma_{};
  std::filesystem::path image_file_, camera_file_;
};

// The optical axis of a camera pointing (unit, ENU).
Vec3 optical_axis(const CameraPointing& pointing);

}  // namespace rv::composite
