// The exact mirror model against the virtual rig's ray tracer (rv_sim_optics, written
// separately; used here only as the truth), its forward projection by Newton on the
// reflection law, and the difference to the best unified approximation for the sky at
// infinity (the number quoted in docs/reference/mirror-model.md).
#include <doctest/doctest.h>
#include <spdlog/fmt/fmt.h>

#include <cmath>

#include "rv/calib/mirror/exact_mirror_model.hpp"
#include "rv/calib/mirror/unified_fit.hpp"
#include "rv/core/error.hpp"
#include "rv/sim/mirror_inverse.hpp"
#include "rv/sim/mirror_view.hpp"

using namespace rv::calib::mirror;

namespace {

// rigs/sim.toml: p = 20 mm, rim 25 mm, camera 700 mm from the apex, Nikon D100 pixels.
constexpr double kP = 0.020, kRim = 0.025, kDistance = 0.700, kPitch = 7.8e-6;

rv::sim::MirrorView sim_view(std::size_t width, std::size_t height,
                             rv::sim::MirrorMisalignment misalignment = {}, double k1 = 0.0) {
  rv::sim::MirrorAssemblySpec spec;
  spec.camera.pixel_pitch_m = kPitch;
  spec.camera.width_px = width;
  spec.camera.height_px = height;
  spec.camera.k1 = k1;
  spec.camera.principal_point_offset_x_px = 3.25;
  spec.camera.principal_point_offset_y_px = -1.5;
  spec.focal_parameter_m = kP;
  spec.rim_radius_m = kRim;
  spec.camera_distance_m = kDistance;
  spec.camera.focal_length_m =
      rv::sim::focal_length_to_fit_rim_m(kRim, kP, kDistance, kPitch, width, height, 0.95);
  spec.misalignment = misalignment;
  return rv::sim::make_mirror_view(spec);
}

// The same assembly in this library's parameters; the simulator's pixel centres are at +0.5.
ExactMirrorModel exact_of(const rv::sim::MirrorView& view, const rv::sim::MirrorMisalignment& m) {
  ExactMirrorModel e;
  e.fu_px = e.fv_px = rv::sim::focal_length_px(view.camera);
  const rv::sim::Pixel c = rv::sim::principal_point(view.camera);
  e.cu_px = c.u_px - 0.5;
  e.cv_px = c.v_px - 0.5;
  e.k1 = view.camera.k1;
  e.k2 = view.camera.k2;
  e.focal_parameter_m = kP;
  e.camera_distance_m = kDistance;
  e.decentre_x_m = m.decentre_x_m;
  e.decentre_y_m = m.decentre_y_m;
  e.tilt_x_rad = m.tilt_x_rad;
  e.tilt_y_rad = m.tilt_y_rad;
  e.rim_radius_m = kRim;
  return e;
}

double angle(const Direction3& a, const rv::Vec3& b) {
  const double cx = a.y * b.z - a.z * b.y, cy = a.z * b.x - a.x * b.z, cz = a.x * b.y - a.y * b.x;
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), a.x * b.x + a.y * b.y + a.z * b.z);
}

const rv::sim::MirrorMisalignment kTilted{0.001, -0.0005, 2.0 * M_PI / 180.0, -1.0 * M_PI / 180.0};
const rv::sim::MirrorMisalignment kStronglyTilted{0.002, 0.0, 8.0 * M_PI / 180.0, 0.0};

}  // namespace

TEST_CASE("back-projection agrees with the exact ray tracer of the virtual rig") {
  for (const auto& m : {rv::sim::MirrorMisalignment{}, kTilted, kStronglyTilted}) {
    const rv::sim::MirrorView view = sim_view(300, 200, m, -0.02);
    const ExactMirrorModel model = exact_of(view, m);
    validate(model);
    const rv::sim::MirrorTracer tracer(view);
    double worst_rad = 0;
    int ok = 0, rim = 0, mismatched = 0;
    for (int i = 0; i < 60; ++i)
      for (int j = 0; j < 40; ++j) {
        const double u = (i + 0.37) * 5.0, v = (j + 0.61) * 5.0;  // sim convention
        const rv::sim::TraceResult truth = tracer.trace(u, v);
        const ExactRay ours = back_project(model, {u - 0.5, v - 0.5});
        if (truth.status == rv::sim::TraceStatus::sky_or_ground_ray) {
          if (ours.status != ExactStatus::ok) {
            ++mismatched;
            continue;
          }
          ++ok;
          worst_rad = std::fmax(
              worst_rad, angle(ours.direction,
                               view.camera.orientation.apply_inverse(truth.outgoing.direction)));
        } else if (truth.status == rv::sim::TraceStatus::outside_rim) {
          rim += ours.status == ExactStatus::outside_rim ? 1 : 0;
          mismatched += ours.status == ExactStatus::outside_rim ? 0 : 1;
        }
      }
    CAPTURE(m.tilt_x_rad);
    CHECK(ok > 1000);
    CHECK(rim > 100);
    CHECK(mismatched == 0);
    // Both evaluate the same physics in double precision with different algebra: a few ulps,
    // amplified near grazing incidence at the rim; 1e-10 rad is ~1e-5 of a pixel here.
    CHECK(worst_rad < 1e-10);
  }
}

