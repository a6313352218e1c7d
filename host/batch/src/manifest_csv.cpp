// manifest.csv: one RFC 4180 record per item (docs/formats/batch-file.md). Columns: id; per
// axis its label (the value's name, or the value) and, for named axes, LABEL.value; status;
// message; file.ROLE for every output role any item has; then every number any item has,
// flattened to dotted names. A cell an item has nothing for is empty.
#include <algorithm>
#include <map>

#include "manifest_common.hpp"
#include "rv/batch/csv.hpp"

namespace rv::batch {
namespace {

// Appends `name` to the columns unless present; returns its column index.
std::size_t add_column(std::vector<std::string>& columns, std::map<std::string, std::size_t>& index,
                       const std::string& name) {
  const auto [it, inserted] = index.emplace(name, columns.size());
  if (inserted)
    columns.push_back(name);
  return it->second;
}

}  // namespace

std::string manifest_csv(const BatchFile& batch, const std::vector<BatchItem>& items,
                         const std::vector<ItemResult>& results) {
  detail::check_manifest_inputs(batch, items, results);

  std::vector<std::string> columns;
  std::map<std::string, std::size_t> index;
  add_column(columns, index, "id");
  for (const auto& axis : batch.axes) {
    add_column(columns, index, axis.label);
    if (!axis.names.empty())
      add_column(columns, index, axis.label + ".value");
  }
  const std::size_t status_column = add_column(columns, index, "status");
  const std::size_t message_column = add_column(columns, index, "message");

  // Output roles in first-seen order over the items.
  for (const auto& result : results)
    for (const auto& [role, path] : result.outputs)
      add_column(columns, index, "file." + role);

  // Number columns in first-seen order. A flattened name that is already a column (e.g.
  // "range_m", also an axis label: the range set against the range measured) gets "result."
  // in front, as many times as it takes.
  std::map<std::string, std::string> number_column;  // flattened name → column
  std::vector<std::vector<std::pair<std::string, nlohmann::json>>> leaves(results.size());
  for (std::size_t i = 0; i < results.size(); ++i) {
    leaves[i] = detail::flatten_numbers(results[i].numbers);
    for (const auto& [name, value] : leaves[i]) {
      if (number_column.count(name))
        continue;
      std::string column = name;
      while (index.count(column))
        column = "result." + column;
      number_column.emplace(name, column);
      add_column(columns, index, column);
    }
  }

  std::string text = csv_record(columns);
  for (std::size_t i = 0; i < items.size(); ++i) {
    std::vector<std::string> row(columns.size());
    row[0] = items[i].id;
    for (std::size_t a = 0; a < batch.axes.size(); ++a) {
      const AxisSetting& setting = items[i].settings[a];
      row[index.at(batch.axes[a].label)] = setting.name;
      if (setting.named)
        row[index.at(batch.axes[a].label + ".value")] = value_text(setting.value);
    }
    row[status_column] = to_string(results[i].status);
    row[message_column] = results[i].message;
    for (const auto& [role, path] : results[i].outputs)
      row[index.at("file." + role)] = path;
    for (const auto& [name, value] : leaves[i])
      row[index.at(number_column.at(name))] = value_text(value);
    text += csv_record(row);
  }
  return text;
}

}  // namespace rv::batch
