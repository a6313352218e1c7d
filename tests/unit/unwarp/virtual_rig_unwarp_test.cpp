// Unwarping against the virtual rig's exact mirror ray tracer (rv_sim_optics: ray–paraboloid
// intersection and reflection, never the unified model the pipeline fits; DESIGN.md, "Honest
// validation"). The pipeline's side: a unified calibration from chessboard corners imaged
// through the tracer (tests/support/synthetic_mirror.hpp), an orientation from the best
// rotation between the calibration's and the world's sky directions (what the sun track
// measures), then the map and the resampling. The truth radiance images are built by tracing
// each photosite with the simulator, with its own aluminium reflectance (Rakić 1998, per
// wavelength and angle) multiplied in.
#include <doctest/doctest.h>
#include <spdlog/fmt/fmt.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "rv/sim/aluminium_reflectance.hpp"
#include "rv/sphere/sphere_map.hpp"
#include "rv/unwarp/hemisphere_merge.hpp"
#include "rv/unwarp/resample.hpp"
#include "rv/unwarp/unwarp_map.hpp"
#include "synthetic_mirror.hpp"

using namespace rv::unwarp;
using rv::calib::mirror::MirrorOrientation;
using rv::calib::mirror::MirrorRole;

namespace {

constexpr double kPi = std::numbers::pi, kDeg = kPi / 180.0;
// Wavelength standing for each CFA channel when the simulator's reflectance is applied.
constexpr double kChannelNm[4] = {600.0, 540.0, 540.0, 460.0};  // R, G1, G2, B

struct CalibratedMirror {
  rv::sim::MirrorView view;
  rv::calib::mirror::MirrorCalibration calibration;
  MirrorOrientation orientation;
};

// The calibration from 12 synthetic boards, and the rotation that best maps its lifted
// directions onto the tracer's (orthogonal Procrustes with the mirror's reflection:
// d_world = Q d_unified, det Q = −1, so R = S Qᵀ is proper).
CalibratedMirror calibrate(bool facing_up, double noise_px,
                           const rv::sim::MirrorMisalignment& misalignment = {}) {
  CalibratedMirror m;
  m.view = rv::test_support::rig_view(facing_up, misalignment);
  const auto data = rv::test_support::synthetic_views(m.view, 12, 7, noise_px, facing_up);
  REQUIRE(data.views.size() >= 8);
  m.calibration = rv::calib::mirror::calibrate_unified(data.views, rv::test_support::kWidth,
                                                       rv::test_support::kHeight, {});
  const rv::sim::MirrorTracer tracer(m.view);
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) {
      const double u = (i + 0.5) * rv::test_support::kWidth / 40.0,
                   v = (j + 0.5) * rv::test_support::kHeight / 40.0;
      const auto t = tracer.trace(u, v);
      const auto d = rv::calib::mirror::lift(m.calibration.intrinsics, {u - 0.5, v - 0.5});
      if (t.status != rv::sim::TraceStatus::sky_or_ground_ray || !d)
        continue;
      h += Eigen::Vector3d(t.outgoing.direction.x, t.outgoing.direction.y, t.outgoing.direction.z) *
           Eigen::Vector3d(d->x, d->y, d->z).transpose();
    }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d q = svd.matrixU() * svd.matrixV().transpose();
  REQUIRE(q.determinant() < 0);
  const Eigen::Matrix3d r = Eigen::Vector3d(1, 1, -1).asDiagonal() * q.transpose();
  m.orientation.role = facing_up ? MirrorRole::up : MirrorRole::down;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      m.orientation.world_to_camera[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] =
          r(a, b);
  m.orientation.source = "test: Procrustes on the tracer's directions";
  rv::calib::mirror::validate(m.orientation, "test");
  return m;
}

UnwarpMap map_for(const CalibratedMirror& m, std::size_t height, int n) {
  UnwarpMapOptions o;
  o.height = height;
  o.supersample = n;
  return build_unwarp_map(m.calibration.intrinsics, m.orientation,
                          static_cast<int>(rv::test_support::kWidth),
                          static_cast<int>(rv::test_support::kHeight), o);
}

