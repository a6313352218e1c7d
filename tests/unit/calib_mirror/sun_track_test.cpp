// The mirror orientation from the sun track (sun_track_fit.hpp) against known truth: the
// virtual rig turned by a heading, pitch and roll error (rv/sim/rig_attitude.hpp), the sun's
// image placed by the exact mirror tracer (rv/sim/mirror_inverse.hpp) with centroid noise,
// and one day rendered end to end (DNG frames through LibRaw and the centroid search).
// Calibrations: the unified model fitted to the exact mirror (unified_fit.hpp), a stand-in
// for a chessboard calibration that carries no noise of its own.
#include <doctest/doctest.h>
#include <spdlog/fmt/fmt.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include <unistd.h>

#include "rv/calib/mirror/exact_mirror_model.hpp"
#include "rv/calib/mirror/sun_centroid.hpp"
#include "rv/calib/mirror/sun_day.hpp"
#include "rv/calib/mirror/sun_track_fit.hpp"
#include "rv/calib/mirror/unified_fit.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/image/sidecar.hpp"
#include "rv/raw/raw_decoder.hpp"
#include "rv/sim/capture_kinds.hpp"
#include "rv/sim/mirror_inverse.hpp"
#include "rv/sim/rig_attitude.hpp"
#include "rv/sun/solar_position.hpp"

using namespace rv::calib::mirror;

