// Geometry of the exact mirror trace against an independent closed form (issue 3, "Checks":
// a point source appears where closed-form reflection on the paraboloid says, within
// 0.05 px). Nothing here calls the library to predict a pixel; the library is only the
// thing under test.
//
// Closed form, aligned assembly, no distortion. In the mirror frame (z into the mirror,
// surface z = r²/(2p), camera centre C = (0, 0, −D)) take the surface point
// P = (r, 0, s), s = r²/(2p). The gradient of x² + y² − 2pz gives the normal
// n ∝ (r/p, 0, −1), at angle α = atan(r/p) from −z. The camera ray arrives along
// (P − C)/|P − C|, at angle φ = atan(r/(D + s)) from +z; reversed, it points back to the
// camera at angle −φ from −z (toward the axis). Reflection about n mirrors that direction
// about the normal, so the outgoing ray leaves at
//     θ(r) = 2 α + φ = 2 atan(r/p) + atan(r/(D + s))
// from −z (outward, in the meridian plane through P). As D → ∞ this is Nayar's
// 2 atan(r/p) (CVPR 1997, §3). P is imaged at radius (f/pitch) · r/(D + s) from the
// principal point, along the azimuth of P, which is the azimuth of the outgoing ray.
// The test also reflects the vector form (d − 2(d·n)n) to check that θ(r) is right.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "optics_test_views.hpp"
#include "rv/sim/mirror_inverse.hpp"
#include "rv/sim/mirror_view.hpp"

using rv::Vec3;
using namespace rv::sim;
using namespace rv::sim::test;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kP = kFocalParameterM;
constexpr double kD = kCameraDistanceM;

double sag(double r) {
  return r * r / (2.0 * kP);
}
double closed_form_theta(double r) {
  return 2.0 * std::atan(r / kP) + std::atan(r / (kD + sag(r)));
}

// The same angle by reflecting vectors (no library code).
double vector_theta(double r) {
  const Vec3 d = normalized(Vec3{r, 0.0, sag(r) + kD});
  const Vec3 n = normalized(Vec3{-r / kP, 0.0, 1.0});  // either sign of the normal reflects alike
  const Vec3 w = d - 2.0 * dot(d, n) * n;
  return std::atan2(w.x, -w.z);
}