struct DirectionError {
  double rms_deg = 0, max_deg = 0;
  std::size_t pixels = 0, not_mirror = 0;
};

// For every measured pixel (n = 1: one sample at the centre of its solid angle) the angle
// between the direction the map assigns and the direction the tracer sees at that position.
DirectionError direction_error(const CalibratedMirror& m, const UnwarpMap& map, bool upper) {
  const rv::sim::MirrorTracer tracer(m.view);
  DirectionError e;
  double sum2 = 0;
  const std::size_t cols = map.grid.width();
  for (std::size_t y = 0; y < map.grid.height(); ++y) {
    if ((map.grid.elevation_rad(y) > 0) != upper)
      continue;
    const double s = 0.5 * (std::sin(map.grid.elevation_top_rad(y)) +
                            std::sin(map.grid.elevation_bottom_rad(y)));
    for (std::size_t x = 0; x < cols; ++x) {
      const std::size_t p = y * cols + x;
      if (map.category[p] != 0)
        continue;
      const double az = 2 * kPi * (static_cast<double>(x) + 0.5) / static_cast<double>(cols);
      const double c = std::sqrt(1 - s * s);
      const Eigen::Vector3d d(c * std::sin(az), c * std::cos(az), s);
      const auto t = tracer.trace(static_cast<double>(map.sample_u_px[p]) + 0.5,
                                  static_cast<double>(map.sample_v_px[p]) + 0.5);
      if (t.status != rv::sim::TraceStatus::sky_or_ground_ray) {
        ++e.not_mirror;
        continue;
      }
      const Eigen::Vector3d o(t.outgoing.direction.x, t.outgoing.direction.y,
                              t.outgoing.direction.z);
      const double a = std::atan2(o.cross(d).norm(), o.dot(d)) / kDeg;
      sum2 += a * a;
      e.max_deg = std::fmax(e.max_deg, a);
      ++e.pixels;
    }
  }
  e.rms_deg = std::sqrt(sum2 / static_cast<double>(std::max<std::size_t>(1, e.pixels)));
  return e;
}

// A radiance image as apply-calib writes it (half resolution, R G1 G2 B of a GBRG frame),
// every photosite traced through the simulator: L = radiance(world direction) × R_Al(λ, θ),
// 0 where it sees the camera, the mount or past the rim; Gaussian noise of sigma_rel.
rv::image::RadianceImage truth_image(
    const rv::sim::MirrorView& view,
    const std::function<double(const Eigen::Vector3d&, double, double)>& radiance, double sigma_rel,
    std::uint64_t seed) {
  const std::size_t w = rv::test_support::kWidth / 2, h = rv::test_support::kHeight / 2;
  const char* names[4] = {"R", "G1", "G2", "B"};
  const std::size_t cx[4] = {0, 1, 0, 1}, cy[4] = {1, 1, 0, 0};  // GBRG: G B / R G
  std::vector<rv::image::BandInfo> bands;
  for (const char* n : names)
    bands.push_back({.name = n});
  rv::image::RadianceImage img(w, h, bands);
  img.metadata()["raw"] = {{"cfa", "GBRG"}};
  const rv::sim::MirrorTracer tracer(view);
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (std::size_t k = 0; k < 4; ++k) {
    auto& l = img.plane(names[k]);
    std::vector<float> u(w * h), sat(w * h, 0.0F), inv(w * h, 0.0F);
    for (std::size_t y = 0; y < h; ++y)
      for (std::size_t x = 0; x < w; ++x) {
        // Photosite (2x + cx, 2y + cy), OpenCV convention; the simulator's centres are at +0.5.
        const double su = static_cast<double>(2 * x + cx[k]) + 0.5,
                     sv = static_cast<double>(2 * y + cy[k]) + 0.5;
        const auto t = tracer.trace(su, sv);
        double value = 0;
        if (t.status == rv::sim::TraceStatus::sky_or_ground_ray) {
          const Eigen::Vector3d d(t.outgoing.direction.x, t.outgoing.direction.y,
                                  t.outgoing.direction.z);
          value = radiance(d, su, sv) *
                  rv::sim::aluminium_reflectance(kChannelNm[k], t.incidence_rad());
        }
        const double sigma = sigma_rel * value;
        l[y * w + x] = static_cast<float>(value + sigma * noise(random));
        u[y * w + x] = static_cast<float>(sigma);
      }
    img.set_extra_plane(std::string("uncertainty.") + names[k], std::move(u));
    img.set_extra_plane(std::string("saturated.") + names[k], std::move(sat));
    img.set_extra_plane(std::string("invalid.") + names[k], std::move(inv));
  }
  return img;
}