namespace {

constexpr double kP = 0.020, kRim = 0.025, kDistance = 0.700;  // rigs/sim.toml
constexpr std::size_t kWidth = 1504, kHeight = 1000;           // half a D100 frame
const Site kWarren{42.5128, -83.0353, 155.0};                  // rigs/sim.toml's site
const rv::sim::RigAttitude kAttitude{3.2, 0.4, -0.3};

rv::sim::MirrorView sky_view(const rv::sim::MirrorMisalignment& m = {}) {
  rv::sim::MirrorAssemblySpec spec;
  spec.camera.pixel_pitch_m = 2 * 7.8e-6;
  spec.camera.width_px = kWidth;
  spec.camera.height_px = kHeight;
  spec.camera.principal_point_offset_x_px = 4.0;
  spec.camera.principal_point_offset_y_px = -3.0;
  spec.camera.k1 = -0.02;
  spec.focal_parameter_m = kP;
  spec.rim_radius_m = kRim;
  spec.camera_distance_m = kDistance;
  spec.camera.focal_length_m = rv::sim::focal_length_to_fit_rim_m(
      kRim, kP, kDistance, spec.camera.pixel_pitch_m, kWidth, kHeight, 0.95);
  spec.occluder_radius_m = 0.040;
  spec.facing_up = true;
  spec.misalignment = m;
  return rv::sim::make_mirror_view(spec);
}

// The same assembly in the calibration library's parameters (OpenCV pixel convention).
ExactMirrorModel exact_of(const rv::sim::MirrorView& view, const rv::sim::MirrorMisalignment& m,
                          double p = kP, double distance = kDistance, double rim = kRim) {
  ExactMirrorModel e;
  e.fu_px = e.fv_px = rv::sim::focal_length_px(view.camera);
  const rv::sim::Pixel c = rv::sim::principal_point(view.camera);
  e.cu_px = c.u_px - 0.5;
  e.cv_px = c.v_px - 0.5;
  e.k1 = view.camera.k1;
  e.k2 = view.camera.k2;
  e.focal_parameter_m = p;
  e.camera_distance_m = distance;
  e.decentre_x_m = m.decentre_x_m;
  e.decentre_y_m = m.decentre_y_m;
  e.tilt_x_rad = m.tilt_x_rad;
  e.tilt_y_rad = m.tilt_y_rad;
  e.rim_radius_m = rim;
  return e;
}

// The stand-in calibration and the orientation that a level, north-aligned rig has under it:
// d_unified = R_fit S d_camera (unified_fit.hpp) and d_camera = R_nominal d_world, so
// world_to_camera = S R_fit S R_nominal (mirror_orientation.hpp).
struct StandIn {
  UnifiedIntrinsics intrinsics, sigma;
  Eigen::Matrix3d level;
};

StandIn stand_in(const ExactMirrorModel& model, int width, int height) {
  UnifiedFitOptions options;
  options.grid = 32;  // 32 × 32 samples: ample for 9 parameters, and quick under ASan
  const UnifiedApproximation fit = fit_unified_to_exact(model, width, height, options);
  StandIn s;
  s.intrinsics = fit.intrinsics;
  // Priors of a chessboard calibration (virtual_rig_test.cpp measures σ of this size).
  s.sigma.gamma1_px = s.sigma.gamma2_px = 0.5;
  s.sigma.u0_px = s.sigma.v0_px = 0.3;
  s.sigma.k1 = 0.002;
  const Eigen::Vector3d aa(fit.rotation[0], fit.rotation[1], fit.rotation[2]);
  const Eigen::Matrix3d r_fit =
      aa.norm() > 0 ? Eigen::AngleAxisd(aa.norm(), aa.normalized()).toRotationMatrix()
                    : Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d s_flip = Eigen::Vector3d(1, 1, -1).asDiagonal();
  Eigen::Matrix3d nominal;
  const Matrix3 n = nominal_orientation(MirrorRole::up).world_to_camera;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      nominal(i, j) = n[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  s.level = s_flip * r_fit * s_flip * nominal;
  return s;
}

// The orientation the fit should find for a rig turned by `attitude`: level · Aᵀ.
RigAngles expected_angles(const StandIn& s, const rv::sim::RigAttitude& attitude) {
  const rv::sim::Rotation a = rv::sim::rig_to_world(attitude);
  Eigen::Matrix3d am;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      am(i, j) = a.element(i, j);
  const Eigen::Matrix3d r = s.level * am.transpose();
  Matrix3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = r(i, j);
  return rig_angles(m, MirrorRole::up);
}

rv::sun::CivilTime local(int hour, int minute) {
  return {2026, 6, 21, hour, minute, 0.0, -4.0};
}

// The sun's image through the turned rig, every `step_min` from 05:00 to 21:40 local time,
// with Gaussian centroid noise; frames where no pixel sees the sun are left out.
std::vector<SunObservation> traced_day(const rv::sim::MirrorView& turned, double noise_px,
                                       int step_min, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, noise_px);
  std::vector<SunObservation> out;
  for (int m = 5 * 60; m <= 21 * 60 + 40; m += step_min) {
    const rv::sun::CivilTime t = local(m / 60, m % 60);
    rv::sun::SolarPositionInput in = rv::sun::solar_position_input(
        t, kWarren.latitude_deg, kWarren.longitude_deg, kWarren.elevation_m);
    const rv::Vec3 d = rv::sun::sun_direction_enu(rv::sun::solar_position(in));
    const auto pixel = rv::sim::find_pixel_for_direction(turned, d);
    if (!pixel)
      continue;
    out.push_back({fmt::format("{:02d}:{:02d}", t.hour, t.minute),
                   {pixel->u_px - 0.5 + noise(random), pixel->v_px - 0.5 + noise(random)},
                   noise_px > 0 ? noise_px : 0.01,
                   t});
  }
  return out;
}

}  // namespace

