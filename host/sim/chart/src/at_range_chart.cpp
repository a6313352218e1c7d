#include "rv/core/error.hpp"
#include "rv/sim/at_range_scene.hpp"
#include "rv/sim/chart_capture.hpp"
#include "rv/sim/world.hpp"

namespace rv::sim {

spectral::Spectrum at_range_chart_irradiance() {
  const World world(WorldConfig{});
  const AtRangeScene scene(world, default_at_range_layout());
  const auto& targets = scene.config().targets;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (targets[i].name == "colorchecker")
      return scene.face_irradiance(i);
  }
  throw Error("the default at-range layout has no 'colorchecker' target");
}

}  // namespace rv::sim
