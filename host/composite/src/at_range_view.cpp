#include "rv/composite/at_range_view.hpp"

#include <cmath>
#include <numbers>

#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"
#include "rv/core/json_reader.hpp"
#include "rv/image/exr_io.hpp"

namespace rv::composite {
namespace {
namespace fs = std::filesystem;

BandNoise band_noise(const JsonReader& bands, const char* band) {
  const JsonReader b = bands.object(band);
  BandNoise n{.signal_dn_per_radiance = b.number("signal_dn_per_radiance"),
              .shot_dn_per_e = b.number("shot_dn_per_e"),
              .read_variance_dn2 = b.number("read_variance_dn2"),
              .prnu_rel = b.number("prnu_rel")};
  if (!(n.signal_dn_per_radiance > 0) || n.shot_dn_per_e < 0 || n.read_variance_dn2 < 0 ||
      n.prnu_rel < 0)
    b.bad("", "signal_dn_per_radiance > 0 and non-negative noise terms");
  return n;
}

}  // namespace

double BandNoise::sigma(double radiance) const noexcept {
  const double s = signal_dn_per_radiance * std::max(0.0, radiance);
  const double variance_dn2 = read_variance_dn2 + shot_dn_per_e * s + prnu_rel * prnu_rel * s * s;
  return std::sqrt(variance_dn2 / photosites) / signal_dn_per_radiance;
}

Vec3 optical_axis(const CameraPointing& p) {
  const double az = p.azimuth_deg * kRadiansPerDegree, dep = p.depression_deg * kRadiansPerDegree;
  return {std::sin(az) * std::cos(dep), std::cos(az) * std::cos(dep), -std::sin(dep)};
}

AtRangeView AtRangeView::load(const fs::path& image_file, const fs::path& camera_file,
                              const CameraPointing& pointing) {
  if (image_file.empty() || camera_file.empty())
    throw Error(
        {.field = "files.at_range", .expected = "an at-range image and camera in the bundle"},
        "the bundle left the at-range frame out (no [range] calibration, or no at-range image): "
        "nothing to insert into");
  AtRangeView v;
  v.image_file_ = image_file;
  v.camera_file_ = camera_file;
  v.pointing_ = pointing;
  v.forward_ = optical_axis(pointing);
  const image::RadianceImage raw = image::read_exr(image_file);
  for (const char* band : {"R", "G1", "G2", "B"})
    if (!raw.has_band(band))
      throw Error({.file = image_file.string(),
                   .field = band,
                   .expected = "bands R, G1, G2, B (rview bundle's at-range.exr)"},
                  "not an at-range frame");
  v.photo_ = image::RadianceImage(raw.width(), raw.height(),
                                  {{.name = "R"}, {.name = "G"}, {.name = "B"}});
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

  const JsonReader cam = JsonReader::parse_file(camera_file, "at-range camera model");
  cam.expect_schema("schema", "rv.camera/1");
  const double full_width = cam.number("width_px"), full_height = cam.number("height_px");
  if (!(full_width > 0 && full_height > 0))
    cam.bad("width_px", "width_px and height_px > 0");
  // The model is in full-resolution photosites with pixel centres at integers (OpenCV); the
  // image has one pixel per 2 × 2 block: x_image = (x_photosite + 0.5) · scale.
  const double sx = static_cast<double>(raw.width()) / full_width,
               sy = static_cast<double>(raw.height()) / full_height;
  v.intrinsics_ = {.fx_px = cam.number("fx_px") * sx,
                   .fy_px = cam.number("fy_px") * sy,
                   .cx_px = (cam.number("cx_px") + 0.5) * sx,
                   .cy_px = (cam.number("cy_px") + 0.5) * sy};
  if (!(v.intrinsics_.fx_px > 0 && v.intrinsics_.fy_px > 0))
    cam.bad("fx_px", "fx_px and fy_px > 0");
  if (const auto noise = cam.optional_object("noise")) {
    const JsonReader bands = noise->object("bands");
    std::array<BandNoise, 3> n{band_noise(bands, "R"), band_noise(bands, "G1"),
                               band_noise(bands, "B")};
    n[1].photosites = 2;  // G is the mean of the block's two green photosites
    v.noise_ = n;
  }
  if (const auto uncertainty = cam.optional_object("calibration_uncertainty")) {
    const JsonReader rel = uncertainty->object("relative_sigma");
    std::array<double, 3> sigma{};
    const char* bands[3] = {"R", "G1", "B"};  // G1 and G2 share the green channel's calibration
    for (std::size_t k = 0; k < 3; ++k) {
      sigma[k] = rel.number(bands[k]);
      if (!(sigma[k] >= 0))
        rel.bad(bands[k], ">= 0");
    }
    v.calibration_sigma_ = sigma;
  }
  return v;
}

double AtRangeView::pixels_per_degree() const noexcept {
  return intrinsics_.fx_px * kRadiansPerDegree;
}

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
