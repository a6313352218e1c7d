#pragma once
// A scene with a [composite] table, start to finish (issue 11): before the render, the bundle's
// at-range camera is read, the vehicle placed on the terrain, the eye grid set up and the
// window of it that the vehicle covers becomes the render's camera; after the render, the
// terrain shadow, the atmosphere, the vegetation mask, the blur and decimation and the sensor
// noise turn it and the photograph into the composite (docs/formats/render-output.md,
// "composite/"). What a scene does not need is left out, and the plan says why.
#include <filesystem>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/render/integrator.hpp"
#include "rv/render/scene_file.hpp"
#include "rv/render/scene_loader.hpp"

namespace rv::composite {

class CompositeJob {
 public:
  // `scene` must have a [composite] table. rv::Error naming the file and field for a bundle
  // without an at-range frame, a vehicle outside the frame, bad placement or patches.
  static CompositeJob prepare(const render::SceneDescription& scene);
  CompositeJob(CompositeJob&&) noexcept;
  ~CompositeJob();

  // The scene as the renderer must load it: the vehicle placed, the camera the window.
  const render::SceneDescription& render_description() const noexcept;
  // The compositing stages: computed or left out, and why.
  const std::vector<render::PlanEntry>& plan() const noexcept;
  const nlohmann::json& placement_json() const noexcept;

  // Everything after the render, written into `dir/composite/` (created); returns what
  // composite.json holds. `threads` for the shadow field (0: all cores).
  nlohmann::json finish(const render::LoadedScene& loaded, const render::RenderResult& result,
                        const std::filesystem::path& dir, unsigned threads) const;

 private:
  CompositeJob();
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace rv::composite
