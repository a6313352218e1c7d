// Issue 21: full precision at any range. The same scene translated by 10 km renders within its
// stated error of the untranslated one (the mesh stays in its own frame, the placement is a
// rigid transform applied to rays in double); the same mesh baked into float world
// coordinates there does not (the control that shows what the transform is for). And the
// control variate's table is the same wherever and however the vehicle stands.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "lambertian_control_variate.hpp"
#include "rv/brdf/lambertian.hpp"
#include "rv/geometry/rigid_transform.hpp"
#include "rv/geometry/tank_model.hpp"
#include "rv/render/integrator.hpp"
#include "validation_scenes.hpp"

namespace {
using rv::Vec3;
namespace render = rv::render;
namespace geometry = rv::geometry;
constexpr double kDeg = std::numbers::pi / 180.0;

struct Rendered {
  double mean = 0;            // mean radiance over the covered pixels
  double relative_error = 0;  // the render's stated relative RMS error of the image
  std::size_t distinct_normals = 0, table_entries = 0;
  double covered_weight = 0;
};

// The tank under a uniform sky and a 40° sun, seen from 30 m, placed by `to_world` (mesh in
// its own frame) or baked into float world coordinates by it (identity placement).
Rendered render_tank(const geometry::RigidTransform& to_world, bool bake_into_floats,
                     const Vec3& camera_m, const Vec3& look_at_m) {
  geometry::Mesh mesh =
      geometry::make_tank_model({.subdivisions = geometry::tank_subdivisions_for(2000)});
  geometry::RigidTransform placement = to_world;
  if (bake_into_floats) {
    for (auto& p : mesh.positions_m) {
      const Vec3 w = to_world.point_to_world({p[0], p[1], p[2]});
      p = {static_cast<float>(w.x), static_cast<float>(w.y), static_cast<float>(w.z)};
    }
    placement = {};
  }
  auto owned = render::detail::make_owned_scene(
      std::move(mesh), std::make_shared<rv::brdf::LambertianBrdf>(std::vector<double>{0.3}),
      std::make_unique<render::EnvironmentLight>(render::EnvironmentLight::uniform(32, {0.05})),
      {"R"}, {"W m-2 sr-1 nm-1"}, nullptr, placement);
  const double z = 40 * kDeg, a = 200 * kDeg;
  owned->scene.groups.front().sun = render::SunDisk{
      {std::sin(z) * std::sin(a), std::sin(z) * std::cos(a), std::cos(z)}, 0.2666 * kDeg, {2000.0}};
  owned->scene.ray_offset_m = 1e-5;  // the loader's for a 10 m vehicle
  const render::PinholeCamera camera(camera_m, look_at_m, {0, 0, 1}, 20, 96, 64);
  render::RenderSettings settings;
  settings.max_spp = 16;
  const auto result = render::render(owned->scene, camera, settings);
  Rendered r;
  double sum = 0, covered = 0;
  for (std::size_t p = 0; p < result.image.pixel_count(); ++p) {
    sum += static_cast<double>(result.image.plane(std::size_t{0})[p]);
    covered += static_cast<double>(result.image.extra_plane("coverage")[p]);
  }
  REQUIRE(covered > 100);
  r.mean = sum / covered;
  r.relative_error = result.convergence.back().relative_error[0];
  REQUIRE(result.control_variate);
  r.distinct_normals = result.control_variate->distinct_normals;
  r.table_entries = result.control_variate->table_entries;
  r.covered_weight = result.control_variate->covered_weight;
  return r;
}
}  // namespace

TEST_CASE("a vehicle 10 km out renders within its stated error of the same vehicle 30 m out") {
  const Vec3 near{0, 30, 0}, far{0, 10030, 0}, shift{0, 10000, 0};
  const auto place = [](const Vec3& at) {
    return geometry::RigidTransform::heading_placement(at, 250);
  };
  const Rendered at_origin = render_tank(place(near), false, {-4, 0, 2.5}, {0, 30, 1.2});
  const Rendered translated =
      render_tank(place(far), false, Vec3{-4, 0, 2.5} + shift, Vec3{0, 30, 1.2} + shift);
  INFO("near " << at_origin.mean << ", 10 km " << translated.mean << ", stated error "
               << at_origin.relative_error);
  CHECK(at_origin.relative_error > 0);
  CHECK(std::abs(translated.mean / at_origin.mean - 1) <= at_origin.relative_error);
  // The control: the same vertices as floats 10 km out (spacing ~1e-3 m, a hundred times the
  // shadow rays' offset) shadow themselves; the issue measured −46 %.
  const Rendered baked =
      render_tank(place(far), true, Vec3{-4, 0, 2.5} + shift, Vec3{0, 30, 1.2} + shift);
  MESSAGE("mean radiance: 30 m " << at_origin.mean << ", 10 km " << translated.mean
                                 << ", baked into floats 10 km out " << baked.mean
                                 << " (stated error " << at_origin.relative_error << ")");
  CHECK(baked.mean < 0.8 * at_origin.mean);
}