TEST_CASE(
    "forward projection by Newton inverts back-projection and matches the simulator inverse") {
  for (const auto& m : {rv::sim::MirrorMisalignment{}, kTilted, kStronglyTilted}) {
    const rv::sim::MirrorView view = sim_view(300, 200, m, -0.02);
    const ExactMirrorModel model = exact_of(view, m);
    double worst_px = 0, worst_sim_px = 0, worst_point_px = 0;
    int max_iterations = 0, tested = 0;
    for (int i = 0; i < 15; ++i)
      for (int j = 0; j < 10; ++j) {
        const PixelUv pixel{(i + 0.3) * 20.0, (j + 0.7) * 20.0};
        const ExactRay ray = back_project(model, pixel);
        if (ray.status != ExactStatus::ok)
          continue;
        const ExactProjection p = project_direction(model, ray.direction);
        REQUIRE(p.status == ExactStatus::ok);
        worst_px =
            std::fmax(worst_px, std::hypot(p.pixel.u_px - pixel.u_px, p.pixel.v_px - pixel.v_px));
        max_iterations = std::max(max_iterations, p.iterations);
        // A finite point 2 m along the reflected ray images at the same pixel.
        const Direction3 point{ray.mirror_point_m.x + 2.0 * ray.direction.x,
                               ray.mirror_point_m.y + 2.0 * ray.direction.y,
                               ray.mirror_point_m.z + 2.0 * ray.direction.z};
        const ExactProjection q = project_point(model, point);
        REQUIRE(q.status == ExactStatus::ok);
        worst_point_px = std::fmax(
            worst_point_px, std::hypot(q.pixel.u_px - pixel.u_px, q.pixel.v_px - pixel.v_px));
        // The simulator's own inverse, for the same direction in the rig frame.
        const rv::Vec3 d_rig =
            view.camera.orientation.apply({ray.direction.x, ray.direction.y, ray.direction.z});
        const auto sim_pixel = rv::sim::find_pixel_for_direction(view, d_rig);
        if (sim_pixel) {
          worst_sim_px = std::fmax(worst_sim_px, std::hypot(sim_pixel->u_px - 0.5 - p.pixel.u_px,
                                                            sim_pixel->v_px - 0.5 - p.pixel.v_px));
          ++tested;
        }
      }
    CAPTURE(m.tilt_x_rad);
    CHECK(tested > 50);
    // The Newton solution is converged to 1e-12 rad in direction: ≪ 1e-6 px.
    CHECK(worst_px < 1e-6);
    CHECK(worst_point_px < 1e-6);
    // The simulator accepts its answer at 1e-9 rad: ≈ 1e-5 px at this scale.
    CHECK(worst_sim_px < 1e-4);
    CHECK(max_iterations <= 12);
  }
}

TEST_CASE("directions the mirror cannot show are reported and not made up") {
  const rv::sim::MirrorView view = sim_view(300, 200);
  const ExactMirrorModel model = exact_of(view, {});
  // Straight away from the camera, behind the mirror.
  CHECK(project_direction(model, {0.0, 0.0, 1.0}).status == ExactStatus::missed_mirror);
  // 40° beyond the horizon (towards +z, behind the mirror): seen only beyond the 25 mm rim.
  const double a = 40.0 * M_PI / 180.0;
  const ExactProjection behind = project_direction(model, {std::cos(a), 0.0, std::sin(a)});
  CHECK(behind.status == ExactStatus::outside_rim);
  CHECK(project_direction(model, {0.0, 0.0, 0.0}).status == ExactStatus::no_convergence);
  // A pixel far outside the mirror's image misses it.
  CHECK(back_project(model, {-5000.0, 100.0}).status == ExactStatus::missed_mirror);
  ExactMirrorModel inside = model;
  inside.camera_distance_m = -0.01;
  CHECK_THROWS_WITH_AS(validate(inside), doctest::Contains("camera_distance_m"), rv::Error);
  ExactMirrorModel bad = model;
  bad.focal_parameter_m = std::nan("");
  CHECK_THROWS_WITH_AS(validate(bad), doctest::Contains("focal_parameter_m"), rv::Error);
}