TEST_CASE("sun track: heading, pitch and roll of a turned rig from traced sun positions") {
  const rv::sim::MirrorView view = sky_view();
  const StandIn s = stand_in(exact_of(view, {}), kWidth, kHeight);
  const rv::sim::MirrorView turned =
      rv::sim::rotated_mirror_view(view, rv::sim::rig_to_world(kAttitude));
  const double noise_px = 0.05;  // a centroid at full resolution: sun disk 7-14 px across
  const std::vector<SunObservation> obs = traced_day(turned, noise_px, 20, 3);
  REQUIRE(obs.size() > 40);
  const SunTrackResult r = fit_sun_track(obs, s.intrinsics, s.sigma, kWarren, SunTrackOptions{});
  const RigAngles want = expected_angles(s, kAttitude);
  MESSAGE(fmt::format(
      "{} frames used, {} rejected; heading {:.5f} ± {:.5f} (truth {}), pitch {:.5f} ± {:.5f} "
      "(truth {}), roll {:.5f} ± {:.5f} (truth {}); RMS {:.4f} px, Wahba start {:.4f} px "
      "({:.4f} deg), {} iterations",
      r.used.size(), r.rejected.size(), r.heading_deg, r.heading_sigma_deg, kAttitude.heading_deg,
      r.pitch_deg, r.pitch_sigma_deg, kAttitude.pitch_deg, r.roll_deg, r.roll_sigma_deg,
      kAttitude.roll_deg, r.rms_px, r.initial_rms_px, r.wahba_rms_deg, r.iterations.size()));
  // The requirement: the heading within 0.05° (the aligned mirror makes the level
  // orientation nominal, so the applied attitude is the truth for all three angles).
  CHECK(std::abs(r.heading_deg - kAttitude.heading_deg) < 0.05);
  CHECK(std::abs(r.pitch_deg - kAttitude.pitch_deg) < 0.05);
  CHECK(std::abs(r.roll_deg - kAttitude.roll_deg) < 0.05);
  // Noise-limited: the error is within 4σ of the reported uncertainty (plus 0.002° for the
  // unified model's approximation of the non-central mirror, measured 1e-5° in
  // exact_model_test.cpp), and the RMS matches the noise, σ √2 √((2N − 3)/2N), within 25 %.
  CHECK(std::abs(r.heading_deg - want.heading_deg) < 4 * r.heading_sigma_deg + 0.002);
  CHECK(std::abs(r.pitch_deg - want.pitch_deg) < 4 * r.pitch_sigma_deg + 0.002);
  CHECK(std::abs(r.roll_deg - want.roll_deg) < 4 * r.roll_sigma_deg + 0.002);
  const double n = static_cast<double>(r.used.size());
  CHECK(r.rms_px ==
        doctest::Approx(noise_px * std::sqrt(2.0 * (2 * n - 3) / (2 * n))).epsilon(0.25));
  // The frames before sunrise and after sunset are named with the reason.
  REQUIRE_FALSE(r.rejected.empty());
  CHECK(r.rejected.front().reason.find("below the 2.0° limit") != std::string::npos);
  // The orientation file's rotation agrees with the angles, and its σ are the angles' size.
  const RigAngles back = rig_angles(r.orientation.world_to_camera, MirrorRole::up);
  CHECK(back.heading_deg == doctest::Approx(r.heading_deg).epsilon(1e-12));
  validate(r.orientation, "test");
  CHECK(r.orientation.sigma_rad[2] * 180 / M_PI ==
        doctest::Approx(r.heading_sigma_deg).epsilon(0.2));  // heading ≈ rotation about up
  // The Wahba start alone is already within the noise of the answer (the lift is exact to
  // the unified model's approximation), so Levenberg-Marquardt needs few iterations.
  CHECK(r.wahba_rms_deg < 0.05);
  CHECK(r.iterations.size() < 20);
}

TEST_CASE("sun track: a mirror tilted in its mount adds to pitch and roll but not to heading") {
  // rigs/sim.toml's mirror misalignment: 0.3 / −0.2 mm decentre, 0.15° / −0.10° tilt.
  const rv::sim::MirrorMisalignment m{0.30e-3, -0.20e-3, 0.15 * M_PI / 180, -0.10 * M_PI / 180};
  const rv::sim::MirrorView view = sky_view(m);
  const StandIn s = stand_in(exact_of(view, m), kWidth, kHeight);
  const rv::sim::MirrorView turned =
      rv::sim::rotated_mirror_view(view, rv::sim::rig_to_world(kAttitude));
  const SunTrackResult r = fit_sun_track(traced_day(turned, 0.05, 20, 5), s.intrinsics, s.sigma,
                                         kWarren, SunTrackOptions{});
  const RigAngles want = expected_angles(s, kAttitude);
  MESSAGE(
      fmt::format("heading {:.5f} (truth {}), pitch {:.5f} (with the mirror tilt {:.5f}), "
                  "roll {:.5f} (with the mirror tilt {:.5f})",
                  r.heading_deg, kAttitude.heading_deg, r.pitch_deg, want.pitch_deg, r.roll_deg,
                  want.roll_deg));
  CHECK(std::abs(r.heading_deg - kAttitude.heading_deg) < 0.05);
  CHECK(std::abs(r.pitch_deg - want.pitch_deg) < 4 * r.pitch_sigma_deg + 0.005);
  CHECK(std::abs(r.roll_deg - want.roll_deg) < 4 * r.roll_sigma_deg + 0.005);
}