// The same at full resolution with one band "G" (every photosite, 540 nm), sampled 1:1: the
// layout in which photosites tile the frame, so that box-averaged photosites keep a small
// source's energy exactly and any loss is the unwarp's.
rv::image::RadianceImage truth_image_full(
    const rv::sim::MirrorView& view,
    const std::function<double(const Eigen::Vector3d&, double, double)>& radiance) {
  const std::size_t w = rv::test_support::kWidth, h = rv::test_support::kHeight;
  rv::image::RadianceImage img(w, h, {{.name = "G"}});
  const rv::sim::MirrorTracer tracer(view);
  auto& l = img.plane("G");
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const double su = static_cast<double>(x) + 0.5, sv = static_cast<double>(y) + 0.5;
      const auto t = tracer.trace(su, sv);
      if (t.status == rv::sim::TraceStatus::sky_or_ground_ray) {
        const Eigen::Vector3d d(t.outgoing.direction.x, t.outgoing.direction.y,
                                t.outgoing.direction.z);
        l[y * w + x] = static_cast<float>(radiance(d, su, sv) *
                                          rv::sim::aluminium_reflectance(540.0, t.incidence_rad()));
      }
    }
  img.set_extra_plane("uncertainty.G");
  return img;
}

// The pipeline's mirror reflectance per output band: the certificate values (normal
// incidence) of the simulator's aluminium at the bands' wavelengths.
std::vector<MirrorReflectance> certificate() {
  std::vector<MirrorReflectance> r(3);
  const double nm[3] = {600.0, 540.0, 460.0};
  for (std::size_t k = 0; k < 3; ++k) {
    r[k].r0 = rv::sim::aluminium_reflectance(nm[k], 0.0);
    r[k].r0_rel_sigma = 0.002;
  }
  return r;
}

}  // namespace

TEST_CASE(
    "virtual rig: the unwarped sky's directions are right to 0.05 deg RMS with exact corners") {
  const CalibratedMirror m = calibrate(true, 0.0);
  const UnwarpMap map = map_for(m, 256, 1);
  const DirectionError sky = direction_error(m, map, true);
  const DirectionError below = direction_error(m, map, false);
  MESSAGE(
      fmt::format("sky: {} pixels, RMS {:.4f} deg, max {:.4f} deg; below the horizon: {} pixels, "
                  "RMS {:.4f} deg; samples off the mirror: {}",
                  sky.pixels, sky.rms_deg, sky.max_deg, below.pixels, below.rms_deg,
                  sky.not_mirror + below.not_mirror));
  CHECK(sky.pixels > 40000);
  CHECK(sky.rms_deg < 0.05);
  CHECK(below.rms_deg <
        0.10);  // towards the rim the model's bias grows (docs/validation/mirror.md)
  // No pixel the map calls measured sees anything but the world (no body, mount or rim).
  CHECK(sky.not_mirror + below.not_mirror == 0);
}

TEST_CASE("virtual rig: with 0.1 px corner noise the direction error follows the calibration's") {
  const CalibratedMirror m = calibrate(true, rv::test_support::kNoisePx);
  const DirectionError sky = direction_error(m, map_for(m, 256, 1), true);
  MESSAGE(
      fmt::format("noisy corners: sky RMS {:.4f} deg, max {:.4f} deg", sky.rms_deg, sky.max_deg));
  // The calibration's own sky error with this noise is 0.10° (tests/unit/calib_mirror); the
  // unwarp adds nothing measurable to it.
  CHECK(sky.rms_deg < 0.15);
}

