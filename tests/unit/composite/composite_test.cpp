// The compositor (issue 11) end to end on a synthetic bundle with an at-range frame, and its
// parts on cases with known answers: the shadow of a disk (view factor), the projected size of
// a box (pinhole), the atmosphere applied to the vehicle, the vegetation mask, the noise.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include "../../support/scratch_dir.hpp"
#include "../render/test_bundle.hpp"
#include "rv/composite/at_range_view.hpp"
#include "rv/composite/composite_job.hpp"
#include "rv/composite/compositor.hpp"
#include "rv/composite/eye_sampling.hpp"
#include "rv/composite/placement.hpp"
#include "rv/composite/sensor_noise.hpp"
#include "rv/composite/terrain_shadow.hpp"
#include "rv/core/error.hpp"
#include "rv/geometry/ray_scene.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/image/preview_io.hpp"
#include "rv/render/scene_file.hpp"
#include "rv/render/scene_loader.hpp"

namespace {
using namespace rv;
namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

// A horizontal disk of radius a at height h (a fan of n triangles), centred over the origin.
geometry::Mesh disk(double a, double h, std::uint32_t n) {
  geometry::Mesh m;
  m.positions_m.push_back({0.0f, 0.0f, float(h)});
  for (std::uint32_t i = 0; i < n; ++i) {
    const double phi = 2 * std::numbers::pi * i / n;
    m.positions_m.push_back({float(a * std::cos(phi)), float(a * std::sin(phi)), float(h)});
  }
  for (std::uint32_t i = 0; i < n; ++i)
    m.triangles.push_back({0, 1 + i, 1 + (i + 1) % n});
  m.triangle_material.assign(n, 0);
  m.materials = {"plate"};
  return m;
}

// A box as an OBJ file: x (forward) ±length/2, y ±width/2, z 0 … height, material "hull".
void write_box_obj(const fs::path& file, double length, double width, double height) {
  std::ofstream out(file);
  out << "usemtl hull\n";
  for (int i = 0; i < 8; ++i)
    out << "v " << (i & 1 ? 0.5 : -0.5) * length << ' ' << (i & 2 ? 0.5 : -0.5) * width << ' '
        << (i & 4 ? height : 0.0) << '\n';
  const int faces[6][4] = {{1, 3, 4, 2}, {5, 6, 8, 7}, {1, 2, 6, 5},
                           {3, 7, 8, 4}, {1, 5, 7, 3}, {2, 4, 8, 6}};
  for (const auto& f : faces)
    out << "f " << f[0] << ' ' << f[1] << ' ' << f[2] << ' ' << f[3] << '\n';
}

// The scene of the end-to-end cases: the box at `range_m` straight ahead on the terrain.
fs::path write_scene(const fs::path& dir, double range_m, const std::string& extra = "") {
  write_box_obj(dir / "box.obj", 2.0, 4.0, 2.4);
  std::ofstream out(dir / "scene.toml");
  out << "bundle = \"bundle\"\n[vehicle]\nmesh = \"box.obj\"\nheading_deg = 0\n[vehicle.coatings]\n"
         "hull = \"reference_grey\"\n[composite]\ncamera_azimuth_deg = 0\ncamera_depression_deg = "
         "0.2\n"
         "camera_height_m = 1.5\npixel = [100, 80]\nrange_m = "
      << range_m << "\nnoise = false\n"
      << extra << "[render]\nspp = 64\nseed = 3\n";
  return dir / "scene.toml";
}

struct Run {
  std::unique_ptr<render::LoadedScene> loaded;
  render::RenderResult result;
  nlohmann::json composite;
};

Run run_job(const composite::CompositeJob& job, const fs::path& out) {
  Run r;
  r.loaded = render::LoadedScene::load(job.render_description(), false);
  render::RenderSettings settings = job.render_description().settings;
  settings.threads = 2;
  r.result = render::render(r.loaded->scene(), r.loaded->camera(), settings);
  r.composite = job.finish(*r.loaded, r.result, out, 2);
  return r;
}

}  // namespace