TEST_CASE(
    "sun track: refining the intrinsics under their priors pulls a focal length 1 sigma off back") {
  const rv::sim::MirrorView view = sky_view();
  StandIn s = stand_in(exact_of(view, {}), kWidth, kHeight);
  const UnifiedIntrinsics truth = s.intrinsics;
  const rv::sim::MirrorView turned =
      rv::sim::rotated_mirror_view(view, rv::sim::rig_to_world(kAttitude));
  const std::vector<SunObservation> obs = traced_day(turned, 0.05, 15, 9);
  s.intrinsics.gamma1_px += 0.5;  // a calibration 1σ off in focal length
  s.intrinsics.gamma2_px += 0.5;
  SunTrackOptions options;
  const SunTrackResult plain = fit_sun_track(obs, s.intrinsics, s.sigma, kWarren, options);
  options.refine_intrinsics = true;
  const SunTrackResult refined = fit_sun_track(obs, s.intrinsics, s.sigma, kWarren, options);
  MESSAGE(fmt::format(
      "gamma off by 0.5 px, {} frames: RMS {:.4f} px fixed, {:.4f} px refined; gamma1 {:.3f} "
      "± {:.3f} (truth {:.3f}); heading {:.5f} / {:.5f}",
      refined.used.size(), plain.rms_px, refined.rms_px, refined.intrinsics.gamma1_px,
      refined.sigma.gamma1_px, truth.gamma1_px, plain.heading_deg, refined.heading_deg));
  CHECK(refined.intrinsics_refined);
  CHECK(refined.rms_px < plain.rms_px);
  // The sun's zenith angles over a day (19°–92°) constrain the radial scale: γ returns toward
  // the truth and its σ shrinks below the prior's.
  CHECK(std::abs(refined.intrinsics.gamma1_px - truth.gamma1_px) < 0.25);
  CHECK(refined.sigma.gamma1_px < s.sigma.gamma1_px);
  CHECK(std::abs(refined.heading_deg - kAttitude.heading_deg) < 0.05);
  // Without priors there is nothing to refine against: a clear error.
  UnifiedIntrinsics no_sigma{};
  CHECK_THROWS_WITH_AS(fit_sun_track(obs, s.intrinsics, no_sigma, kWarren, options),
                       doctest::Contains("without their uncertainties"), rv::Error);
}

