#include "rv/composite/at_range_view.hpp"

#include <cmath>
#include <numbers>

#include "rv/core/error.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/image/sidecar.hpp"

namespace rv::composite {
namespace {
namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

double number(const nlohmann::json& j, const char* key, const fs::path& file) {
  if (!j.contains(key) || !j[key].is_number() || !std::isfinite(j[key].get<double>()))
    throw Error({.file = file.string(), .field = key, .expected = "a finite number"}, "bad at-range camera model");
  return j[key].get<double>();
}

BandNoise band_noise(const nlohmann::json& bands, const char* band, const fs::path& file) {
  if (!bands.contains(band) || !bands[band].is_object())
    throw Error({.file = file.string(), .field = std::string("noise.bands.") + band, .expected = "the band's noise model"},
                "bad at-range noise model");
  const nlohmann::json& b = bands[band];
  BandNoise n{.signal_dn_per_radiance = number(b, "signal_dn_per_radiance", file),
              .shot_dn_per_e = number(b, "shot_dn_per_e", file),
              .read_variance_dn2 = number(b, "read_variance_dn2", file),
              .prnu_rel = number(b, "prnu_rel", file)};
  if (!(n.signal_dn_per_radiance > 0) || n.shot_dn_per_e < 0 || n.read_variance_dn2 < 0 || n.prnu_rel < 0)
    throw Error({.file = file.string(), .field = std::string("noise.bands.") + band,
                 .expected = "signal_dn_per_radiance > 0 and non-negative noise terms"},
                "bad at-range noise model");
  return n;
}

}  // namespace

double BandNoise::sigma(double radiance) const noexcept {
  const double s = signal_dn_per_radiance * std::max(0.0, radiance);
  const double variance_dn2 = read_variance_dn2 + shot_dn_per_e * s + prnu_rel * prnu_rel * s * s;
  return std::sqrt(variance_dn2 / photosites) / signal_dn_per_radiance;
}

Vec3 optical_axis(const CameraPointing& p) {
  const double az = p.azimuth_deg * kDeg, dep = p.depression_deg * kDeg;
  return {std::sin(az) * std::cos(dep), std::cos(az) * std::cos(dep), -std::sin(dep)};
}

AtRangeView AtRangeView::load(const fs::path& image_file, const fs::path& camera_file, const CameraPointing& pointing) {
  if (image_file.empty() || camera_file.empty())
    throw Error({.field = "files.at_range", .expected = "an at-range image and camera in the bundle"},
                "the bundle left the at-range frame out (no [range] calibration, or no at-range image): nothing to insert into");
  AtRangeView v;
  v.image_file_ = image_file;
  v.camera_file_ = camera_file;
  v.pointing_ = pointing;
  v.forward_ = optical_axis(pointing);
  const image::RadianceImage raw = image::read_exr(image_file);
  for (const char* band : {"R", "G1", "G2", "B"})
    if (!raw.has_band(band))
      throw Error({.file = image_file.string(), .field = band, .expected = "bands R, G1, G2, B (rview bundle's at-range.exr)"},
                  "not an at-range frame");
  v.photo_ = image::RadianceImage(raw.width(), raw.height(), {{.name = "R"}, {.name = "G"}, {.name = "B"}});
  const auto& r = raw.plane("R");
  const auto& g1 = raw.plane("G1");
  const auto& g2 = raw.plane("G2");
  const auto& b = raw.plane("B");
  for (std::size_t p = 0; p < raw.pixel_count(); ++p) {
    v.photo_.plane(std::size_t{0})[p] = r[p];
    v.photo_.plane(std::size_t{1})[p] = 0.5f * (g1[p] + g2[p]);
    v.photo_.plane(std::size_t{2})[p] = b[p];
  }
  v.photo_.invalid_mask() = raw.invalid_mask();
  v.photo_.saturated_mask() = raw.saturated_mask();

  const nlohmann::json cam = image::read_json_file(camera_file);
  if (cam.value("schema", "") != "rv.camera/1")
    throw Error({.file = camera_file.string(), .field = "schema", .expected = "rv.camera/1"}, "not an at-range camera model");
  const double full_width = number(cam, "width_px", camera_file), full_height = number(cam, "height_px", camera_file);
  if (!(full_width > 0 && full_height > 0))
    throw Error({.file = camera_file.string(), .field = "width_px", .expected = "> 0"}, "bad at-range camera model");
  // The model is in full-resolution photosites with pixel centres at integers (OpenCV); the
  // image has one pixel per 2 × 2 block: x_image = (x_photosite + 0.5) · scale.
  const double sx = static_cast<double>(raw.width()) / full_width, sy = static_cast<double>(raw.height()) / full_height;
  v.intrinsics_ = {.fx_px = number(cam, "fx_px", camera_file) * sx,
                   .fy_px = number(cam, "fy_px", camera_file) * sy,
                   .cx_px = (number(cam, "cx_px", camera_file) + 0.5) * sx,
                   .cy_px = (number(cam, "cy_px", camera_file) + 0.5) * sy};
  if (!(v.intrinsics_.fx_px > 0 && v.intrinsics_.fy_px > 0))
    throw Error({.file = camera_file.string(), .field = "fx_px", .expected = "> 0"}, "bad at-range camera model");
  if (cam.contains("noise") && cam["noise"].is_object()) {
    const nlohmann::json& bands = cam["noise"]["bands"];
    std::array<BandNoise, 3> n{band_noise(bands, "R", camera_file), band_noise(bands, "G1", camera_file),
                               band_noise(bands, "B", camera_file)};
    n[1].photosites = 2;  // G is the mean of the block's two green photosites
    v.noise_ = n;
  }
  if (cam.contains("calibration_uncertainty") && cam["calibration_uncertainty"].is_object()) {
    const nlohmann::json& rel =
        cam["calibration_uncertainty"].value("relative_sigma", nlohmann::json::object());
    std::array<double, 3> sigma{};
    const char* bands[3] = {"R", "G1", "B"};  // G1 and G2 share the green channel's calibration
    for (std::size_t k = 0; k < 3; ++k) {
      sigma[k] = number(rel, bands[k], camera_file);
      if (!(sigma[k] >= 0))
        throw Error({.file = camera_file.string(),
                     .field = std::string("calibration_uncertainty.relative_sigma.") + bands[k],
                     .expected = ">= 0"},
                    "bad at-range camera model");
    }
    v.calibration_sigma_ = sigma;
  }
  return v;
}

double AtRangeView::pixels_per_degree() const noexcept { return intrinsics_.fx_px * kDeg; }

render::PinholeCamera AtRangeView::camera() const {
  return render::PinholeCamera({0, 0, 0}, forward_, {0, 0, 1}, intrinsics_, width(), height());
}

nlohmann::json AtRangeView::to_json() const {
  return {{"image", image_file_.string()},
          {"camera", camera_file_.string()},
          {"width_px", width()},
          {"height_px", height()},
          {"fx_px", intrinsics_.fx_px},
          {"fy_px", intrinsics_.fy_px},
          {"cx_px", intrinsics_.cx_px},
          {"cy_px", intrinsics_.cy_px},
          {"pixels_per_degree", pixels_per_degree()},
          {"azimuth_deg", pointing_.azimuth_deg},
          {"depression_deg", pointing_.depression_deg},
          {"height_m", pointing_.height_m},
          {"noise_model", noise_.has_value()}};
}

}  // namespace rv::composite
