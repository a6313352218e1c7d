#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "optics_test_views.hpp"
#include "rv/core/error.hpp"
#include "rv/sim/mirror_inverse.hpp"
#include "rv/sim/mirror_view.hpp"
#include "rv/sim/radial_distortion.hpp"

using rv::Vec3;
using namespace rv::sim;
using namespace rv::sim::test;

namespace {
constexpr double kP = kFocalParameterM;
constexpr double kD = kCameraDistanceM;
double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(norm(cross(a, b)), dot(a, b));
}
double rim_crossing_px(const MirrorTracer& tracer, Pixel from, double direction_u, double span_px) {
  return span_px * bisect_fraction([&](double s) {
           return tracer.trace(from.u_px + s * span_px * direction_u, from.v_px).status !=
                  TraceStatus::outside_rim;
         });
}
}  // namespace

TEST_CASE("the nominal assembly puts the camera on the axis, looking at the apex") {
  const MirrorView sky = sim_rig_view(0.04, true);
  CHECK(sky.camera.position_m == Vec3{0.0, 0.0, kD});
  CHECK(sky.camera.orientation.column(2) == Vec3{0.0, 0.0, -1.0});  // looks down
  CHECK(sky.camera.orientation.column(0) == Vec3{1.0, 0.0, 0.0});   // image right = east
  CHECK(sky.camera.orientation.column(1) == Vec3{0.0, -1.0, 0.0});  // image down = south
  const MirrorView ground = sim_rig_view(0.04, false);
  CHECK(ground.camera.position_m == Vec3{0.0, 0.0, -kD});
  CHECK(ground.camera.orientation.column(2) == Vec3{0.0, 0.0, 1.0});  // looks up
  CHECK(ground.camera.orientation.column(1) == Vec3{0.0, 1.0, 0.0});  // image down = north
  // The sky mirror shows the northern sky toward the top of the image.
  const auto north = find_pixel_for_direction(sky, {0.0, 0.7, 0.7});
  REQUIRE(north.has_value());
  CHECK(north->v_px < 200.0);
  CHECK(north->u_px == doctest::Approx(300.0).epsilon(1e-9));
}

TEST_CASE("a decentre moves the apex and rim images by delta f / distance") {
  const double delta_m = 0.001;
  MirrorAssemblySpec spec = sim_rig_spec(0.0);
  spec.misalignment.decentre_x_m = delta_m;
  const MirrorView view = make_mirror_view(spec);
  const MirrorTracer tracer(view);
  const double f_px = spec.camera.focal_length_m / kPixelPitchM;
  // The apex image: exact pinhole projection, δ f / D.
  const auto apex = project(view.camera, view.mirror.apex_position_m);
  REQUIRE(apex.has_value());
  CHECK(apex->u_px - 300.0 == doctest::Approx(delta_m * f_px / kD).epsilon(1e-12));
  CHECK(apex->v_px == doctest::Approx(200.0).epsilon(1e-14));
  const TraceResult at_apex = tracer.trace(apex->u_px, apex->v_px);
  CHECK(norm(at_apex.hit_point_m - view.mirror.apex_position_m) < 1e-15);
  // The rim circle lies in a plane parallel to the sensor at depth D + s_rim, so its image
  // is a circle centred at δ f / (D + s_rim).
  const double rim_depth_m = kD + paraboloid_sag_m(kP, kRimRadiusM);
  const double right = rim_crossing_px(tracer, *apex, 1.0, 300.0);
  const double left = rim_crossing_px(tracer, *apex, -1.0, 300.0);
  const double rim_centre_u = apex->u_px + 0.5 * (right - left);
  CHECK(rim_centre_u - 300.0 == doctest::Approx(delta_m * f_px / rim_depth_m).epsilon(1e-9));
  // The zenith is seen where the normal bisects the camera ray and the axis: to first order
  // in ε/p at ε = −δ p/(2D + p) from the apex (2 ε/p + (δ + ε)/D = 0), i.e.
  // δ (2D/(2D + p)) f / D off centre; the neglected terms are of order (ε/p)² ≈ 5e-7.
  const auto zenith = find_pixel_for_direction(view, {0.0, 0.0, 1.0});
  REQUIRE(zenith.has_value());
  const double first_order_px = delta_m * f_px / kD * (2.0 * kD / (2.0 * kD + kP));
  CHECK(zenith->u_px - 300.0 == doctest::Approx(first_order_px).epsilon(1e-5));
}