TEST_CASE(
    "virtual rig: a uniform sky unwarps to a uniform map within its noise, 4 pi accounted for") {
  const CalibratedMirror m = calibrate(true, 0.0);
  const double l0 = 0.01;  // W m-2 sr-1 nm-1
  const auto img = truth_image(
      m.view, [&](const Eigen::Vector3d&, double, double) { return l0; }, 0.01, 3);
  const UnwarpMap map = map_for(m, 256, 2);
  ResampleSummary summary;
  const auto sphere = resample_hemisphere(map, img, channel_sampling_of(img, "truth"),
                                          certificate(), "truth", 2, &summary);
  REQUIRE_NOTHROW(rv::sphere::check_sphere_map(sphere, "unwarped"));
  CHECK(summary.saturated == 0);
  CHECK(summary.invalid_input == 0);
  // Per 10° band of elevation the mean is L0 to 0.3 % (the angle factor's approximation is
  // < 0.1 %, the noise of the mean < 0.05 %), and the scatter is below the photosite noise.
  for (const char* band : {"R", "G", "B"}) {
    const auto& l = sphere.plane(band);
    const auto& u = sphere.extra_plane(std::string("uncertainty.") + band);
    double all_sum = 0, all_sum2 = 0, sigma_sum = 0;
    std::size_t all_n = 0;
    for (int bin = -1; bin < 9; ++bin) {
      double sum = 0;
      std::size_t n = 0;
      for (std::size_t y = 0; y < 256; ++y) {
        const double e = map.grid.elevation_rad(y) / kDeg;
        if (e < bin * 10.0 || e >= (bin + 1) * 10.0)
          continue;
        for (std::size_t x = 0; x < 512; ++x)
          if (rv::sphere::provenance_at(sphere, y * 512 + x) == rv::sphere::Provenance::measured) {
            const double v = static_cast<double>(l[y * 512 + x]);
            sum += v;
            all_sum += v;
            all_sum2 += v * v;
            sigma_sum += static_cast<double>(u[y * 512 + x]);
            ++n;
            ++all_n;
          }
      }
      if (n < 100)
        continue;
      INFO(band << " elevation " << bin * 10 << " deg: " << n << " pixels");
      CHECK(sum / static_cast<double>(n) / l0 == doctest::Approx(1.0).epsilon(0.003));
    }
    const double mean = all_sum / static_cast<double>(all_n);
    const double scatter = std::sqrt(all_sum2 / static_cast<double>(all_n) - mean * mean) / mean;
    const double stated = sigma_sum / static_cast<double>(all_n) / mean;
    MESSAGE(fmt::format("{}: scatter {:.4f}, stated uncertainty {:.4f} (relative)", band, scatter,
                        stated));
    CHECK(scatter < 0.01);     // averaging photosites only reduces the 1 % noise
    CHECK(stated >= scatter);  // the stated uncertainty is an upper bound
  }
  // The provenance and the categories account for the whole sphere.
  const auto stats = rv::sphere::sphere_statistics(sphere);
  double total = 0;
  for (double s : stats.solid_angle_sr)
    total += s;
  CHECK(std::abs(total - 4 * kPi) < 1e-6);
  CHECK(stats.solid_angle_sr[1] ==
        doctest::Approx(map.solid_angle_sr(MapCategory::measured)).epsilon(1e-12));
}