TEST_CASE("sun track: too few frames or too short a track is a clear error, never a number") {
  const rv::sim::MirrorView view = sky_view();
  const StandIn s = stand_in(exact_of(view, {}), kWidth, kHeight);
  const std::vector<SunObservation> day = traced_day(view, 0.05, 60, 1);
  REQUIRE(day.size() > 6);
  // Two usable frames (the first frame is before sunrise and rejected).
  std::vector<SunObservation> few(day.begin(), day.begin() + 3);
  const std::vector<RejectedView> hidden = {{"day-7.dng", "no saturated photosite"}};
  CHECK_THROWS_WITH_AS(fit_sun_track(few, s.intrinsics, s.sigma, kWarren, {}, hidden),
                       doctest::Contains("too few sun observations to orient the mirror"),
                       rv::Error);
  const std::string low_sun = few[0].name + ": the sun is";
  CHECK_THROWS_WITH_AS(fit_sun_track(few, s.intrinsics, s.sigma, kWarren, {}, hidden),
                       doctest::Contains(low_sun.c_str()), rv::Error);
  CHECK_THROWS_WITH_AS(fit_sun_track(few, s.intrinsics, s.sigma, kWarren, {}, hidden),
                       doctest::Contains("day-7.dng: no saturated photosite"), rv::Error);
  // Five frames within 20 minutes: the sun moves 5°, the rotation about it is undetermined.
  std::vector<SunObservation> short_track;
  for (int k = 0; k < 5; ++k) {
    const rv::sun::CivilTime t = local(12, 5 * k);
    rv::sun::SolarPositionInput in = rv::sun::solar_position_input(
        t, kWarren.latitude_deg, kWarren.longitude_deg, kWarren.elevation_m);
    const auto p = rv::sim::find_pixel_for_direction(
        view, rv::sun::sun_direction_enu(rv::sun::solar_position(in)));
    REQUIRE(p.has_value());
    short_track.push_back({fmt::format("noon+{}", 5 * k), {p->u_px - 0.5, p->v_px - 0.5}, 0.05, t});
  }
  CHECK_THROWS_WITH_AS(fit_sun_track(short_track, s.intrinsics, s.sigma, kWarren, {}),
                       doctest::Contains("the sun track is too short"), rv::Error);
  // Bad input is an error naming the frame.
  std::vector<SunObservation> bad = day;
  bad[3].sigma_px = 0;
  CHECK_THROWS_WITH_AS(fit_sun_track(bad, s.intrinsics, s.sigma, kWarren, {}),
                       doctest::Contains("bad sun observation"), rv::Error);
  bad[3].sigma_px = 0.1;
  bad[3].centroid.u_px = NAN;
  CHECK_THROWS_WITH_AS(fit_sun_track(bad, s.intrinsics, s.sigma, kWarren, {}),
                       doctest::Contains("bad sun observation"), rv::Error);
}

TEST_CASE("sun track: the angle definitions round-trip and follow the compass") {
  for (const RigAngles a :
       {RigAngles{3.2, 0.4, -0.3}, RigAngles{-120, 10, 20}, RigAngles{0, 0, 0}}) {
    const RigAngles b = rig_angles(world_to_camera_from_angles(a, MirrorRole::up), MirrorRole::up);
    CHECK(b.heading_deg == doctest::Approx(a.heading_deg).epsilon(1e-12));
    CHECK(b.pitch_deg == doctest::Approx(a.pitch_deg).epsilon(1e-12));
    CHECK(b.roll_deg == doctest::Approx(a.roll_deg).epsilon(1e-12));
  }
  // The simulator's attitude and the fit's angles are the same definitions: a rig turned by
  // heading 90° has its north axis pointing east.
  const rv::sim::Rotation a = rv::sim::rig_to_world({90, 0, 0});
  CHECK(a.apply({0, 1, 0}).x == doctest::Approx(1.0));
  const rv::sim::Rotation p = rv::sim::rig_to_world({0, 10, 0});  // north axis raised
  CHECK(p.apply({0, 1, 0}).z == doctest::Approx(std::sin(10 * M_PI / 180)));
  const rv::sim::Rotation r = rv::sim::rig_to_world({0, 0, 10});  // east side lowered
  CHECK(r.apply({1, 0, 0}).z == doctest::Approx(-std::sin(10 * M_PI / 180)));
}