TEST_CASE("terrain shadow under a horizontal disk is the view factor's, with the sun blocked") {
  // Uniform sky L over the upper hemisphere: E_sky = πL, and a disk of radius a at height h
  // over the point blocks the fraction F = a² / (a² + h²) of it (the parallel-disk view
  // factor; Howell, "A Catalog of Radiation Heat Transfer Configuration Factors", B-13). The
  // sun at 40° from the zenith hits the disk (h tan 40° < a), so only the open sky is left:
  //   r = πL (1 − F) / (πL + L_sun Ω cos 40°).
  const double a = 3, h = 1, sky = 0.05, sun_radiance = 2000;
  const geometry::Mesh plate = disk(a, h, 512);
  const geometry::RayScene rays(plate);
  const render::EnvironmentLight light = render::EnvironmentLight::uniform(64, {sky});
  const render::SunDisk sun{
      {std::sin(40 * kDeg), 0, std::cos(40 * kDeg)}, 0.2666 * kDeg, {sun_radiance}};
  const composite::TerrainShadow shadow(rays, light, sun, 65536, 64);
  const double f = a * a / (a * a + h * h);
  // The 512-gon's area is 1 − (2π/512)²/6 = 0.99997 of the disk's: F is off by < 3e-5.
  const double e_sun = sun_radiance * sun.solid_angle_sr() * std::cos(40 * kDeg);
  const double expected = std::numbers::pi * sky * (1 - f) / (std::numbers::pi * sky + e_sun);
  std::vector<double> r(1);
  double sun_visible = -1;
  shadow.ratio({0, 0, 0}, r, sun_visible);
  CHECK(sun_visible == 0.0);
  // 256 × 256 jittered strata of the uniform map: the blocked fraction is a smooth function
  // of direction except at the disk's rim, so the error is far below the iid spread √(F(1−F)/K)
  // = 1.2e-3 of E_sky; 1e-3 of E_sky, i.e. 6e-4 in r, is the tolerance.
  CHECK(std::abs(r[0] - expected) < 6e-4);
  CHECK(std::abs(shadow.unshadowed_irradiance()[0] - (std::numbers::pi * sky + e_sun)) <
        1e-6 * (std::numbers::pi * sky + e_sun));
  // Far away, nothing is blocked; in the open with the sun visible r = 1.
  shadow.ratio({200, 0, 0}, r, sun_visible);
  CHECK(sun_visible == 1.0);
  CHECK(r[0] > 0.9999);
}

TEST_CASE("the vehicle's projected size is the pinhole prediction within half a pixel") {
  const test::TempDir dir("composite-size");
  test::write_test_bundle(
      dir / "bundle", {.at_range = true, .at_range_depression_deg = 0.2, .at_range_noise = false});
  const double range = 600;
  const auto job =
      composite::CompositeJob::prepare(render::read_scene_file(write_scene(dir, range)));
  const Run run = run_job(job, dir / "out");
  // The box's near face (4 m wide, facing the camera) at depth Z along the optical axis: its
  // width on the eye grid is f · 4 / Z. The row through the face's middle (1.2 m up) crosses
  // the face only, and the coverage summed along it is the width (area coverage per pixel).
  const render::PinholeCamera& camera = run.loaded->camera();
  const auto& k = *job.render_description().camera.intrinsics;
  const Vec3 origin = job.render_description().vehicle.position_m;
  const Vec3 face_centre = origin + Vec3{0, -1.0, 1.2};
  const double depth = dot(face_centre, camera.forward());
  const double predicted_px = k.fx_px * 4.0 / depth;
  const auto centre = camera.project(face_centre);
  REQUIRE(centre);
  const std::size_t row = static_cast<std::size_t>(centre->y);
  const auto& coverage = run.result.image.extra_plane("coverage");
  double width_px = 0;
  for (std::size_t x = 0; x < run.result.image.width(); ++x)
    width_px += double(coverage[row * run.result.image.width() + x]);
  CHECK(std::abs(width_px - predicted_px) < 0.5);
  // On the final grid (half the eye's rate, after the blur): the same within half a pixel.
  const image::RadianceImage final_image =
      image::read_exr(dir / "out" / "composite" / "composite.exr");
  const auto& final_cov = final_image.extra_plane("coverage");
  const auto& window = run.composite["placement"]["render_window_eye_px"];
  const std::size_t final_row = (window[1].get<std::size_t>() + row) / 2;
  double final_width = 0;
  for (std::size_t x = 0; x < final_image.width(); ++x)
    final_width += double(final_cov[final_row * final_image.width() + x]);
  CHECK(std::abs(final_width - predicted_px / 2) < 0.5);
  // The reported angular width follows: 4 m at 600 m is 0.382°, to a pixel of 120 px/deg.
  CHECK(run.composite["metrics"]["angular_size_deg"]["width"].get<double>() ==
        doctest::Approx(4.0 / (range - 1) / kDeg).epsilon(0.03));
}