TEST_CASE("virtual rig: a tiny bright sun keeps its energy wherever it falls on the grid") {
  const CalibratedMirror m = calibrate(true, 0.0);
  const UnwarpMap map = map_for(m, 1024, 2);  // the 2048 x 1024 map of issue 8
  const double radius = 0.2666 * kDeg, l_sky = 0.01, l_sun = 2.0e4 * l_sky;
  const double omega_sun = 2 * kPi * (1 - std::cos(radius));
  const rv::sim::MirrorTracer tracer(m.view);
  for (double shift : {0.0, 0.33, 0.61}) {
    // Sun at elevation 40° + a fraction of an output pixel, azimuth 135° + the same.
    const double pixel = kPi / 1024.0;
    const double el = 40 * kDeg + shift * pixel, az = 135 * kDeg + shift * pixel;
    const Eigen::Vector3d sun(std::cos(el) * std::sin(az), std::cos(el) * std::cos(az),
                              std::sin(el));
    const double cos_r = std::cos(radius);
    // Each photosite near the sun is an area average over 12 × 12 traced positions.
    const auto radiance = [&](const Eigen::Vector3d& d, double su, double sv) {
      if (d.dot(sun) < std::cos(1.5 * kDeg))
        return l_sky;
      double cover = 0;
      for (int a = 0; a < 12; ++a)
        for (int b = 0; b < 12; ++b) {
          const auto t = tracer.trace(su - 0.5 + (a + 0.5) / 12.0, sv - 0.5 + (b + 0.5) / 12.0);
          if (t.status == rv::sim::TraceStatus::sky_or_ground_ray &&
              Eigen::Vector3d(t.outgoing.direction.x, t.outgoing.direction.y,
                              t.outgoing.direction.z)
                      .dot(sun) >= cos_r)
            cover += 1.0 / 144.0;
        }
      return l_sky + cover * (l_sun - l_sky);
    };
    const auto img = truth_image_full(m.view, radiance);
    const auto sphere = resample_hemisphere(map, img, channel_sampling_of(img, "truth"),
                                            {certificate()[1]}, "truth");
    // ∫ (L − L_sky) dΩ over 2° around the sun against (L_sun − L_sky) Ω_sun.
    double excess = 0, peak = 0;
    const auto& g = sphere.plane("G");
    for (std::size_t y = 0; y < 1024; ++y)
      for (std::size_t x = 0; x < 2048; ++x) {
        const auto dir = map.grid.direction(x, y);
        if (Eigen::Vector3d(dir[0], dir[1], dir[2]).dot(sun) < std::cos(2 * kDeg))
          continue;
        REQUIRE(rv::sphere::provenance_at(sphere, y * 2048 + x) ==
                rv::sphere::Provenance::measured);
        excess += (static_cast<double>(g[y * 2048 + x]) - l_sky) * map.grid.solid_angle_sr(y);
        peak = std::fmax(peak, static_cast<double>(g[y * 2048 + x]));
      }
    const double ratio = excess / ((l_sun - l_sky) * omega_sun);
    MESSAGE(fmt::format("sun shifted by {:.2f} px: energy ratio {:.4f}, peak {:.3f} of the disk",
                        shift, ratio, peak / l_sun));
    // Energy kept to 2 %: the photosites' 12 × 12 coverage (±0.5 %), the reflectance's angle
    // factor (< 0.1 %) and the unified model's 0.01° bias at the sun's edge. (Through a CFA
    // channel, which samples only a quarter or half of the frame, a sun two photosites wide
    // is aliased by the sensor itself: docs/reference/unwarping.md.)
    CHECK(ratio == doctest::Approx(1.0).epsilon(0.02));
  }
}