TEST_CASE("a tilt turns the apex reflection by twice the tilt") {
  const double tilt_rad = 0.01;
  MirrorAssemblySpec spec = sim_rig_spec(0.0);
  spec.misalignment.tilt_y_rad = tilt_rad;
  const MirrorView view = make_mirror_view(spec);
  // The tilt is about the apex, so the axial ray still meets the apex, where the normal is
  // the tilted axis: the reflection turns by 2τ (toward the west for a turn about y_M = south).
  const TraceResult t = trace_mirror_pixel(view, 300.0, 200.0);
  REQUIRE(t.status == TraceStatus::sky_or_ground_ray);
  CHECK(norm(t.hit_point_m) < 1e-15);
  CHECK(angle_between(t.outgoing.direction, {0.0, 0.0, 1.0}) ==
        doctest::Approx(2.0 * tilt_rad).epsilon(1e-12));
  CHECK(t.outgoing.direction.x < 0.0);
  CHECK(std::abs(t.outgoing.direction.y) < 1e-16);
  // The zenith image moves away from the centre accordingly (by about 2τ/(dθ/dρ)).
  const auto zenith = find_pixel_for_direction(view, {0.0, 0.0, 1.0});
  REQUIRE(zenith.has_value());
  CHECK(zenith->u_px > 300.5);
}

TEST_CASE("lens distortion bends the camera ray, not the mirror") {
  MirrorAssemblySpec spec = sim_rig_spec(0.04);
  const MirrorView straight = make_mirror_view(spec);
  spec.camera.k1 = -8.0;  // strong for normalised radii up to 0.04 (a 1 % barrel at the rim)
  spec.camera.k2 = 500.0;
  const MirrorView bent = make_mirror_view(spec);
  const double f_px = spec.camera.focal_length_m / kPixelPitchM;
  for (const Pixel p : {Pixel{420.0, 260.0}, Pixel{180.0, 300.0}, Pixel{333.0, 120.5}}) {
    const TraceResult t = trace_mirror_pixel(bent, p.u_px, p.v_px);
    REQUIRE(t.status == TraceStatus::sky_or_ground_ray);
    const NormalizedPoint n = undistort_normalized(
        spec.camera.k1, spec.camera.k2, {(p.u_px - 300.0) / f_px, (p.v_px - 200.0) / f_px});
    const TraceResult s = trace_mirror_pixel(straight, 300.0 + f_px * n.x, 200.0 + f_px * n.y);
    CHECK(angle_between(t.outgoing.direction, s.outgoing.direction) < 1e-12);
    // The hit point projects back to the pixel through the distorted camera.
    const auto back = project(bent.camera, t.hit_point_m);
    REQUIRE(back.has_value());
    CHECK(std::hypot(back->u_px - p.u_px, back->v_px - p.v_px) < 1e-9);
  }
}

TEST_CASE("a mount arm shows directly and in the mirror") {
  MirrorAssemblySpec spec = sim_rig_spec(0.04);
  // A horizontal arm leaving the camera body to the east at the camera's height.
  spec.mount_arm = CylinderOccluder{{0.04, 0.0, kD}, {0.5, 0.0, kD}, 0.01};
  const MirrorTracer reflected(make_mirror_view(spec));
  // Just outside the blind spot (≈ 4 px here): east sees the arm, west and north see sky.
  CHECK(reflected.trace(306.0, 200.0).status == TraceStatus::occluded_by_mount);
  CHECK(reflected.trace(294.0, 200.0).status == TraceStatus::sky_or_ground_ray);
  CHECK(reflected.trace(300.0, 194.0).status == TraceStatus::sky_or_ground_ray);
  CHECK(reflected.trace(300.0, 200.0).status == TraceStatus::occluded_by_camera);

  // A thin vertical strut between the camera and the mirror, 10 mm east of the axis.
  spec.mount_arm = CylinderOccluder{{0.01, 0.0, 0.1}, {0.01, 0.0, 0.6}, 0.002};
  const MirrorTracer direct(make_mirror_view(spec));
  const double f_px = spec.camera.focal_length_m / kPixelPitchM;
  const double strut_u = 300.0 + f_px * 0.01 / (kD - 0.35);  // its middle, 0.35 m up
  const TraceResult t = direct.trace(strut_u, 200.0);
  CHECK(t.status == TraceStatus::occluded_by_mount);
  CHECK(t.hit_point_m == Vec3{});
  CHECK(direct.trace(300.0 - (strut_u - 300.0), 200.0).status == TraceStatus::sky_or_ground_ray);
}

