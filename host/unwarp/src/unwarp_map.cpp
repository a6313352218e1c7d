#include "rv/unwarp/unwarp_map.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"
#include "rv/core/parallel_for.hpp"
#include "rv/core/sha256.hpp"

namespace rv::unwarp {
namespace {

using calib::mirror::Direction3;

Error bad_option(const std::string& field, const std::string& expected, const std::string& got) {
  return Error({.field = field, .expected = expected, .got = got}, "invalid unwarp option");
}

// Wraps an angle difference into (−180°, 180°].
double wrap_deg(double a) {
  a = std::fmod(a, 360.0);
  if (a <= -180.0)
    a += 360.0;
  if (a > 180.0)
    a -= 360.0;
  return a;
}

struct SampleResult {
  MapCategory category = MapCategory::outside_frame;
  float u = 0, v = 0;
};

class Sampler {
 public:
  Sampler(const calib::mirror::UnifiedIntrinsics& intrinsics,
          const calib::mirror::MirrorOrientation& orientation, int width, int height,
          const UnwarpMapOptions& options)
      : intrinsics_(intrinsics),
        orientation_(orientation),
        width_(width),
        height_(height),
        options_(options),
        cos_rim_(std::cos((options.rim_zenith_deg - options.rim_margin_deg) * kRadiansPerDegree)),
        cos_blind_(std::cos(options.blind_spot_deg * kRadiansPerDegree)) {
    // The mount azimuths are world azimuths in the nominal orientation: turn them into the
    // unified frame's azimuth about its axis once, with the nominal orientation of the role.
    const auto nominal = calib::mirror::nominal_orientation(orientation.role);
    for (const MountWedge& m : options.mounts) {
      const double az = m.azimuth_deg * kRadiansPerDegree;
      const Direction3 w{std::sin(az), std::cos(az), 0.0};  // horizontal, towards the strut
      const Direction3 u = calib::mirror::world_to_unified(nominal, w);
      mount_axis_deg_.push_back(std::atan2(u.y, u.x) / kRadiansPerDegree);
    }
  }

  SampleResult sample(const Direction3& world) const {
    const Direction3 d = calib::mirror::world_to_unified(orientation_, world);
    // Angle from the mirror axis (+z of the unified frame, towards the camera).
    if (d.z >= cos_blind_)
      return {MapCategory::blind_spot};
    if (d.z < cos_rim_)
      return {MapCategory::beyond_rim};
    if (!mount_axis_deg_.empty()) {
      const double az = std::atan2(d.y, d.x) / kRadiansPerDegree;
      for (std::size_t k = 0; k < mount_axis_deg_.size(); ++k)
        if (std::abs(wrap_deg(az - mount_axis_deg_[k])) <= options_.mounts[k].half_width_deg)
          return {MapCategory::mount};
    }
    const auto pixel = calib::mirror::project(intrinsics_, d);
    if (!pixel)
      return {MapCategory::outside_frame};
    const double m = options_.frame_margin_px;
    if (!(pixel->u_px >= m && pixel->v_px >= m && pixel->u_px <= width_ - 1 - m &&
          pixel->v_px <= height_ - 1 - m))
      return {MapCategory::outside_frame};
    if (!options_.frame_mask.empty()) {
      const auto x = static_cast<std::size_t>(std::lround(pixel->u_px));
      const auto y = static_cast<std::size_t>(std::lround(pixel->v_px));
      if (options_.frame_mask[y * static_cast<std::size_t>(width_) + x] != 0)
        return {MapCategory::mount};
    }
    return {MapCategory::measured, static_cast<float>(pixel->u_px),
            static_cast<float>(pixel->v_px)};
  }

