#pragma once
// Private to rv_batch: where an axis key lands in a scene table.
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "rv/batch/batch_file.hpp"

namespace rv::batch::detail {

// "a.b.c" from parts, quoting parts that are not bare keys, as TOML writes them.
std::string join_key_path(const std::vector<std::string>& parts, std::size_t count);

// The table that holds the axis's leaf key in `scene` (the root for a one-part key). Throws
// rv::Error at axis.where when a parent is missing or is not a table, naming the key, the
// first missing table and `scene_file`.
const toml::table& parent_table(const toml::table& scene, const BatchAxis& axis,
                                const std::filesystem::path& scene_file);
toml::table& parent_table(toml::table& scene, const BatchAxis& axis,
                          const std::filesystem::path& scene_file);

}  // namespace rv::batch::detail
