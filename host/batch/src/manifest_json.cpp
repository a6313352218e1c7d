// manifest.json (schema rv.batch-manifest/1, docs/formats/batch-file.md) and writing both
// manifest files.
#include <filesystem>

#include "manifest_common.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/build_info.hpp"
#include "rv/core/error.hpp"
#include "toml_json.hpp"

namespace rv::batch {

nlohmann::json manifest_json(const BatchFile& batch, const std::vector<BatchItem>& items,
                             const std::vector<ItemResult>& results) {
  detail::check_manifest_inputs(batch, items, results);
  nlohmann::json manifest = nlohmann::json::object();
  manifest["schema"] = kManifestSchema;
  manifest["software"] = {{"name", "rview batch"},
                          {"version", build_info::version},
                          {"git_describe", build_info::git_describe}};
  manifest["batch"] = {
      {"name", batch.name}, {"file", batch.file.string()}, {"scene", batch.scene_file.string()}};

  nlohmann::json axes = nlohmann::json::array();
  for (const auto& axis : batch.axes) {
    nlohmann::json values = nlohmann::json::array();
    for (std::size_t v = 0; v < axis.values.size(); ++v)
      values.push_back(detail::toml_to_json(*axis.values.get(v), batch.file.string(), axis.key));
    axes.push_back(
        {{"key", axis.key},
         {"label", axis.label},
         {"values", std::move(values)},
         {"names", axis.names.empty() ? nlohmann::json(nullptr) : nlohmann::json(axis.names)}});
  }
  manifest["axes"] = std::move(axes);

  nlohmann::json counts = {{"total", items.size()}, {"ok", 0}, {"failed", 0}, {"pending", 0}};
  nlohmann::json entries = nlohmann::json::array();
  for (std::size_t i = 0; i < items.size(); ++i) {
    const BatchItem& item = items[i];
    const ItemResult& result = results[i];
    nlohmann::json settings = nlohmann::json::array();
    for (const auto& setting : item.settings)
      settings.push_back(
          {{"key", setting.key},
           {"label", setting.label},
           {"value", setting.value},
           {"name", setting.named ? nlohmann::json(setting.name) : nlohmann::json(nullptr)}});
    entries.push_back({{"index", item.index},
                       {"id", item.id},
                       {"folder", item.folder},
                       {"settings", std::move(settings)},
                       {"status", to_string(result.status)},
                       {"message", result.message},
                       {"outputs", result.outputs},
                       {"numbers", result.numbers}});
    counts[to_string(result.status)] = counts[to_string(result.status)].get<std::size_t>() + 1;
  }
  manifest["counts"] = std::move(counts);
  manifest["items"] = std::move(entries);
  return manifest;
}

void write_manifest(const std::filesystem::path& out_dir, const BatchFile& batch,
                    const std::vector<BatchItem>& items, const std::vector<ItemResult>& results) {
  // Both texts first: a bad result throws before either file is touched.
  const std::string json = manifest_json(batch, items, results)
                               .dump(2, ' ', false, nlohmann::json::error_handler_t::replace) +
                           "\n";
  const std::string csv = manifest_csv(batch, items, results);
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error)
    throw Error("cannot create the output folder '" + out_dir.string() + "': " + error.message());
  write_file_atomically(out_dir / "manifest.json", json);
  write_file_atomically(out_dir / "manifest.csv", csv);
}

}  // namespace rv::batch
