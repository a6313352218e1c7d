#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/sim/at_range_scene.hpp"
#include "rv/sim/capture_kinds.hpp"
#include "rv/sim/virtual_rig.hpp"

namespace fw = rv::firmware;
using namespace rv::sim;

TEST_CASE("the simulated rig file becomes a virtual rig with its truth") {
  const VirtualRig rig = make_virtual_rig(fw::load_rig_config(RV_RIGS_DIR "/sim.toml"));
  CHECK(rig.up_view.mirror.facing_up);
  CHECK_FALSE(rig.down_view.mirror.facing_up);
  CHECK(rig.up_view.camera.width_px == 3008);
  CHECK(rig.up.sensor.full_well_e == 42000.0);
  CHECK(rig.up.sensor.cfa == CfaLayout::gbrg);
  CHECK(rig.up.samples_per_axis == 2);
  // The mirrors' focal parameter and rim come from [mirrors.*] in metres.
  CHECK(rig.up_view.mirror.focal_parameter_m == doctest::Approx(0.020));
  CHECK(rig.down_view.mirror.rim_radius_m == doctest::Approx(0.025));
}

TEST_CASE("scaling keeps the field of view and the sensor's pixel pitch consistent") {
  const VirtualRig rig = make_virtual_rig(fw::load_rig_config(RV_RIGS_DIR "/sim.toml"));
  const VirtualRig small = scaled_rig(rig, 0.1);
  CHECK(small.up_view.camera.width_px == 300);
  CHECK(small.up_view.camera.height_px == 200);
  const double width_m = 3008 * 7.8e-6;
  CHECK(static_cast<double>(small.up_view.camera.width_px) * small.up_view.camera.pixel_pitch_m ==
        doctest::Approx(width_m).epsilon(1e-12));
  CHECK(small.up.sensor.pixel_pitch_m == small.up_view.camera.pixel_pitch_m);
  CHECK_THROWS_WITH_AS(scaled_rig(rig, 0.0), doctest::Contains("field 'scale'"), rv::Error);
  CHECK_THROWS_AS(scaled_rig(rig, 1.5), rv::Error);
}

TEST_CASE("a sim camera without its simulation table is one clear error") {
  fw::RigConfig config = fw::load_rig_config(RV_RIGS_DIR "/sim.toml");
  for (auto& camera : config.cameras) {
    if (camera.role == fw::CameraRole::down)
      camera.simulation.reset();
  }
  CHECK_THROWS_WITH_AS(make_virtual_rig(config),
                       doctest::Contains("field 'cameras.ground.simulation'"), rv::Error);
}

TEST_CASE("the meter picks whole stops and clamps at 1/8000 s and 30 s") {
  CHECK(metered_exposure_s(std::vector<float>(100, 1e3f), 40000.0) == 15.0);
  CHECK(metered_exposure_s(std::vector<float>(100, 1.0f), 40000.0) == 30.0);
  CHECK(metered_exposure_s(std::vector<float>(100, 1e12f), 40000.0) == 1.0 / 8000);
  // 0.7 × 40000 e at 1/125 s needs ≤ 3.5e6 e/s.
  CHECK(metered_exposure_s(std::vector<float>(100, 3.4e6f), 40000.0) == 1.0 / 125);
}

TEST_CASE("the at-range targets stand inside the at-range camera's frame") {
  // Every corner of every target, at full resolution and at the demo's scale 0.5 (which
  // keeps the field of view: 1504 × 1000 photosites of 15.6 µm), and no target's image
  // overlaps another's, so the near board hides neither the far board nor the chart.
  const VirtualRig full = make_virtual_rig(fw::load_rig_config(RV_RIGS_DIR "/sim.toml"));
  const auto targets = default_at_range_layout().targets;
  for (const double scale : {1.0, 0.5}) {
    CAPTURE(scale);
    const VirtualRig rig = scaled_rig(full, scale);
    struct Box {
      double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
    };
    std::vector<Box> boxes;
    for (const auto& target : targets) {
      CAPTURE(target.name);
      // The face is perpendicular to the line of sight: its corners lie ± width / 2 along
      // the horizontal tangent (−north, east) / range.
      const double range = std::hypot(target.east_m, target.north_m);
      const rv::Vec3 tangent{target.north_m / range, -target.east_m / range, 0.0};
      const rv::Vec3 bottom{target.east_m, target.north_m,
                            -rig.rig_height_m + target.bottom_above_ground_m};
      Box box;
      for (const double across : {-0.5, 0.5}) {
        for (const double up : {0.0, 1.0}) {
          const rv::Vec3 corner =
              bottom + across * target.width_m * tangent + rv::Vec3{0.0, 0.0, up * target.height_m};
          const auto pixel = project(rig.range_camera, corner);
          REQUIRE(pixel.has_value());
          CHECK(inside_sensor(rig.range_camera, *pixel));
          box = {std::min(box.u0, pixel->u_px), std::min(box.v0, pixel->v_px),
                 std::max(box.u1, pixel->u_px), std::max(box.v1, pixel->v_px)};
        }
      }
      boxes.push_back(box);
    }
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        CAPTURE(targets[i].name);
        CAPTURE(targets[j].name);
        const bool apart = boxes[i].u1 < boxes[j].u0 || boxes[j].u1 < boxes[i].u0 ||
                           boxes[i].v1 < boxes[j].v0 || boxes[j].v1 < boxes[i].v0;
        CHECK(apart);
      }
    }
  }
}
