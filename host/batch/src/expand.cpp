// The Cartesian product of the axes, first axis slowest: item k (0-based) takes, on axis a,
// value (k / (n_{a+1} · … · n_last)) mod n_a, the mixed-radix digits of k with the last axis
// as the least significant digit — the order of nested loops written in file order.
#include "rv/batch/expand.hpp"

#include "key_path.hpp"
#include "rv/core/error.hpp"
#include "toml_json.hpp"

namespace rv::batch {
namespace {

std::string four_digit_id(std::size_t index) {
  std::string id = std::to_string(index);
  if (id.size() < 4)
    id.insert(0, 4 - id.size(), '0');
  return id;
}

}  // namespace

std::string value_text(const nlohmann::json& value) {
  if (value.is_string())
    return value.get<std::string>();
  return value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::vector<BatchItem> expand(const BatchFile& batch) {
  const std::string file = batch.file.string();
  if (batch.axes.empty())
    throw Error(ErrorContext{.file = file, .field = "axis", .expected = "at least one axis"},
                "no axis");
  std::size_t count = 1;
  for (const auto& axis : batch.axes) {
    if (axis.values.empty()) {
      ErrorContext where = axis.where;
      where.expected = "at least one value";
      throw Error(std::move(where), "axis '" + axis.key + "' has no values");
    }
    if (!axis.names.empty() && axis.names.size() != axis.values.size()) {
      ErrorContext where = axis.where;
      where.expected = std::to_string(axis.values.size()) + " names";
      where.got = std::to_string(axis.names.size());
      throw Error(std::move(where), "axis '" + axis.key + "': one name per value");
    }
    if (count > kMaxBatchItems / axis.values.size())
      throw Error(ErrorContext{.file = file,
                               .field = "axis",
                               .expected = "at most " + std::to_string(kMaxBatchItems) + " items"},
                  "too many items in the batch");
    count *= axis.values.size();
  }

  // Each value's JSON form once, not once per item.
  std::vector<std::vector<nlohmann::json>> json_values(batch.axes.size());
  for (std::size_t a = 0; a < batch.axes.size(); ++a) {
    const BatchAxis& axis = batch.axes[a];
    for (std::size_t v = 0; v < axis.values.size(); ++v)
      json_values[a].push_back(detail::toml_to_json(
          *axis.values.get(v), file, axis.where.field + " values[" + std::to_string(v) + "]"));
  }

  std::vector<BatchItem> items;
  items.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    BatchItem item;
    item.index = k + 1;
    item.id = four_digit_id(item.index);
    item.folder = item.id;
    item.scene = batch.base_scene;
    item.settings.resize(batch.axes.size());
    std::size_t rest = k;
    for (std::size_t a = batch.axes.size(); a-- > 0;) {
      const BatchAxis& axis = batch.axes[a];
      const std::size_t v = rest % axis.values.size();
      rest /= axis.values.size();
      AxisSetting& setting = item.settings[a];
      setting.key = axis.key;
      setting.label = axis.label;
      setting.value = json_values[a][v];
      setting.named = !axis.names.empty();
      setting.name = setting.named ? axis.names[v] : value_text(setting.value);
      // toml++ copies the node (deeply, type and all) into the table.
      detail::parent_table(item.scene, axis, batch.scene_file)
          .insert_or_assign(axis.key_path.back(), *axis.values.get(v));
    }
    for (const auto& setting : item.settings)
      if (setting.named)
        item.folder += "_" + setting.name;
    items.push_back(std::move(item));
  }
  return items;
}

}  // namespace rv::batch