TEST_CASE("the unified model approximates the exact model for the sky at infinity") {
  // The rig of rigs/sim.toml at its full 3008 × 2000 resolution.
  const rv::sim::MirrorView view = sim_view(3008, 2000);
  const ExactMirrorModel model = exact_of(view, {});
  const UnifiedApproximation nominal = fit_unified_to_exact(model, 3008, 2000);
  MESSAGE(fmt::format(
      "sim.toml rig: unified approximation over {} sky samples: RMS {:.4g} px (max {:.4g}), "
      "RMS {:.4g} deg (max {:.4g}); xi {:.6f}, gamma {:.3f}",
      nominal.samples, nominal.rms_px, nominal.max_px, nominal.rms_angle_deg, nominal.max_angle_deg,
      nominal.intrinsics.xi, nominal.intrinsics.gamma1_px));
  CHECK(nominal.samples > 1000);
  // The unified model with distortion absorbs most of the perspective camera's departure from
  // a single viewpoint (for this rotationally symmetric assembly the difference is a function of
  // the radius only, which ξ, k1 and k2 absorb).
  // Measured 1.4e-6° RMS: the bound leaves an order of magnitude for platform differences and
  // is far below the 0.05° that issue 8 asks of the unwarped map.
  CHECK(nominal.rms_angle_deg < 1e-5);
  // Without distortion terms (plain ξ, γ) it is much worse: the distortion carries the fit.
  UnifiedFitOptions plain;
  plain.fit_distortion = false;
  const UnifiedApproximation no_distortion = fit_unified_to_exact(model, 3008, 2000, plain);
  MESSAGE(fmt::format("without distortion terms: RMS {:.4g} deg (max {:.4g}), xi {:.6f}",
                      no_distortion.rms_angle_deg, no_distortion.max_angle_deg,
                      no_distortion.intrinsics.xi));
  CHECK(no_distortion.rms_angle_deg > nominal.rms_angle_deg);

  // A camera 1000 km away (lens scaled to keep the image): nearly orthographic, where the
  // unified model with ξ = 1 is exact (Geyer & Daniilidis 2000), so the difference vanishes.
  ExactMirrorModel far = model;
  far.camera_distance_m = 1e6;
  far.fu_px = far.fv_px =
      model.fu_px * (1e6 + kRim * kRim / (2 * kP)) / (kDistance + kRim * kRim / (2 * kP));
  const UnifiedApproximation orthographic = fit_unified_to_exact(far, 3008, 2000);
  MESSAGE(fmt::format("orthographic limit: RMS {:.3g} deg, xi {:.9f}", orthographic.rms_angle_deg,
                      orthographic.intrinsics.xi));
  CHECK(orthographic.rms_angle_deg < 1e-6);
  CHECK(orthographic.intrinsics.xi == doctest::Approx(1.0).epsilon(1e-5));

  // A strongly tilted mirror (8°, 2 mm decentre) breaks the symmetry the unified model assumes.
  const rv::sim::MirrorView tilted_view = sim_view(3008, 2000, kStronglyTilted);
  const UnifiedApproximation tilted =
      fit_unified_to_exact(exact_of(tilted_view, kStronglyTilted), 3008, 2000);
  MESSAGE(fmt::format("mirror tilted 8 deg: RMS {:.4g} deg (max {:.4g})", tilted.rms_angle_deg,
                      tilted.max_angle_deg));
  // The unified model cannot follow it to the 0.05° that issue 8 asks for.
  CHECK(tilted.rms_angle_deg > 0.05);
  const rv::sim::MirrorView small_tilt_view = sim_view(3008, 2000, kTilted);
  const UnifiedApproximation small_tilt =
      fit_unified_to_exact(exact_of(small_tilt_view, kTilted), 3008, 2000);
  MESSAGE(
      fmt::format("mirror tilted 2 deg and 1 deg, decentred 1.1 mm: RMS {:.4g} deg (max {:.4g})",
                  small_tilt.rms_angle_deg, small_tilt.max_angle_deg));
  CHECK(small_tilt.rms_angle_deg < tilted.rms_angle_deg);
}
