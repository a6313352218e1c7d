#pragma once
// The [composite] table of a scene file (scene_file.cpp): key by key in
// docs/formats/scene-file.md.
#include <filesystem>

#include "rv/core/toml_reader.hpp"
#include "rv/render/composite_spec.hpp"

namespace rv::render {

CompositeSpec read_composite(const TomlTable& table, const std::filesystem::path& base);

}  // namespace rv::render
