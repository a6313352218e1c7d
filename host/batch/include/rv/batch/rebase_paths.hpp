#pragma once
// Path values of a scene re-anchored to another folder. A scene's relative paths are
// relative to the scene file's folder, and batch values are substituted verbatim (relative
// to the base scene's folder); an item scene saved as OUT/<folder>/scene.toml names the same
// files only once its path values are rewritten relative to OUT/<folder>. Which keys hold
// paths is the scene format's business (the caller's), not this library's.
#include <filesystem>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace rv::batch {

// For each dotted key path in `keys` (as axis keys are written, e.g. "vehicle.mesh"): if the
// scene holds a string there that is a relative path and not one of `keep_values` (e.g.
// "builtin"), replaces it by the same file named relative to `to_folder`. Absent keys and
// absolute paths are left as they are. The rewrite is lexical (both folders made absolute
// and normalised, nothing resolved on disk), so it names the same file unless a ".." in a
// value climbs out of a symbolic link. Throws rv::Error for a key that holds something
// other than a string, or a malformed key path.
void rebase_relative_paths(toml::table& scene, const std::vector<std::string>& keys,
                           const std::filesystem::path& from_folder,
                           const std::filesystem::path& to_folder,
                           const std::vector<std::string>& keep_values = {});

}  // namespace rv::batch