TEST_CASE("a ground point in the vehicle's umbra takes the physical shadow ratio") {
  const test::TempDir dir("composite-shadow");
  // A camera on a 5 m mast looking down 2.86° at the box 100 m away, so that the terrain
  // around it is resolved (2.3 eye pixels per metre of range); the sun in the south-east,
  // 40° from the zenith: the box's shadow falls north-west of it.
  test::write_test_bundle(dir / "bundle", {.sun_zenith_deg = 40,
                                           .sun_azimuth_deg = 135,
                                           .at_range = true,
                                           .at_range_fx_photosites = 8000,
                                           .at_range_depression_deg = 2.86,
                                           .at_range_height_m = 5,
                                           .at_range_noise = false});
  write_box_obj(dir / "box.obj", 2.0, 4.0, 2.4);
  std::ofstream(dir / "scene.toml")
      << "bundle = \"bundle\"\n[vehicle]\nmesh = \"box.obj\"\n[vehicle.coatings]\n"
         "hull = \"reference_grey\"\n[composite]\ncamera_azimuth_deg = 0\n"
         "camera_depression_deg = 2.86\ncamera_height_m = 5\npixel = [100, 60]\n"
         "range_m = 100\nnoise = false\neye_px_per_deg = 80\n"
         "[composite.shadow]\nsky_samples = 4096\n[render]\nspp = 16\n";
  const auto job = composite::CompositeJob::prepare(render::read_scene_file(dir / "scene.toml"));
  const Run run = run_job(job, dir / "out");
  const image::RadianceImage eye = image::read_exr(dir / "out" / "composite" / "composite-eye.exr");
  const auto& k = *job.render_description().camera.intrinsics;
  const auto& window = run.composite["placement"]["render_window_eye_px"];
  const render::PinholeCamera eye_camera(
      {0, 0, 0}, run.loaded->camera().forward(), {0, 0, 1},
      {k.fx_px, k.fy_px, k.cx_px + window[0].get<double>(), k.cy_px + window[1].get<double>()},
      eye.width(), eye.height());
  const render::BandGroup& group = run.loaded->scene().groups.at(0);
  // Find an uncovered terrain pixel whose ground point sees none of the sun (a coarse
  // estimate finds it), then compute its ratio independently with 16× the sky samples.
  const composite::TerrainShadow coarse(*run.loaded->scene().rays, *group.environment, group.sun,
                                        16, 64);
  const composite::TerrainShadow fine(*run.loaded->scene().rays, *group.environment, group.sun,
                                      65536, 256);
  std::vector<double> r(3);
  std::size_t found = 0;
  for (std::size_t p = 0; p < eye.pixel_count() && found < 3; p += 7) {
    if (eye.extra_plane("coverage")[p] != 0.0f)
      continue;
    const Vec3 d =
        eye_camera.ray_direction(double(p % eye.width()) + 0.5, double(p / eye.width()) + 0.5);
    if (!(d.z < 0))
      continue;
    const Vec3 at = d * (-5.0 / d.z);
    double sun_visible = 1;
    coarse.ratio(at, r, sun_visible);
    if (sun_visible != 0.0)
      continue;
    fine.ratio(at, r, sun_visible);
    REQUIRE(sun_visible == 0.0);
    // The composite's terrain there is r × the photograph's 0.03 (no atmosphere), to the 4096
    // samples' error: stratified, within 1 % of r (the blocked sky is a few tens of % of E).
    CHECK(double(eye.plane("R")[p]) / 0.03 == doctest::Approx(r[0]).epsilon(0.01));
    CHECK(double(eye.extra_plane("shadow_ratio.B")[p]) == doctest::Approx(r[2]).epsilon(0.01));
    // In the umbra only the open sky lights it: below the sky's share of E (the box hides
    // some sky too), above nothing.
    const double sky_share = std::numbers::pi * 0.05 / fine.unshadowed_irradiance()[0];
    CHECK(r[0] < sky_share * 0.99);
    CHECK(r[0] > 0.3 * sky_share);
    ++found;
  }
  CHECK(found == 3);
  CHECK(run.composite["shadow"]["physical"]["umbra_points"].get<std::size_t>() > 0);
}

