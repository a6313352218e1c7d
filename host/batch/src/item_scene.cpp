// An item's scene as TOML text with a provenance header (rv/batch/item_scene.hpp).
#include "rv/batch/item_scene.hpp"

#include <sstream>

#include "rv/core/build_info.hpp"

namespace rv::batch {
namespace {

// Comment text stays on its line: control characters (a newline in a path) become spaces.
std::string one_line(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      c = ' ';
  return text;
}

std::string absolute_text(const std::filesystem::path& path) {
  std::error_code ignored;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ignored);
  return one_line((absolute.empty() ? path : absolute).lexically_normal().string());
}

}  // namespace

std::string item_scene_toml(const BatchFile& batch, const BatchItem& item,
                            const std::filesystem::path& paths_relative_to) {
  std::ostringstream text;
  text << "# Scene of item " << item.id << " of " << batch.item_count() << " of batch '"
       << one_line(batch.name) << "', written by rview batch " << build_info::version << ".\n"
       << "#   batch file: " << absolute_text(batch.file) << "\n"
       << "#   base scene: " << absolute_text(batch.scene_file) << "\n"
       << "# The base scene with these values set (its comments and key order are not kept):\n";
  for (const auto& setting : item.settings) {
    text << "#   " << one_line(setting.key) << " = "
         << one_line(setting.value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    if (setting.named)
      text << "   [" << one_line(setting.name) << "]";
    text << "\n";
  }
  std::filesystem::path folder =
      paths_relative_to.empty() ? batch.scene_file.parent_path() : paths_relative_to;
  if (folder.empty())
    folder = ".";
  if (paths_relative_to.empty())
    text << "# Relative paths in this file are relative to the base scene's folder, "
         << absolute_text(folder) << ",\n"
         << "# not to this file's.\n\n";
  else
    text << "# Relative paths in this file were rebased to be relative to " << absolute_text(folder)
         << ".\n\n";
  text << toml::toml_formatter{item.scene} << "\n";
  return text.str();
}

}  // namespace rv::batch