 private:
  const calib::mirror::UnifiedIntrinsics& intrinsics_;
  const calib::mirror::MirrorOrientation& orientation_;
  int width_, height_;
  const UnwarpMapOptions& options_;
  double cos_rim_, cos_blind_;
  std::vector<double> mount_axis_deg_;
};

Direction3 direction_of(double azimuth_rad, double sin_elevation) {
  const double c = std::sqrt(std::fmax(0.0, 1.0 - sin_elevation * sin_elevation));
  return {c * std::sin(azimuth_rad), c * std::cos(azimuth_rad), sin_elevation};
}

}  // namespace

const char* to_string(MapCategory c) {
  switch (c) {
    case MapCategory::measured:
      return "measured";
    case MapCategory::blind_spot:
      return "blind_spot";
    case MapCategory::mount:
      return "mount";
    case MapCategory::beyond_rim:
      return "beyond_rim";
    case MapCategory::outside_frame:
      return "outside_frame";
  }
  return "outside_frame";
}

double rim_zenith_deg(double rim_radius_mm, double focal_parameter_mm) {
  if (!(rim_radius_mm > 0) || !(focal_parameter_mm > 0) || !std::isfinite(rim_radius_mm) ||
      !std::isfinite(focal_parameter_mm))
    throw Error({.field = "rim_radius_mm, focal_parameter_mm",
                 .expected = "finite lengths > 0",
                 .got = std::to_string(rim_radius_mm) + ", " + std::to_string(focal_parameter_mm)},
                "bad mirror geometry");
  return 2.0 * std::atan(rim_radius_mm / focal_parameter_mm) * kDegreesPerRadian;
}

void validate(const UnwarpMapOptions& o, int frame_width_px, int frame_height_px) {
  if (frame_width_px < 8 || frame_height_px < 8)
    throw bad_option("frame size", "at least 8 x 8 pixels",
                     std::to_string(frame_width_px) + " x " + std::to_string(frame_height_px));
  if (o.height < 2 || o.height > 16384)
    throw bad_option("height", "2 to 16384 rows", std::to_string(o.height));
  if (o.supersample < 1 || o.supersample > 8)
    throw bad_option("supersample", "1 to 8 samples per axis", std::to_string(o.supersample));
  const auto angle = [](const char* f, double v) {
    if (!(v > 0.0 && v < 180.0))
      throw bad_option(f, "an angle in (0, 180) degrees", std::to_string(v));
  };
  angle("rim_zenith_deg", o.rim_zenith_deg);
  angle("blind_spot_deg", o.blind_spot_deg);
  if (!(o.rim_margin_deg >= 0.0 && o.rim_margin_deg < o.rim_zenith_deg))
    throw bad_option("rim_margin_deg", "0 <= margin < rim angle", std::to_string(o.rim_margin_deg));
  if (!(o.blind_spot_deg < o.rim_zenith_deg - o.rim_margin_deg))
    throw bad_option("blind_spot_deg", "smaller than the rim angle less its margin",
                     std::to_string(o.blind_spot_deg));
  if (!(o.frame_margin_px >= 0.0 &&
        o.frame_margin_px < 0.25 * std::min(frame_width_px, frame_height_px)))
    throw bad_option("frame margin", "0 <= margin < a quarter of the frame",
                     std::to_string(o.frame_margin_px));
  for (const MountWedge& m : o.mounts)
    if (!(std::isfinite(m.azimuth_deg) && m.half_width_deg > 0.0 && m.half_width_deg < 90.0))
      throw bad_option("mounts", "AZIMUTH,HALF_WIDTH in degrees, half-width in (0, 90)",
                       std::to_string(m.azimuth_deg) + "," + std::to_string(m.half_width_deg));
  const auto frame_pixels =
      static_cast<std::size_t>(frame_width_px) * static_cast<std::size_t>(frame_height_px);
  if (!o.frame_mask.empty() && o.frame_mask.size() != frame_pixels)
    throw bad_option("frame_mask",
                     "a mask of the frame's size (" + std::to_string(frame_width_px) + " x " +
                         std::to_string(frame_height_px) + ")",
                     std::to_string(o.frame_mask.size()) + " pixels");
}

std::vector<std::uint8_t> read_frame_mask(const std::string& file, int w, int h) {
  const cv::Mat m = cv::imread(file, cv::IMREAD_GRAYSCALE);
  if (m.empty())
    throw Error({.file = file, .field = "frame_mask", .expected = "a readable 8-bit image (PNG)"},
                "cannot read the mask");
  if (m.cols != w || m.rows != h || !m.isContinuous())
    throw Error({.file = file,
                 .field = "frame_mask",
                 .expected = std::to_string(w) + " x " + std::to_string(h) +
                             " (the mirror calibration's frame)",
                 .got = std::to_string(m.cols) + " x " + std::to_string(m.rows)},
                "mask of the wrong size");
  std::vector<std::uint8_t> out(m.datastart, m.dataend);
  for (auto& b : out)
    b = b != 0 ? 1 : 0;
  return out;
}

std::size_t UnwarpMap::count(MapCategory c) const {
  return static_cast<std::size_t>(
      std::count(category.begin(), category.end(), static_cast<std::uint8_t>(c)));
}

double UnwarpMap::solid_angle_sr(MapCategory c) const {
  double sum = 0;
  for (std::size_t y = 0; y < grid.height(); ++y) {
    std::size_t n = 0;
    for (std::size_t x = 0; x < grid.width(); ++x)
      n += category[y * grid.width() + x] == static_cast<std::uint8_t>(c) ? 1U : 0U;
    sum += static_cast<double>(n) * grid.solid_angle_sr(y);
  }
  return sum;
}

std::string unwarp_map_key(const calib::mirror::UnifiedIntrinsics& i,
                           const calib::mirror::MirrorOrientation& o, int w, int h,
                           const UnwarpMapOptions& opt) {
  nlohmann::json j{
      {"version", 1},
      {"intrinsics",
       {i.xi, i.gamma1_px, i.gamma2_px, i.u0_px, i.v0_px, i.skew, i.k1, i.k2, i.p1, i.p2}},
      {"orientation", o.world_to_camera},
      {"role", calib::mirror::to_string(o.role)},
      {"frame", {w, h}},
      {"height", opt.height},
      {"supersample", opt.supersample},
      {"rim", {opt.rim_zenith_deg, opt.rim_margin_deg}},
      {"blind_spot_deg", opt.blind_spot_deg},
      {"frame_margin_px", opt.frame_margin_px},
      {"mounts", nlohmann::json::array()},
      {"frame_mask",
       rv::sha256_hex(std::string_view(reinterpret_cast<const char*>(opt.frame_mask.data()),
                                       opt.frame_mask.size()))}};
  for (const MountWedge& m : opt.mounts)
    j["mounts"].push_back({m.azimuth_deg, m.half_width_deg});
  return rv::sha256_hex(j.dump());
}

UnwarpMap build_unwarp_map(const calib::mirror::UnifiedIntrinsics& intrinsics,
                           const calib::mirror::MirrorOrientation& orientation, int width,
                           int height, const UnwarpMapOptions& options, unsigned threads) {
  calib::mirror::validate(intrinsics);
  calib::mirror::validate(orientation, "orientation");
  validate(options, width, height);
  UnwarpMap map;
  map.grid = sphere::LatLongGrid::with_height(options.height);
  map.supersample = options.supersample;
  map.frame_width_px = width;
  map.frame_height_px = height;
  map.key = unwarp_map_key(intrinsics, orientation, width, height, options);
  const std::size_t pixels = map.grid.pixel_count(), ns = map.samples_per_pixel();
  map.category.assign(pixels, static_cast<std::uint8_t>(MapCategory::outside_frame));
  map.sample_u_px.assign(pixels * ns, 0.0F);
  map.sample_v_px.assign(pixels * ns, 0.0F);
  map.incidence_rad.assign(pixels, 0.0F);
  const Sampler sampler(intrinsics, orientation, width, height, options);
  const int n = options.supersample;
  const std::size_t rows = map.grid.height(), cols = map.grid.width();
  std::vector<double> spacing(rows, 0.0);

  const auto do_row = [&](std::size_t y) {
    {
      const double s_top = std::sin(map.grid.elevation_top_rad(y));
      const double s_bottom = std::sin(map.grid.elevation_bottom_rad(y));
      for (std::size_t x = 0; x < cols; ++x) {
        const std::size_t p = y * cols + x;
        const double az0 =
            2.0 * std::numbers::pi * static_cast<double>(x) / static_cast<double>(cols);
        const double daz = 2.0 * std::numbers::pi / static_cast<double>(cols);
        MapCategory worst = MapCategory::measured;
        bool all = true;
        for (int j = 0; j < n && all; ++j)
          for (int i = 0; i < n; ++i) {
            const double az = az0 + daz * (i + 0.5) / n;
            const double s = s_top + (s_bottom - s_top) * (j + 0.5) / n;
            const SampleResult r = sampler.sample(direction_of(az, s));
            if (r.category != MapCategory::measured) {
              worst = r.category;
              all = false;
              break;
            }
            const std::size_t k = p * ns + static_cast<std::size_t>(j * n + i);
            map.sample_u_px[k] = r.u;
            map.sample_v_px[k] = r.v;
          }
        map.category[p] = static_cast<std::uint8_t>(worst);
        const sphere::Direction g = map.grid.direction(x, y);
        const Direction3 centre{g[0], g[1], g[2]};
        const Direction3 d = calib::mirror::world_to_unified(orientation, centre);
        map.incidence_rad[p] = static_cast<float>(0.5 * std::acos(std::clamp(d.z, -1.0, 1.0)));
        if (all && n == 1 && x > 0 &&
            map.category[p - 1] == static_cast<std::uint8_t>(MapCategory::measured))
          spacing[y] =
              std::fmax(spacing[y], std::hypot(map.sample_u_px[p] - map.sample_u_px[p - 1],
                                               map.sample_v_px[p] - map.sample_v_px[p - 1]));
        if (all && n > 1) {
          // Spacing between neighbouring samples, in frame pixels.
          const float* u = &map.sample_u_px[p * ns];
          const float* v = &map.sample_v_px[p * ns];
          for (int j = 0; j < n; ++j)
            for (int i = 0; i + 1 < n; ++i) {
              const auto a = static_cast<std::size_t>(j * n + i);
              spacing[y] = std::fmax(spacing[y], std::hypot(u[a + 1] - u[a], v[a + 1] - v[a]));
              const auto b = static_cast<std::size_t>(i * n + j),
                         c = b + static_cast<std::size_t>(n);
              spacing[y] = std::fmax(spacing[y], std::hypot(u[c] - u[b], v[c] - v[b]));
            }
        }
      }
    }
  };
  parallel_for(rows, std::max(1U, threads), do_row);
  map.max_sample_spacing_px = *std::max_element(spacing.begin(), spacing.end());
  return map;
}

}  // namespace rv::unwarp