TEST_CASE("the vehicle is seen through the atmosphere: tau V + L_path (Koschmieder)") {
  const test::TempDir dir("composite-air");
  test::write_test_bundle(
      dir / "bundle", {.at_range = true, .at_range_depression_deg = 0.2, .at_range_noise = false});
  const double visibility = 5000, range = 600;
  const auto job = composite::CompositeJob::prepare(render::read_scene_file(
      write_scene(dir, range, "[composite.atmosphere]\nvisibility_m = 5000\n")));
  const Run run = run_job(job, dir / "out");
  const double s = run.composite["placement"]["slant_range_m"].get<double>();
  const double tau = std::exp(-3.912 * s / visibility);
  // L_h: the uniform test sky just above the horizon.
  const double path = 0.05 * (1 - tau);
  CHECK(run.composite["atmosphere"]["at_vehicle_range"]["G"]["transmittance"].get<double>() ==
        doctest::Approx(tau).epsilon(1e-9));
  CHECK(run.composite["atmosphere"]["at_vehicle_range"]["G"]["path_radiance"].get<double>() ==
        doctest::Approx(path).epsilon(1e-6));
  // A fully covered pixel of the eye-grid composite: τ V + L_path exactly.
  const image::RadianceImage eye = image::read_exr(dir / "out" / "composite" / "composite-eye.exr");
  const auto& window = run.composite["placement"]["render_window_eye_px"];
  const auto& cov = run.result.image.extra_plane("coverage");
  bool checked = false;
  for (std::size_t i = 0; i < cov.size() && !checked; ++i) {
    if (cov[i] < 1.0f)
      continue;
    const std::size_t x = i % run.result.image.width() + window[0].get<std::size_t>();
    const std::size_t y = i / run.result.image.width() + window[1].get<std::size_t>();
    const double v = run.result.image.plane("G")[i];
    CHECK(eye.plane("G")[y * eye.width() + x] == doctest::Approx(tau * v + path).epsilon(1e-5));
    checked = true;
  }
  CHECK(checked);
}

