// Re-anchoring a scene's relative path values (rv/batch/rebase_paths.hpp).
#include "rv/batch/rebase_paths.hpp"

#include <algorithm>

#include "rv/batch/batch_file.hpp"
#include "rv/core/error.hpp"
#include "rv/core/toml_reader.hpp"

namespace rv::batch {
namespace {

namespace fs = std::filesystem;

fs::path absolute_folder(const fs::path& folder) {
  std::error_code error;
  const fs::path absolute = fs::absolute(folder.empty() ? fs::path(".") : folder, error);
  if (error)
    throw Error("cannot make '" + folder.string() + "' absolute: " + error.message());
  return absolute.lexically_normal();
}

}  // namespace

void rebase_relative_paths(toml::table& scene, const std::vector<std::string>& keys,
                           const fs::path& from_folder, const fs::path& to_folder,
                           const std::vector<std::string>& keep_values) {
  const fs::path from = absolute_folder(from_folder);
  const fs::path to = absolute_folder(to_folder);
  for (const auto& key : keys) {
    const std::vector<std::string> parts = split_key_path(key, ErrorContext{.field = key});
    toml::table* table = &scene;
    for (std::size_t i = 0; table && i + 1 < parts.size(); ++i) {
      toml::node* child = table->get(parts[i]);
      table = child ? child->as_table() : nullptr;
    }
    toml::node* node = table ? table->get(parts.back()) : nullptr;
    if (!node)
      continue;
    auto* value = node->as_string();
    if (!value)
      throw Error(ErrorContext{.field = key, .expected = "a path string", .got = "another type"},
                  "cannot rebase a path");
    const std::string& text = value->get();
    if (text.empty() || fs::path(text).is_absolute() ||
        std::find(keep_values.begin(), keep_values.end(), text) != keep_values.end())
      continue;
    const fs::path target = (from / text).lexically_normal();
    fs::path rebased = target.lexically_relative(to);
    if (rebased.empty())  // no relative path between them (e.g. another root name)
      rebased = target;
    *value = rebased.generic_string();
  }
}

}  // namespace rv::batch
