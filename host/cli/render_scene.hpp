#pragma once
// One scene rendered into an output folder, as `rview render` and `rview batch` do it: the
// compositing job when the scene has [composite], the render, every output written through a
// staging folder. Returns render.json's summary plus the output, timings and the plan's text
// ("plan_text").
#include <filesystem>

#include <nlohmann/json.hpp>

#include "rv/render/scene_file.hpp"

namespace rv::cli {

nlohmann::json render_scene(render::SceneDescription scene, const std::filesystem::path& output,
                            bool progress);

}  // namespace rv::cli