TEST_CASE(
    "the empirical shadow ratio from marked patches, the path radiance taken off; a vegetation "
    "mask") {
  const test::TempDir dir("composite-empirical");
  test::write_test_bundle(
      dir / "bundle", {.at_range = true, .at_range_depression_deg = 0.2, .at_range_noise = false});
  // A shadow in the photograph: terrain at 0.4 × its radiance in a patch (x 20 … 40, y 90 … 100).
  image::RadianceImage frame = image::read_exr(dir / "bundle" / "at-range.exr");
  for (std::size_t b = 0; b < 4; ++b)
    for (std::size_t y = 90; y < 100; ++y)
      for (std::size_t x = 20; x < 40; ++x)
        frame.plane(b)[y * frame.width() + x] *= 0.4f;
  image::write_exr(dir / "bundle" / "at-range.exr", frame);
  // The mask: the left half of the frame is vegetation in front (white), the right half open.
  image::RadianceImage mask(frame.width(), frame.height(), {{.name = "m"}});
  for (std::size_t y = 0; y < mask.height(); ++y)
    for (std::size_t x = 0; x < mask.width() / 2; ++x)
      mask.plane(std::size_t{0})[y * mask.width() + x] = 1.0f;
  image::write_preview(
      dir / "mask.png", mask,
      {.bands = {"m"}, .exposure = 1.0, .encoding = image::PreviewEncoding::linear});
  const auto job = composite::CompositeJob::prepare(render::read_scene_file(
      write_scene(dir, 600,
                  "vegetation_mask = \"mask.png\"\n[composite.shadow]\nmethod = "
                  "\"empirical\"\nshadowed_patch = [20, 90, 40, 100]\n"
                  "lit_patch = [60, 90, 80, 100]\n[composite.atmosphere]\nvisibility_m = 5000\n")));
  const Run run = run_job(job, dir / "out");
  // r = (L_shadow − P) / (L_lit − P), P the path radiance in front of each patch. The shadowed
  // patch's centre (30, 95) is 70 px left of and 35 px below the principal point (100, 60) at
  // f = 10⁴ px: its ray v = forward − 0.007 right + 0.0035 down meets the terrain 1.5 m below
  // at the slant range s = 1.5 |v| / −v_z, v_z = −sin 0.2° − 0.0035 cos 0.2°;
  // P = L_h (1 − e^{−3.912 s / V}) with the test sky L_h = 0.05.
  const double vz = -std::sin(0.2 * kDeg) - 0.0035 * std::cos(0.2 * kDeg);
  const double s = 1.5 * std::sqrt(1 + 0.007 * 0.007 + 0.0035 * 0.0035) / -vz;
  const double p = 0.05 * (1 - std::exp(-3.912 * s / 5000));
  // The lit patch (70, 95) sees 30 px left of the axis: a slightly shorter path.
  const double s_lit = 1.5 * std::sqrt(1 + 0.003 * 0.003 + 0.0035 * 0.0035) / -vz;
  const double p_lit = 0.05 * (1 - std::exp(-3.912 * s_lit / 5000));
  const double expected = (0.4 * 0.03 - p) / (0.03 - p_lit);
  CHECK(run.composite["shadow"]["empirical"]["shadowed_range_m"].get<double>() ==
        doctest::Approx(s).epsilon(1e-6));
  CHECK(run.composite["shadow"]["empirical"]["R"]["ratio"].get<double>() ==
        doctest::Approx(expected).epsilon(1e-5));
  CHECK(run.composite["shadow"]["applied"] == "empirical");
  // The mask: on its left half the composite is the photograph, untouched (the box straddles
  // the middle, so its left part is hidden behind the vegetation).
  const image::RadianceImage eye = image::read_exr(dir / "out" / "composite" / "composite-eye.exr");
  const image::RadianceImage background = composite::resample_photo(
      composite::AtRangeView::load(dir / "bundle" / "at-range.exr",
                                   dir / "bundle" / "at-range-camera.json",
                                   {.azimuth_deg = 0, .depression_deg = 0.2, .height_m = 1.5})
          .photo(),
      composite::eye_grid(
          composite::AtRangeView::load(dir / "bundle" / "at-range.exr",
                                       dir / "bundle" / "at-range-camera.json",
                                       {.azimuth_deg = 0, .depression_deg = 0.2, .height_m = 1.5}),
          240));
  std::size_t hidden = 0, changed = 0, shown = 0;
  for (std::size_t y = 0; y < eye.height(); ++y)
    for (std::size_t x = 0; x < eye.width(); ++x) {
      const std::size_t i = y * eye.width() + x;
      if (x + 2 < eye.width() / 2) {
        if (eye.plane("G")[i] != background.plane("G")[i])
          ++changed;
        hidden += 1;
      } else if (x > eye.width() / 2 + 2 && eye.extra_plane("coverage")[i] > 0.99f) {
        ++shown;
      }
    }
  CHECK(hidden > 0);
  CHECK(changed == 0);
  CHECK(shown > 100);  // the box's right part is seen
}

