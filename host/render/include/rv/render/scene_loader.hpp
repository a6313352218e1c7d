#pragma once
// A scene file turned into a RenderScene (issue 10): the plan first — what will be computed
// and what is left out and why — then only what the plan needs is loaded: the bundle's sky
// for the visible bands (with the sun disk taken out of it when the bundle filled one), the
// LWIR field, the mesh placed in the world, its BVH, the coatings for exactly the bands
// rendered, the camouflage map and the temperatures.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/render/integrator.hpp"
#include "rv/render/pinhole_camera.hpp"
#include "rv/render/render_scene.hpp"
#include "rv/render/scene_file.hpp"

namespace rv::render {

struct PlanEntry {
  std::string stage{};
  bool computed = false;
  std::string reason{};
};

struct ScenePlan {
  std::vector<PlanEntry> entries{};
  std::vector<std::string> bands{};  // rendered, in image order
  nlohmann::json to_json() const;
  std::string to_text() const;
};

class LoadedScene {
 public:
  // plan_only: reads the bundle's description and the mesh (for the plan's geometric facts)
  // but loads no map, builds no BVH and instantiates no coating.
  // check_inputs (with plan_only): also refuse now what the render would refuse — the sky map's
  // pixels are read and validated, the coating names checked against the database, the
  // temperature file read and counted, the LWIR map read — still instantiating no coating and
  // building no BVH (`rview render --plan`).
  static std::unique_ptr<LoadedScene> load(const SceneDescription& description, bool plan_only,
                                           bool check_inputs = false);
  ~LoadedScene();

  const ScenePlan& plan() const noexcept;
  // Only after a full load (rv::Error after plan_only).
  const RenderScene& scene() const;
  const PinholeCamera& camera() const;
  const SceneDescription& description() const noexcept;
  // Facts for the run's JSON: triangle count, sun, bands and their units, removal of the sun.
  const nlohmann::json& facts() const noexcept;
  // The visible bands' field after the sun disk was taken out (null without visible bands).
  const EnvironmentLight* visible_field() const noexcept;

 private:
  LoadedScene();
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace rv::render