TEST_CASE("virtual rig: sky and ground hemispheres merge into one sphere with an agreeing seam") {
  const CalibratedMirror up = calibrate(true, 0.0), down = calibrate(false, 0.0);
  const double l0 = 0.02;
  const auto sky_img = truth_image(
      up.view, [&](const Eigen::Vector3d&, double, double) { return l0; }, 0.005, 11);
  auto ground_img = truth_image(
      down.view, [&](const Eigen::Vector3d&, double, double) { return l0; }, 0.005, 12);
  const UnwarpMap sky_map = map_for(up, 128, 2), ground_map = map_for(down, 128, 2);
  const auto sky = resample_hemisphere(sky_map, sky_img, channel_sampling_of(sky_img, "sky"),
                                       certificate(), "sky");
  const auto ground = resample_hemisphere(
      ground_map, ground_img, channel_sampling_of(ground_img, "ground"), certificate(), "ground");
  MergeSummary summary;
  const auto merged = merge_hemispheres(sky, "sky", ground, "ground", {}, &summary);
  REQUIRE_NOTHROW(rv::sphere::check_sphere_map(merged, "merged"));
  CHECK(summary.from_sky > 0);
  CHECK(summary.from_ground > 0);
  CHECK(summary.blended > 0);
  for (const SeamAgreement& a : summary.agreement) {
    MESSAGE(fmt::format("{}: {} overlap pixels, mean relative difference {:+.5f}", a.band, a.pixels,
                        a.mean_relative_difference));
    CHECK(a.pixels > 500);
    CHECK(std::abs(a.mean_relative_difference) < 0.002);
  }
  // Only the blind spots at the zenith and the nadir are left unmeasured.
  const auto stats = rv::sphere::sphere_statistics(merged);
  double total = 0;
  for (double s : stats.solid_angle_sr)
    total += s;
  CHECK(std::abs(total - 4 * kPi) < 1e-6);
  const double blind = 2 * 2 * kPi * (1 - std::cos(5.0 * kDeg));
  CHECK(stats.solid_angle_sr[0] > blind);
  CHECK(stats.solid_angle_sr[0] < 1.5 * blind);
  // A ground camera reading 5 % high shows in the seam statistic.
  ground_img.plane("R") = [&] {
    auto p = ground_img.plane("R");
    for (float& v : p)
      v *= 1.05F;
    return p;
  }();
  const auto ground_high = resample_hemisphere(
      ground_map, ground_img, channel_sampling_of(ground_img, "ground"), certificate(), "ground");
  merge_hemispheres(sky, "sky", ground_high, "ground", {}, &summary);
  CHECK(summary.agreement[0].mean_relative_difference == doctest::Approx(-0.0488).epsilon(0.05));
}

TEST_CASE(
    "virtual rig: a saturated sun is left for the fill, inside the blind spot it is nothing") {
  const CalibratedMirror m = calibrate(true, 0.0);
  const UnwarpMap map = map_for(m, 256, 2);
  auto img = truth_image(
      m.view, [](const Eigen::Vector3d&, double, double) { return 0.01; }, 0.0, 1);
  // Saturate the photosites around the image of a sun at 80° zenith (near the rim) and of a
  // sun at the zenith (inside the blind spot).
  const auto mark = [&](double el_deg, double az_deg) {
    const double el = el_deg * kDeg, az = az_deg * kDeg;
    const auto px = rv::calib::mirror::project(
        m.calibration.intrinsics, rv::calib::mirror::world_to_unified(
                                      m.orientation, {std::cos(el) * std::sin(az),
                                                      std::cos(el) * std::cos(az), std::sin(el)}));
    REQUIRE(px.has_value());
    for (const char* c : {"R", "G1", "G2", "B"}) {
      auto& s = img.extra_plane(std::string("saturated.") + c);
      for (std::size_t y = 0; y < img.height(); ++y)
        for (std::size_t x = 0; x < img.width(); ++x)
          if (std::hypot(2.0 * static_cast<double>(x) - px->u_px,
                         2.0 * static_cast<double>(y) - px->v_px) < 6.0)
            s[y * img.width() + x] = 1.0F;
    }
  };
  mark(-9.0, 200.0);  // below the horizon, 99° from the axis: inside the rim's margin
  mark(90.0, 0.0);
  ResampleSummary summary;
  const auto sphere = resample_hemisphere(map, img, channel_sampling_of(img, "truth"),
                                          certificate(), "truth", 2, &summary);
  CHECK(summary.saturated > 0);
  std::size_t saturated_above_85 = 0;
  for (std::size_t y = 0; y < 256; ++y)
    for (std::size_t x = 0; x < 512; ++x)
      if (sphere.is_saturated(y * 512 + x)) {
        CHECK(rv::sphere::provenance_at(sphere, y * 512 + x) == rv::sphere::Provenance::invalid);
        if (map.grid.elevation_rad(y) > 85 * kDeg)
          ++saturated_above_85;
      }
  CHECK(saturated_above_85 == 0);  // the zenith sun is in the blind spot: no pixel claims it
  for (float v : sphere.plane("G"))
    REQUIRE(std::isfinite(v));
}