TEST_CASE("placement: a pixel's azimuth and the range; geographic coordinates by the geodesic") {
  const test::TempDir dir("composite-place");
  test::write_test_bundle(dir / "bundle", {.at_range = true});
  const composite::AtRangeView view = composite::AtRangeView::load(
      dir / "bundle" / "at-range.exr", dir / "bundle" / "at-range-camera.json",
      {.azimuth_deg = 30, .depression_deg = 0.5, .height_m = 1.5});
  const composite::Placement p = composite::place_at_pixel(view, 150.5, 90.5, 400, 0.2);
  // The origin lies on the pixel's ray's azimuth (the ray itself meets the terrain elsewhere).
  const Vec3 ray = view.camera().ray_direction(150.5, 90.5);
  CHECK(std::atan2(p.origin_m.x, p.origin_m.y) ==
        doctest::Approx(std::atan2(ray.x, ray.y)).epsilon(1e-12));
  CHECK(std::hypot(p.origin_m.x, p.origin_m.y) == doctest::Approx(400).epsilon(1e-12));
  CHECK(p.origin_m.z == doctest::Approx(-1.7));
  // 0.009° of latitude north of the rig is 1000 m on WGS84 at 52° N (Δφ · M, M = 6.3719e6 m):
  // within 0.1 %, due north.
  const composite::Placement g = composite::place_geographic(view, 52.0, 5.0, 52.009, 5.0, 0);
  CHECK(g.ground_range_m == doctest::Approx(0.009 * kDeg * 6.3719e6).epsilon(1e-3));
  CHECK(std::abs(g.azimuth_deg) < 1e-6);
  CHECK_THROWS_AS(composite::place_at_pixel(view, 500, 10, 100, 0), Error);
  CHECK_THROWS_AS(composite::place_geographic(view, 52.0, 5.0, 52.0, 5.0, 0), Error);
}

TEST_CASE("a vehicle outside the frame and a bundle without an at-range frame are clear errors") {
  const test::TempDir dir("composite-errors");
  test::write_test_bundle(dir / "bundle", {.at_range = false});
  const fs::path scene = write_scene(dir, 300);
  try {
    (void)composite::CompositeJob::prepare(render::read_scene_file(scene));
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("at-range frame out") != std::string::npos);
  }
  test::write_test_bundle(dir / "bundle", {.at_range = true, .at_range_depression_deg = 0.2});
  // Pixel (100, 80) is below the horizon; at 5 m the box stands mostly outside the frame's
  // top but is still inside it, so try one behind the camera's field instead: azimuth 90°.
  std::ofstream(dir / "side.toml")
      << "bundle = \"bundle\"\n[vehicle]\nmesh = \"box.obj\"\n[vehicle.coatings]\n"
         "hull = \"reference_grey\"\n[composite]\ncamera_azimuth_deg = 0\n"
         "camera_depression_deg = 0.2\ncamera_height_m = 1.5\nlatitude_deg = 52.0\n"
         "longitude_deg = 5.01\n";
  try {
    (void)composite::CompositeJob::prepare(render::read_scene_file(dir / "side.toml"));
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("outside the at-range photograph") != std::string::npos);
  }
}