TEST_CASE("the one-call trace equals the prepared tracer") {
  const MirrorView view = sim_rig_view(0.04);
  const MirrorTracer tracer(view);
  for (const Pixel p : {Pixel{310.2, 190.7}, Pixel{300.0, 200.0}, Pixel{5.0, 5.0}}) {
    const TraceResult a = tracer.trace(p.u_px, p.v_px);
    const TraceResult b = trace_mirror_pixel(view, p.u_px, p.v_px);
    CHECK(a.status == b.status);
    CHECK(a.outgoing.direction == b.outgoing.direction);
    CHECK(a.hit_point_m == b.hit_point_m);
  }
  CHECK(std::string(to_string(TraceStatus::occluded_by_camera)) == "occluded_by_camera");
}

TEST_CASE("inconsistent or non-finite geometry is an error naming the field") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  MirrorAssemblySpec spec = sim_rig_spec(0.04);
  spec.focal_parameter_m = -0.02;
  CHECK_THROWS_WITH_AS(make_mirror_view(spec), doctest::Contains("mirror.focal_parameter_m"),
                       rv::Error);
  spec = sim_rig_spec(0.04);
  spec.rim_radius_m = 0.0;
  CHECK_THROWS_WITH_AS(make_mirror_view(spec), doctest::Contains("mirror.rim_radius_m"), rv::Error);
  spec = sim_rig_spec(0.04);
  spec.camera_distance_m = 0.0;
  CHECK_THROWS_WITH_AS(make_mirror_view(spec), doctest::Contains("camera_distance_m"), rv::Error);
  spec = sim_rig_spec(0.04);
  spec.camera.focal_length_m = nan;
  CHECK_THROWS_WITH_AS(make_mirror_view(spec), doctest::Contains("camera.focal_length_m"),
                       rv::Error);
  spec = sim_rig_spec(0.04);
  spec.misalignment.tilt_x_rad = nan;
  CHECK_THROWS_WITH_AS(make_mirror_view(spec), doctest::Contains("misalignment"), rv::Error);
  spec = sim_rig_spec(nan);
  CHECK_THROWS_WITH_AS(make_mirror_view(spec), doctest::Contains("occluder_radius_m"), rv::Error);
  spec = sim_rig_spec(0.04);
  spec.occluder_back_m = 0.0;
  CHECK_THROWS_WITH_AS(make_mirror_view(spec), doctest::Contains("occluder_back_m"), rv::Error);

  // The camera inside the mirror: below the apex of the sky mirror (on its concave side),
  // or exactly at the apex.
  MirrorView view = sim_rig_view(0.04);
  view.camera.position_m = {0.0, 0.0, -0.01};
  CHECK_THROWS_WITH_AS(validate(view), doctest::Contains("camera inside the mirror"), rv::Error);
  CHECK_THROWS_WITH_AS(trace_mirror_pixel(view, 300, 200), doctest::Contains("camera.position_m"),
                       rv::Error);
  view.camera.position_m = {0.0, 0.0, 0.0};
  CHECK_THROWS_AS(MirrorTracer{view}, rv::Error);
  // Beside the mirror and above its rim plane is fine (outside the paraboloid).
  view.camera.position_m = {0.2, 0.0, -0.001};
  CHECK_NOTHROW(validate(view));

  view = sim_rig_view(0.04);
  view.mirror.reflectance = rv::spectral::Spectrum("r", {400.0, 500.0}, {0.9, 1.2});
  CHECK_THROWS_WITH_AS(validate(view), doctest::Contains("mirror.reflectance"), rv::Error);
  view = sim_rig_view(0.04);
  view.mirror.apex_position_m.z = nan;
  CHECK_THROWS_WITH_AS(trace_mirror_pixel(view, 300, 200),
                       doctest::Contains("mirror.apex_position_m"), rv::Error);
  view = sim_rig_view(0.04);
  CHECK_THROWS_AS(trace_mirror_pixel(view, nan, 200), rv::Error);
  CHECK_THROWS_AS(find_pixel_for_direction(view, {0.0, 0.0, 0.0}), rv::Error);
}

TEST_CASE("directions nobody sees have no pixel") {
  const MirrorView view = sim_rig_view(0.04);
  CHECK_FALSE(find_pixel_for_direction(view, {0.0, 0.0, 1.0}).has_value());   // blind spot
  CHECK_FALSE(find_pixel_for_direction(view, {0.0, 0.0, -1.0}).has_value());  // behind the mirror
  CHECK_FALSE(find_pixel_for_direction(view, {0.0, 0.3, -1.0}).has_value());  // past the rim angle
}