TEST_CASE("the control variate's table does not depend on where or how the vehicle stands") {
  const Rendered a = render_tank(geometry::RigidTransform::heading_placement({0, 30, 0}, 90), false,
                                 {-4, 0, 2.5}, {0, 30, 1.2});
  const Rendered b = render_tank(geometry::RigidTransform::heading_placement({0, 3000, 0}, 250),
                                 false, {-4, 2970, 2.5}, {0, 3000, 1.2});
  const Rendered c = render_tank(geometry::RigidTransform::heading_placement({0, 30, 0}, 17.3),
                                 false, {-4, 0, 2.5}, {0, 30, 1.2});
  // The tank's faces in its own frame: a few dozen normals, whatever the heading (in world
  // floats, heading 250° scattered them past the merge quantum to the old cap of 1024).
  for (const Rendered* r : {&a, &b, &c}) {
    CHECK(r->distinct_normals > 0);
    CHECK(r->distinct_normals < 80);
    // All of them but the facets under 16 pixels of this 96 × 64 image and the slivers under
    // the 1e-4 share the table may leave out.
    CHECK(r->table_entries <= r->distinct_normals);
    CHECK(r->covered_weight >= 0.95);
  }
}

TEST_CASE(
    "a curved mesh keeps the control variate where the camera looks, within the table's bound") {
  // A finely tessellated sphere (every facet its own normal) against a table of 64 entries:
  // the heaviest sides of the camera's view get an exact E, the rest go without (unbiased).
  geometry::Mesh sphere;
  const int rings = 40, sectors = 80;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const double t = std::numbers::pi * i / rings, p = 2 * std::numbers::pi * j / sectors;
      sphere.positions_m.push_back({static_cast<float>(std::sin(t) * std::cos(p)),
                                    static_cast<float>(std::sin(t) * std::sin(p)),
                                    static_cast<float>(1.5 + std::cos(t))});
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const auto v = [&](int a, int b) {
        return static_cast<std::uint32_t>(a * sectors + (b % sectors));
      };
      if (i > 0)
        sphere.triangles.push_back({v(i, j), v(i + 1, j), v(i, j + 1)});
      if (i < rings - 1)
        sphere.triangles.push_back({v(i, j + 1), v(i + 1, j), v(i + 1, j + 1)});
    }
  sphere.triangle_material.assign(sphere.triangles.size(), 0);
  sphere.materials = {"sphere"};
  auto owned = render::detail::make_owned_scene(
      std::move(sphere), std::make_shared<rv::brdf::LambertianBrdf>(std::vector<double>{0.5}),
      std::make_unique<render::EnvironmentLight>(render::EnvironmentLight::uniform(16, {1.0})),
      {"R"}, {"W m-2 sr-1 nm-1"});
  const render::PinholeCamera camera({6, 0, 1.5}, {0, 0, 1.5}, {0, 0, 1}, 30, 32, 32);
  const render::detail::LambertianControlVariate cv(owned->scene, &camera, 1,
                                                    {.max_entries = 64, .min_pixels_per_entry = 0});
  const auto& s = cv.stats();
  CHECK(s.table_entries == 64);
  // Only the facets facing the camera count: about half the sphere's, one side each.
  CHECK(s.distinct_normals > 1000);
  CHECK(s.distinct_normals < owned->mesh.triangle_count());
  // Weighted by the solid angle they subtend, 64 of ~3000 visible facets facing the camera
  // squarely hold more than their share (64/3000 = 2 %).
  CHECK(s.covered_weight > 0.04);
  CHECK(s.covered_weight < 1.0);
  // An entry's E is the exact one: a uniform field of 1 gives π on every facet.
  std::size_t with_entry = 0;
  for (std::uint32_t t = 0; t < owned->mesh.triangle_count(); ++t) {
    const auto& tri = owned->mesh.triangles[t];
    const auto& p0 = owned->mesh.positions_m[tri[0]];
    const auto& p1 = owned->mesh.positions_m[tri[1]];
    const auto& p2 = owned->mesh.positions_m[tri[2]];
    const Vec3 e1{p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]},
        e2{p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
    const Vec3 n = rv::normalized(rv::cross(e1, e2));
    for (const Vec3& side : {n, -n})
      if (const double* e = cv.irradiance(0, t, side)) {
        ++with_entry;
        CHECK(*e ==
              doctest::Approx(std::numbers::pi).epsilon(1e-4));  // the 8-point rule on 11° pixels
      }
  }
  CHECK(with_entry >= 64);
  // By default the facets of ~1 pixel each are not worth an exact E: none get one, and the
  // setup computes nothing (the render stays unbiased without the control variate there).
  const render::detail::LambertianControlVariate by_default(owned->scene, &camera, 1);
  CHECK(by_default.stats().table_entries == 0);
  CHECK(by_default.stats().below_pixel_threshold == s.distinct_normals);
}