TEST_CASE("compositing layers: shadow without air, the vegetation mask keeps the photograph") {
  image::RadianceImage bg(4, 1, {{.name = "R"}});
  for (auto& v : bg.plane("R"))
    v = 0.2f;
  composite::ShadowField shadow{.x0 = 0,
                                .y0 = 0,
                                .width = 4,
                                .height = 1,
                                .ratio = {{0.5f, 0.5f, 0.5f, 1.0f}},
                                .sun_visible = {0.0f, 0.0f, 0.0f, 1.0f}};
  const std::vector<float> mask{0.0f, 1.0f, 0.5f, 0.0f};
  const composite::CompositeImage c = composite::composite_layers(
      {.background = &bg, .shadow = &shadow, .air = {{0.8}, {0.05}}, .vegetation = &mask});
  // B' = r (B − P) + P = 0.5 (0.2 − 0.05) + 0.05 = 0.125; a masked pixel keeps B.
  CHECK(c.image.plane("R")[0] == doctest::Approx(0.125));
  CHECK(c.image.plane("R")[1] == doctest::Approx(0.2));
  CHECK(c.image.plane("R")[2] == doctest::Approx(0.5 * 0.2 + 0.5 * 0.125));
  CHECK(c.image.plane("R")[3] == doctest::Approx(0.2));
  CHECK(c.background_weight[0] == doctest::Approx(0.5));
  // The empirical depth replaces the physical one where the sun is hidden.
  const composite::CompositeImage e =
      composite::composite_layers({.background = &bg, .shadow = &shadow, .empirical_ratio = {0.3}});
  CHECK(e.image.plane("R")[0] == doctest::Approx(0.06));
  CHECK(e.image.plane("R")[3] == doctest::Approx(0.2));
}

TEST_CASE("blur and decimation: the noise gain is the filtered white noise's") {
  // White noise of σ = 1 through the Gaussian (σ = 0.6) and the 2 × 2 mean: the output's
  // standard deviation is the stated gain; 256² / 4 output pixels estimate it to ~0.5 %.
  image::RadianceImage noise(512, 512, {{.name = "R"}});
  std::mt19937_64 random(7);
  std::normal_distribution<double> normal;
  for (auto& v : noise.plane("R"))
    v = static_cast<float>(normal(random));
  const image::RadianceImage out = composite::blur_and_decimate(noise, 0.6);
  double s2 = 0;
  // Interior only: the reflected border correlates the edge rows.
  std::size_t n = 0;
  for (std::size_t y = 8; y < out.height() - 8; ++y)
    for (std::size_t x = 8; x < out.width() - 8; ++x) {
      const double v = out.plane("R")[y * out.width() + x];
      s2 += v * v;
      ++n;
    }
  CHECK(std::sqrt(s2 / double(n)) ==
        doctest::Approx(composite::blur_decimate_noise_gain(0.6)).epsilon(0.02));
  // A uniform image stays uniform.
  image::RadianceImage flat(64, 32, {{.name = "R"}});
  for (auto& v : flat.plane("R"))
    v = 0.25f;
  const image::RadianceImage f = composite::blur_and_decimate(flat, 0.6);
  CHECK(f.width() == 32);
  CHECK(f.plane("R")[17] == doctest::Approx(0.25f));
}

TEST_CASE("the missing noise makes an inserted pixel as noisy as a photographed one") {
  // Pixels wholly inserted (w = 0) get σ(L) · s; the photograph's own pixels (w = 1) none.
  const std::size_t n = 20000;
  image::RadianceImage img(n, 1, {{.name = "R"}, {.name = "G"}, {.name = "B"}});
  for (std::size_t b = 0; b < 3; ++b)
    for (auto& v : img.plane(b))
      v = 0.05f;
  const image::RadianceImage background = img;
  std::vector<float> weight(n, 0.0f);
  weight[0] = 1.0f;
  const composite::BandNoise model{
      .signal_dn_per_radiance = 20000, .shot_dn_per_e = 0.1, .read_variance_dn2 = 1};
  const double scale = 0.4;
  composite::add_missing_noise(img, background, weight, {model, model, model}, scale, 11);
  CHECK(img.plane("R")[0] == 0.05f);
  double s2 = 0;
  for (std::size_t i = 1; i < n; ++i)
    s2 += std::pow(double(img.plane("G")[i]) - 0.05, 2);
  const double expected = scale * std::sqrt(1.0 + 0.1 * 20000 * 0.05) / 20000;
  // 20 000 samples estimate σ to 1/√(2n) = 0.5 %; 2 % is four of those.
  CHECK(std::sqrt(s2 / double(n - 1)) == doctest::Approx(expected).epsilon(0.02));
}