// r with θ(r) = theta, by bisection on [0, r_max] (θ increases with r).
double radius_for_theta(double theta, double r_max) {
  double lo = 0.0;
  double hi = r_max;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (closed_form_theta(mid) < theta ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Closed-form pixel of a distant direction (rig frame) for the nominal view of
// optics_test_views.hpp. Sky mirror: mirror/camera frame x = east, y = south, z = down, so
// θ is the zenith angle; ground mirror: x = east, y = north, z = up, θ the nadir angle.
Pixel closed_form_pixel(const MirrorView& view, const Vec3& d, bool facing_up) {
  const Vec3 m = facing_up ? Vec3{d.x, -d.y, -d.z} : d;  // direction in the mirror frame
  const double theta = std::acos(-m.z);
  const double azimuth = std::atan2(m.y, m.x);
  const double r = radius_for_theta(theta, kRimRadiusM);
  const double f_px = view.camera.focal_length_m / view.camera.pixel_pitch_m;
  const double rho = f_px * r / (kD + sag(r));
  return {0.5 * static_cast<double>(view.camera.width_px) + rho * std::cos(azimuth),
          0.5 * static_cast<double>(view.camera.height_px) + rho * std::sin(azimuth)};
}

Vec3 direction_from(double zenith_deg, double azimuth_from_north_deg) {
  const double z = zenith_deg * kPi / 180.0;
  const double a = azimuth_from_north_deg * kPi / 180.0;
  return {std::sin(z) * std::sin(a), std::sin(z) * std::cos(a), std::cos(z)};
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(norm(cross(a, b)), dot(a, b));
}
}  // namespace

TEST_CASE("the closed form agrees with vector reflection") {
  for (const double r : {1e-6, 0.001, 0.01, 0.02, 0.025}) {
    CHECK(closed_form_theta(r) == doctest::Approx(vector_theta(r)).epsilon(1e-13));
  }
  // rigs/sim.toml: the horizon reflects just inside r = p, the rim sees past 102.7°.
  CHECK(radius_for_theta(kPi / 2, kRimRadiusM) < kP);
  // 2 atan(25/20) = 102.680° for a distant camera, plus atan(25/715.625) = 2.001° of
  // perspective at 700 mm.
  CHECK(closed_form_theta(kRimRadiusM) * 180.0 / kPi == doctest::Approx(104.681).epsilon(1e-5));
}

TEST_CASE("a distant point source appears at the closed-form pixel within 0.05 px") {
  for (const bool facing_up : {true, false}) {
    CAPTURE(facing_up);
    const MirrorView view = sim_rig_view(0.0, facing_up);
    // Zenith (sky) or nadir (ground) angles from near the axis to past the horizon.
    for (const double polar_deg : {0.5, 5.0, 30.0, 60.0, 89.0, 95.0, 103.0}) {
      for (const double azimuth_deg : {0.0, 37.0, 145.0, 260.0}) {
        CAPTURE(polar_deg);
        CAPTURE(azimuth_deg);
        Vec3 d = direction_from(polar_deg, azimuth_deg);
        if (!facing_up)
          d.z = -d.z;  // measured from the nadir
        const Pixel expected = closed_form_pixel(view, d, facing_up);
        const std::optional<Pixel> found = find_pixel_for_direction(view, d);
        REQUIRE(found.has_value());
        CHECK(std::hypot(found->u_px - expected.u_px, found->v_px - expected.v_px) < 0.05);
        // Forward: the found pixel traces back to d within 1e-9 rad, and so does the
        // closed-form pixel (its own error is below 1e-9 px).
        const TraceResult at_found = trace_mirror_pixel(view, found->u_px, found->v_px);
        CHECK(at_found.status == TraceStatus::sky_or_ground_ray);
        CHECK(angle_between(at_found.outgoing.direction, d) < 1e-9);
        const TraceResult at_expected = trace_mirror_pixel(view, expected.u_px, expected.v_px);
        CHECK(angle_between(at_expected.outgoing.direction, d) < 1e-7);
      }
    }
  }
}

TEST_CASE("the hit point, normal and incidence angle follow the closed form") {
  const MirrorView view = sim_rig_view(0.0);
  const double f_px = view.camera.focal_length_m / view.camera.pixel_pitch_m;
  for (const double r : {0.0005, 0.01, 0.02, 0.0249}) {
    // The pixel that sees P = (r, 0, s): right of centre by f r/(D + s) (x_M = east).
    const double u = 300.0 + f_px * r / (kD + sag(r));
    const TraceResult t = trace_mirror_pixel(view, u, 200.0);
    REQUIRE(t.status == TraceStatus::sky_or_ground_ray);
    CHECK(t.hit_radius_m == doctest::Approx(r).epsilon(1e-12));
    // Sky mirror: apex at the origin, the surface drops below it: z = −s.
    CHECK(t.hit_point_m.x == doctest::Approx(r).epsilon(1e-12));
    CHECK(t.hit_point_m.z == doctest::Approx(-sag(r)).epsilon(1e-11));
    // Outward normal leans east and points up, at α = atan(r/p) from the zenith.
    CHECK(std::atan2(t.normal.x, t.normal.z) == doctest::Approx(std::atan(r / kP)).epsilon(1e-12));
    // Incidence = α + φ (the camera ray is φ off the axis on the other side of the normal).
    CHECK(t.incidence_rad() ==
          doctest::Approx(std::atan(r / kP) + std::atan(r / (kD + sag(r)))).epsilon(1e-11));
    CHECK(std::acos(t.outgoing.direction.z) ==
          doctest::Approx(closed_form_theta(r)).epsilon(1e-11));
  }
}

TEST_CASE("the axial ray returns along the axis from the apex") {
  // Exactly parallel to the axis: the quadratic's a = 0.
  const MirrorView view = sim_rig_view(0.0);
  const TraceResult t = trace_mirror_pixel(view, 300.0, 200.0);
  REQUIRE(t.status == TraceStatus::sky_or_ground_ray);
  CHECK(t.hit_point_m == Vec3{0.0, 0.0, 0.0});
  CHECK(norm(t.normal - Vec3{0.0, 0.0, 1.0}) < 1e-15);
  CHECK(norm(t.outgoing.direction - Vec3{0.0, 0.0, 1.0}) < 1e-15);
  CHECK(t.cos_incidence == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(t.incidence_rad() < 1e-7);  // acos near 1: 1e-15 in the cosine is 4e-8 rad
  // Ground mirror: the nadir.
  const TraceResult g = trace_mirror_pixel(sim_rig_view(0.0, false), 300.0, 200.0);
  CHECK(norm(g.outgoing.direction - Vec3{0.0, 0.0, -1.0}) < 1e-15);
}

TEST_CASE("the blind spot is the camera body's size seen in the mirror") {
  // Occluder: radius R_o in the camera plane (front 0). The outgoing ray from P = (r, 0, s)
  // at θ(r) from −z crosses the camera plane z = −D at x = r + (D + s) tan θ(r); the body
  // blocks it when x ≤ R_o. Solve x(r) = R_o by bisection, image at f r/(D + s).
  // Full D100-sized sensor (3008 × 2000): the rim fills 950 px.
  const double occluder_m = 0.04;
  const MirrorView view = make_mirror_view(sim_rig_spec(occluder_m, true, 3008, 2000));
  const Pixel centre = principal_point(view.camera);
  const double f_px = view.camera.focal_length_m / view.camera.pixel_pitch_m;
  double lo = 0.0;
  double hi = kP;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double crossing = mid + (kD + sag(mid)) * std::tan(closed_form_theta(mid));
    (crossing < occluder_m ? lo : hi) = mid;
  }
  const double r_blind = 0.5 * (lo + hi);
  const double rho_blind_px = f_px * r_blind / (kD + sag(r_blind));
  CHECK(rho_blind_px > 10.0);  // about 21 px here: resolved, not a single pixel
  const MirrorTracer tracer(view);
  for (const double azimuth : {0.0, 1.0, 2.5, 4.0}) {
    CAPTURE(azimuth);
    const double cu = std::cos(azimuth);
    const double cv = std::sin(azimuth);
    const double span_px = 3.0 * rho_blind_px;
    const double fraction = bisect_fraction([&](double s) {
      return tracer.trace(centre.u_px + s * span_px * cu, centre.v_px + s * span_px * cv).status ==
             TraceStatus::occluded_by_camera;
    });
    CHECK(fraction * span_px == doctest::Approx(rho_blind_px).epsilon(1e-9));
    // Pixels well inside see the camera, pixels just outside see the sky.
    CHECK(tracer.trace(centre.u_px + 0.5 * rho_blind_px * cu, centre.v_px + 0.5 * rho_blind_px * cv)
              .status == TraceStatus::occluded_by_camera);
    CHECK(
        tracer
            .trace(centre.u_px + (rho_blind_px + 1.0) * cu, centre.v_px + (rho_blind_px + 1.0) * cv)
            .status == TraceStatus::sky_or_ground_ray);
  }
}

TEST_CASE("outside the rim image circle the pixels see past the mirror") {
  const MirrorView view = sim_rig_view(0.04);
  const double f_px = view.camera.focal_length_m / view.camera.pixel_pitch_m;
  const double rho_rim_px = f_px * kRimRadiusM / (kD + sag(kRimRadiusM));
  CHECK(rho_rim_px == doctest::Approx(0.95 * 200.0).epsilon(1e-12));
  const MirrorTracer tracer(view);
  for (const double azimuth : {0.3, 2.0, 4.4}) {
    const double cu = std::cos(azimuth);
    const double cv = std::sin(azimuth);
    const double span_px = 1.5 * rho_rim_px;
    const double fraction = bisect_fraction([&](double s) {
      return tracer.trace(300.0 + s * span_px * cu, 200.0 + s * span_px * cv).status !=
             TraceStatus::outside_rim;
    });
    CHECK(fraction * span_px == doctest::Approx(rho_rim_px).epsilon(1e-9));
    const TraceResult beyond =
        tracer.trace(300.0 + (rho_rim_px + 0.5) * cu, 200.0 + (rho_rim_px + 0.5) * cv);
    CHECK(beyond.status == TraceStatus::outside_rim);
    CHECK(beyond.outgoing.direction == beyond.camera_ray.direction);  // not reflected
    CHECK(beyond.hit_radius_m > kRimRadiusM);
  }
  // Every corner of the sensor is outside the rim; far off the sensor the camera ray passes
  // beside the whole paraboloid (tan θ > √(p/2D) = 0.169).
  CHECK(tracer.trace(0.5, 0.5).status == TraceStatus::outside_rim);
  CHECK(tracer.trace(599.5, 399.5).status == TraceStatus::outside_rim);
  CHECK(tracer.trace(300.0 + 0.2 * f_px, 200.0).status == TraceStatus::missed_mirror);
}

TEST_CASE("grazing rays at a rim beyond the tangent circle stay finite and continuous") {
  // A wide rim (0.2 m > √(2pD) = 0.167 m) lets the camera see up to the tangent circle,
  // where the incidence reaches 90° and the reflection leaves the ray undeviated.
  MirrorAssemblySpec spec = sim_rig_spec(0.0);
  spec.rim_radius_m = 0.2;
  const double tan_tangent = std::sqrt(kP / (2.0 * kD));
  spec.camera.focal_length_m = 0.9 * 200.0 * kPixelPitchM / tan_tangent;
  const MirrorView view = make_mirror_view(spec);
  const double f_px = spec.camera.focal_length_m / kPixelPitchM;
  const double rho_tangent_px = f_px * tan_tangent;
  const MirrorTracer tracer(view);
  const double fraction = bisect_fraction([&](double s) {
    return tracer.trace(300.0 + s * 1.5 * rho_tangent_px, 200.0).status ==
           TraceStatus::sky_or_ground_ray;
  });
  CHECK(fraction * 1.5 * rho_tangent_px == doctest::Approx(rho_tangent_px).epsilon(1e-9));
  for (const double x : {1e-2, 1e-4, 1e-6, 1e-8}) {
    CAPTURE(x);
    const TraceResult t = tracer.trace(300.0 + (1.0 - x) * rho_tangent_px, 200.0);
    REQUIRE(t.status == TraceStatus::sky_or_ground_ray);
    // The deviation of a reflection is π − 2i: it goes to 0 as i → 90°.
    const double deviation = angle_between(t.outgoing.direction, t.camera_ray.direction);
    CHECK(deviation == doctest::Approx(kPi - 2.0 * t.incidence_rad()).epsilon(1e-6));
    CHECK(t.incidence_rad() > 0.5 * kPi - 0.1);
    CHECK(t.hit_radius_m < std::sqrt(2.0 * kP * kD) * 1.01);
  }
  CHECK(tracer.trace(300.0 + (1.0 + 1e-9) * rho_tangent_px, 200.0).status ==
        TraceStatus::missed_mirror);
}
