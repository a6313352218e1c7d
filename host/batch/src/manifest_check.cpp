// Checks of what goes into a manifest (rv/batch/manifest.hpp): anything the files could not
// hold faithfully is an error here, before either file is written.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "manifest_common.hpp"
#include "rv/core/error.hpp"

namespace rv::batch {
namespace {

[[noreturn]] void reject(const std::string& item_id, const std::string& field,
                         const std::string& description, std::string expected, std::string got) {
  throw Error(ErrorContext{.field = "item " + item_id + " " + field,
                           .expected = std::move(expected),
                           .got = std::move(got)},
              description);
}

void check_numbers(const nlohmann::json& value, const std::string& path, const std::string& id) {
  const std::string expected = "finite numbers or booleans, in objects or arrays";
  if (value.is_object() || value.is_array()) {
    std::size_t i = 0;
    for (auto it = value.begin(); it != value.end(); ++it, ++i) {
      const std::string key = value.is_object() ? it.key() : std::to_string(i);
      if (key.empty())
        reject(id, path, "empty key in numbers", expected, "''");
      check_numbers(*it, path + "." + key, id);
    }
  } else if (value.is_number_float()) {
    if (!std::isfinite(value.get<double>()))
      reject(id, path, "non-finite number", "a finite number",
             std::isnan(value.get<double>()) ? "nan" : "inf");
  } else if (!value.is_number() && !value.is_boolean()) {
    reject(id, path, "not a number", expected,
           value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  }
}

bool is_role_name(const std::string& role) {
  return !role.empty() && std::all_of(role.begin(), role.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

}  // namespace

const char* to_string(ItemStatus status) noexcept {
  switch (status) {
    case ItemStatus::pending:
      return "pending";
    case ItemStatus::ok:
      return "ok";
    case ItemStatus::failed:
      return "failed";
  }
  return "pending";
}

void check_item_result(const ItemResult& result, const std::string& item_id) {
  if (result.status != ItemStatus::pending && result.status != ItemStatus::ok &&
      result.status != ItemStatus::failed)
    reject(item_id, "status", "unknown status", "pending, ok or failed",
           std::to_string(static_cast<int>(result.status)));
  if (result.status == ItemStatus::failed && result.message.empty())
    reject(item_id, "message", "a failed item without a message", "why it failed", "''");
  for (const auto& [role, path] : result.outputs) {
    if (!is_role_name(role))
      reject(item_id, "outputs", "unusable output role", "A-Z a-z 0-9 _ only", "'" + role + "'");
    const std::filesystem::path relative(path);
    const bool climbs = std::any_of(relative.begin(), relative.end(),
                                    [](const std::filesystem::path& part) { return part == ".."; });
    if (path.empty() || relative.is_absolute() || climbs)
      reject(item_id, "outputs." + role, "unusable output path",
             "a path relative to the output folder, inside it", "'" + path + "'");
  }
  if (!result.numbers.is_object())
    reject(item_id, "numbers", "numbers are not an object", "a JSON object",
           result.numbers.type_name());
  check_numbers(result.numbers, "numbers", item_id);
  // {"a.b": 1, "a": {"b": 2}} would give two values for one CSV column.
  auto leaves = detail::flatten_numbers(result.numbers);
  std::sort(leaves.begin(), leaves.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  for (std::size_t i = 1; i < leaves.size(); ++i)
    if (leaves[i].first == leaves[i - 1].first)
      reject(item_id, "numbers." + leaves[i].first, "two numbers with one dotted name",
             "names that stay distinct when flattened", "'" + leaves[i].first + "'");
}

namespace detail {

void check_manifest_inputs(const BatchFile& batch, const std::vector<BatchItem>& items,
                           const std::vector<ItemResult>& results) {
  if (items.size() != results.size())
    throw Error(ErrorContext{.file = batch.file.string(),
                             .expected = std::to_string(items.size()) + " results, one per item",
                             .got = std::to_string(results.size())},
                "manifest: results do not match the items");
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].index != i + 1 || items[i].settings.size() != batch.axes.size())
      throw Error(
          ErrorContext{.file = batch.file.string(),
                       .expected = "the items of expand(batch), in order",
                       .got = "item " + items[i].id + " at position " + std::to_string(i + 1)},
          "manifest: items out of order or not of this batch");
    check_item_result(results[i], items[i].id);
  }
}

namespace {
void flatten_into(const nlohmann::json& value, const std::string& prefix,
                  std::vector<std::pair<std::string, nlohmann::json>>& leaves) {
  if (value.is_object() || value.is_array()) {
    std::size_t i = 0;
    for (auto it = value.begin(); it != value.end(); ++it, ++i) {
      const std::string key = value.is_object() ? it.key() : std::to_string(i);
      flatten_into(*it, prefix.empty() ? key : prefix + "." + key, leaves);
    }
  } else {
    leaves.emplace_back(prefix, value);
  }
}
}  // namespace

std::vector<std::pair<std::string, nlohmann::json>> flatten_numbers(const nlohmann::json& numbers) {
  std::vector<std::pair<std::string, nlohmann::json>> leaves;
  flatten_into(numbers, "", leaves);
  return leaves;
}

}  // namespace detail
}  // namespace rv::batch