TEST_CASE("sun track end to end: a rendered day of DNG frames through the centroid search") {
  namespace fs = std::filesystem;
  const double scale = 0.25;  // 752 × 500 px: the sun disk is 2-4 px across
  const rv::sim::VirtualRig rig =
      rv::sim::make_virtual_rig(rv::firmware::load_rig_config(RV_RIGS_DIR "/sim.toml"));
  const fs::path dir =
      fs::temp_directory_path() / ("rv_sun_track_test_" + std::to_string(getpid()));
  fs::remove_all(dir);
  rv::sim::SimulationSettings settings;
  settings.scale = scale;
  settings.previews = false;
  settings.threads = 2;
  const nlohmann::json manifest = rv::sim::simulate_day(
      rig, settings, {.interval_min = 45, .rig_attitude = kAttitude, .exposure_s = 1.0 / 8000},
      dir);
  // The calibration stand-in for the scaled rig's exact mirror (with its misalignment).
  const rv::sim::VirtualRig small = rv::sim::scaled_rig(rig, scale);
  const auto& sim = *small.up.config.simulation;
  const rv::sim::MirrorMisalignment m{sim.decentre_x_mm * 1e-3, sim.decentre_y_mm * 1e-3,
                                      sim.tilt_x_deg * M_PI / 180, sim.tilt_y_deg * M_PI / 180};
  const int w = static_cast<int>(small.up_view.camera.width_px);
  const int h = static_cast<int>(small.up_view.camera.height_px);
  const StandIn s =
      stand_in(exact_of(small.up_view, m, rig.config.mirror_up.focal_parameter_mm * 1e-3,
                        rig.config.mirror_up.camera_distance_mm * 1e-3,
                        rig.config.mirror_up.rim_radius_mm * 1e-3),
               w, h);
  MESSAGE(fmt::format(
      "stand-in calibration {}x{}: xi {:.17g} gamma {:.17g} {:.17g} centre {:.17g} "
      "{:.17g} k1 {:.17g} k2 {:.17g} p1 {:.17g} p2 {:.17g}",
      w, h, s.intrinsics.xi, s.intrinsics.gamma1_px, s.intrinsics.gamma2_px, s.intrinsics.u0_px,
      s.intrinsics.v0_px, s.intrinsics.k1, s.intrinsics.k2, s.intrinsics.p1, s.intrinsics.p2));
  std::vector<SunObservation> obs;
  std::vector<RejectedView> rejected;
  double centroid_sum2 = 0, sigma_sum2 = 0;
  for (const auto& frame : manifest["frames"]) {
    const fs::path raw = dir / frame["raw"].get<std::string>();
    const rv::raw::DecodedRaw d = rv::raw::decode_raw_file(raw);
    SunCentroid c = find_sun_centroid({d.mosaic.width, d.mosaic.height, d.mosaic.dn,
                                       d.mosaic.black_level_dn, d.mosaic.white_level_dn});
    reject_oversized_sun(c, s.intrinsics);
    const nlohmann::json truth = rv::image::read_json_file(dir / frame["truth"].get<std::string>());
    const auto& sun = truth["scene"]["sun"]["direction_enu"];
    const auto pixel = rv::sim::find_pixel_for_direction(
        rv::sim::rotated_mirror_view(small.up_view, rv::sim::rig_to_world(kAttitude)),
        {sun[0].get<double>(), sun[1].get<double>(), sun[2].get<double>()});
    const rv::sun::CivilTime t =
        rv::sun::parse_iso8601(*d.metadata.timestamp_camera_clock + "-04:00");
    MESSAGE(fmt::format(
        "{}: zenith {:.1f}°, {} regions, {} px, exposure {} s; centroid {} truth {}",
        raw.filename().string(), truth["scene"]["sun"]["zenith_deg"].get<double>(), c.regions,
        c.pixels, d.metadata.exposure_s,
        c.centroid ? fmt::format("({:.2f}, {:.2f})", c.centroid->u_px, c.centroid->v_px) : c.reason,
        pixel ? fmt::format("({:.2f}, {:.2f})", pixel->u_px - 0.5, pixel->v_px - 0.5) : "none"));
    if (!c.centroid) {
      rejected.push_back({raw.filename().string(), c.reason});
      continue;
    }
    if (pixel && truth["scene"]["sun"]["zenith_deg"].get<double>() < 88.0) {
      centroid_sum2 += std::pow(c.centroid->u_px - (pixel->u_px - 0.5), 2) +
                       std::pow(c.centroid->v_px - (pixel->v_px - 0.5), 2);
      sigma_sum2 += 2 * c.sigma_px * c.sigma_px;
    }
    obs.push_back({raw.filename().string(), *c.centroid, c.sigma_px, t});
  }
  // The library's day observation (what `rview calib orient` runs: decoding in a child
  // process, the size and time checks) finds the same suns at the same centroids.
  std::vector<fs::path> frames;
  for (const auto& frame : manifest["frames"])
    frames.push_back(dir / frame["raw"].get<std::string>());
  const MirrorCalibrationFile calibration{s.intrinsics, s.sigma, w, h, 0.0};
  const SunDayObservations day = observe_sun_day(frames, calibration, "stand-in", "-04:00", {});
  REQUIRE(day.observations.size() == obs.size());
  CHECK(day.rejected.size() == rejected.size());
  CHECK(day.detections.size() == frames.size());
  for (std::size_t i = 0; i < obs.size(); ++i) {
    CHECK(day.observations[i].name == obs[i].name);
    CHECK(day.observations[i].centroid.u_px == obs[i].centroid.u_px);
    CHECK(day.observations[i].centroid.v_px == obs[i].centroid.v_px);
  }
  const MirrorCalibrationFile wrong_size{s.intrinsics, s.sigma, w + 2, h, 0.0};
  CHECK_THROWS_WITH_AS(observe_sun_day(frames, wrong_size, "stand-in", "-04:00", {}),
                       doctest::Contains("frame and mirror calibration differ in size"), rv::Error);
  const SunTrackResult r = fit_sun_track(obs, s.intrinsics, s.sigma, kWarren, {}, rejected);
  const RigAngles want = expected_angles(s, kAttitude);
  MESSAGE(fmt::format(
      "rendered day: {} frames, {} used, {} rejected; centroid error RMS {:.3f} px (σ estimate "
      "{:.3f}); heading {:.4f} ± {:.4f} (truth {}), pitch {:.4f} ± {:.4f} (expected {:.4f}), roll "
      "{:.4f} ± {:.4f} (expected {:.4f}); RMS {:.3f} px, reduced chi-square {:.2f}",
      manifest["frames"].size(), r.used.size(), r.rejected.size(),
      std::sqrt(centroid_sum2 / static_cast<double>(obs.size())),
      std::sqrt(sigma_sum2 / static_cast<double>(obs.size())), r.heading_deg, r.heading_sigma_deg,
      kAttitude.heading_deg, r.pitch_deg, r.pitch_sigma_deg, want.pitch_deg, r.roll_deg,
      r.roll_sigma_deg, want.roll_deg, r.rms_px, r.reduced_chi_square));
  for (const RejectedView& v : r.rejected)
    MESSAGE(v.name << ": " << v.reason);
  // Before sunrise, after sunset and behind the mount arm: rejected with reasons, the rest used.
  // At zenith 70–78° the two-stream sky's hazy aureole clips around the disk even at 1/8000 s
  // (four frames): the centroid search rightly refuses those, naming the cause.
  CHECK(r.used.size() >= 14);
  for (const RejectedView& v : r.rejected) {
    CAPTURE(v.name);
    CHECK((v.reason.find("no saturated photosite") != std::string::npos ||
           v.reason.find("the sky around the sun saturates") != std::string::npos));
  }
  CHECK(r.rejected.size() + r.used.size() == manifest["frames"].size());
  // The centroid's σ model holds on rendered frames (1-6 px regions): it does not claim better
  // than the measured scatter, and the fit's reduced chi-square agrees (measured 0.61).
  CHECK(std::sqrt(centroid_sum2 / static_cast<double>(obs.size())) <
        1.2 * std::sqrt(sigma_sum2 / static_cast<double>(obs.size())));
  CHECK(r.reduced_chi_square < 1.5);
  // At a quarter of the resolution the heading's σ is 0.03° (measured), so 0.05° holds here
  // with a margin of 1.7σ; the statistical check is 4σ. The rendered truth of pitch and roll
  // includes the mirror's tilt in its mount (expected_angles) and the unified model's
  // approximation of it (≤ 0.005°, the traced test above).
  CHECK(std::abs(r.heading_deg - kAttitude.heading_deg) < 0.05);
  CHECK(std::abs(r.heading_deg - kAttitude.heading_deg) < 4 * r.heading_sigma_deg + 0.005);
  CHECK(std::abs(r.pitch_deg - want.pitch_deg) < 4 * r.pitch_sigma_deg + 0.005);
  CHECK(std::abs(r.roll_deg - want.roll_deg) < 4 * r.roll_sigma_deg + 0.005);
  fs::remove_all(dir);
}