TEST_CASE("virtual rig: the nominal orientation is the assembly's (exact corners, level rig)") {
  for (const bool up : {true, false}) {
    const CalibratedMirror m = calibrate(up, 0.0);
    const auto nominal =
        rv::calib::mirror::nominal_orientation(up ? MirrorRole::up : MirrorRole::down);
    // Angle of the rotation R_nominal^T R_measured.
    double trace = 0;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t k = 0; k < 3; ++k)
        trace += nominal.world_to_camera[k][i] * m.orientation.world_to_camera[k][i];
    const double angle_deg = std::acos(std::clamp((trace - 1) / 2, -1.0, 1.0)) / kDeg;
    MESSAGE(fmt::format("{} mirror: measured orientation {:.4f} deg from the nominal",
                        up ? "sky" : "ground", angle_deg));
    CHECK(angle_deg < 0.02);
  }
}

TEST_CASE("virtual rig: a decentred, tilted mirror (rigs/sim.toml) keeps the nominal orientation") {
  const rv::sim::MirrorMisalignment sim{.decentre_x_m = 0.30e-3,
                                        .decentre_y_m = -0.20e-3,
                                        .tilt_x_rad = 0.15 * kDeg,
                                        .tilt_y_rad = -0.10 * kDeg};
  const CalibratedMirror m = calibrate(true, 0.0, sim);
  const auto nominal = rv::calib::mirror::nominal_orientation(MirrorRole::up);
  double trace = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < 3; ++k)
      trace += nominal.world_to_camera[k][i] * m.orientation.world_to_camera[k][i];
  const double angle_deg = std::acos(std::clamp((trace - 1) / 2, -1.0, 1.0)) / kDeg;
  const DirectionError sky = direction_error(m, map_for(m, 256, 1), true);
  MESSAGE(fmt::format(
      "rigs/sim.toml misalignment: orientation {:.4f} deg from nominal; sky RMS {:.4f} deg",
      angle_deg, sky.rms_deg));
  // The principal point and the distortion terms absorb a decentre and tilt this small: the
  // best orientation stays within 0.04 deg of the nominal one (measured 0.036 deg).
  CHECK(angle_deg < 0.1);
  CHECK(sky.rms_deg < 0.05);
}

TEST_CASE(
    "virtual rig: a strongly tilted mirror is unwarped with the unified model's known error") {
  // Tilted 2 deg and 1 deg, decentred 1.1 mm: the unified model is 0.075 deg RMS off the
  // exact model for the sky at infinity (docs/reference/mirror-model.md), but calibrated
  // from boards 0.35-0.5 m away it is 0.38 deg off over the sky (measured) while the boards'
  // RMS (0.05 px) looks perfect: the near boards see the tilted, non-central mirror through
  // other viewpoints than the sky does. Such a mirror needs the sun track's refinement (or
  // re-mounting); the map still never calls a pixel off the mirror measured.
  const rv::sim::MirrorMisalignment tilted{.decentre_x_m = 1.0e-3,
                                           .decentre_y_m = 0.5e-3,
                                           .tilt_x_rad = 2.0 * kDeg,
                                           .tilt_y_rad = 1.0 * kDeg};
  const CalibratedMirror m = calibrate(true, 0.0, tilted);
  const DirectionError sky = direction_error(m, map_for(m, 256, 1), true);
  MESSAGE(
      fmt::format("tilted mirror: sky RMS {:.4f} deg, max {:.4f} deg, calibration RMS {:.3f} px",
                  sky.rms_deg, sky.max_deg, m.calibration.rms_px));
  CHECK(sky.rms_deg < 0.5);
  CHECK(sky.rms_deg > 0.1);  // the effect is real: if it vanished the docs would be wrong
  CHECK(sky.not_mirror == 0);
}
