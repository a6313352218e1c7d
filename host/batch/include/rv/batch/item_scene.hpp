#pragma once
// An item's scene as TOML text, for OUT/<item folder>/scene.toml: it records exactly what was
// rendered. A header comment names the batch, the item, the base scene and the overrides,
// and says which folder the relative paths in it are relative to (the base scene's, as
// values are substituted verbatim, unless they were rebased to another folder).
#include <filesystem>
#include <string>

#include "rv/batch/batch_file.hpp"
#include "rv/batch/expand.hpp"

namespace rv::batch {

// The text: the header comment, then item.scene as toml++ writes it (key order sorted and
// comments dropped; every value, and the type of every value, as in the item). Parsing the
// text gives back a table equal to item.scene. The header says relative paths are relative
// to `paths_relative_to`, by default (empty) the base scene's folder; pass the item folder
// when item.scene's path values were rebased to it (rv/batch/rebase_paths.hpp).
std::string item_scene_toml(const BatchFile& batch, const BatchItem& item,
                            const std::filesystem::path& paths_relative_to = {});

}  // namespace rv::batch
