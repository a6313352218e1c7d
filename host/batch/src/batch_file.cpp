// Reading a batch file (docs/formats/batch-file.md). The structure (which keys exist, their
// types, unknown keys) goes through rv::TomlTable like every hand-written TOML file; the
// axis values, which may be of any TOML type, are taken from a toml++ parse of the same
// text so that they keep that type.
#include "rv/batch/batch_file.hpp"

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "key_path.hpp"
#include "rv/core/toml_reader.hpp"
#include "toml_json.hpp"

namespace rv::batch {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path, const std::string& what) {
  std::error_code ignored;
  if (fs::is_directory(path, ignored))
    throw Error("cannot read " + what + " '" + path.string() + "': it is a directory");
  std::ifstream stream(path, std::ios::binary);
  if (!stream)
    throw_system_error(errno, "cannot open " + what + " '" + path.string() + "'");
  std::ostringstream text;
  text << stream.rdbuf();
  if (stream.bad())
    throw_system_error(errno, "cannot read " + what + " '" + path.string() + "'");
  return text.str();
}

// Item names become parts of folder names: no separators, no leading dot, nothing a shell
// or a spreadsheet would need quoted.
bool is_safe_name(const std::string& name) {
  return !name.empty() && name.front() != '.' && name.size() <= 64 &&
         std::all_of(name.begin(), name.end(), [](char c) {
           return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                  c == '_' || c == '-' || c == '.';
         });
}

// Column names the manifest's CSV uses itself (manifest.hpp); axis labels must not take them.
bool is_reserved_column(const std::string& column) {
  return column == "id" || column == "status" || column == "message" ||
         column.rfind("file.", 0) == 0 || column.rfind("result.", 0) == 0;
}

bool is_prefix_of(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  return a.size() <= b.size() && std::equal(a.begin(), a.end(), b.begin());
}

std::string where_text(const ErrorContext& where) {
  return where.file + (where.line ? ":" + std::to_string(*where.line) : std::string());
}

toml::table parse_base_scene(const fs::path& scene_file, const ErrorContext& named_at) {
  const std::string by = " (named by " + where_text(named_at) + ")";
  std::string text;
  try {
    text = read_text(scene_file, "base scene");
  } catch (const Error& error) {
    throw Error(std::string(error.what()) + by);
  }
  try {
    return toml::parse(text, scene_file.string());
  } catch (const toml::parse_error& error) {
    ErrorContext where{.file = scene_file.string()};
    if (error.source().begin.line > 0) {
      where.line = static_cast<int>(error.source().begin.line);
      where.column = static_cast<int>(error.source().begin.column);
    }
    throw Error(std::move(where),
                "syntax error in the base scene" + by + ": " + std::string(error.description()));
  }
}

BatchAxis read_axis(const TomlTable& table, const toml::table& raw, const std::string& file) {
  BatchAxis axis;
  axis.key = table.required<std::string>("key");
  axis.where = table.context("key");
  axis.key_path = split_key_path(axis.key, axis.where);
  axis.label = table.optional<std::string>("label", axis.key);
  if (axis.label.empty())
    table.fail("label", "empty label", "a non-empty manifest column name", "''");
  if (is_reserved_column(axis.label))
    table.fail("label", "reserved column name",
               "a name other than id, status, message, file.*, result.*",
               quote_for_message(axis.label));

  // `values` may hold any TOML type, which TomlTable's typed reads do not cover; asking for
  // it as strings records it as read (before the type check, which is what may throw here)
  // so that finish() does not call it unknown.
  try {
    (void)table.optional<std::vector<std::string>>("values");
  } catch (const Error&) {
  }
  const toml::node* values = raw.get("values");
  if (!values) {
    ErrorContext where = table.context();
    where.field = table.field("values");
    where.expected = "an array of the values this axis takes";
    throw Error(std::move(where), "missing required key");
  }
  const std::string values_field = table.field("values");
  if (!values->is_array()) {
    ErrorContext where = detail::node_context(*values, file, values_field);
    where.expected = "an array of the values this axis takes";
    where.got = "a single value (write [value] for one)";
    throw Error(std::move(where), "wrong type");
  }
  // Checked in the parsed document: a copied node does not keep its source position.
  const toml::array& parsed_values = *values->as_array();
  if (parsed_values.empty())
    table.fail("values", "no values", "at least one value", "[]");
  std::vector<nlohmann::json> seen;
  for (std::size_t i = 0; i < parsed_values.size(); ++i) {
    const std::string field = values_field + "[" + std::to_string(i) + "]";
    nlohmann::json value = detail::toml_to_json(*parsed_values.get(i), file, field);
    if (std::find(seen.begin(), seen.end(), value) != seen.end()) {
      ErrorContext where = detail::node_context(*parsed_values.get(i), file, field);
      where.expected = "each value once (a repeated value renders the same image twice)";
      where.got = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
      throw Error(std::move(where), "duplicate value");
    }
    seen.push_back(std::move(value));
  }
  axis.values = parsed_values;

  axis.names = table.optional<std::vector<std::string>>("names", {});
  if (!axis.names.empty() && axis.names.size() != axis.values.size())
    table.fail("names", "one name per value", std::to_string(axis.values.size()) + " names",
               std::to_string(axis.names.size()));
  if (table.contains("names") && axis.names.empty())
    table.fail("names", "no names", "one name per value (or no `names` key)", "[]");
  std::set<std::string> unique_names;
  for (const auto& name : axis.names) {
    if (!is_safe_name(name))
      table.fail("names", "unusable name",
                 "1 to 64 of A-Z a-z 0-9 _ - . not starting with '.' (names become folder names)",
                 quote_for_message(name));
    if (!unique_names.insert(name).second)
      table.fail("names", "duplicate name", "a different name for each value",
                 quote_for_message(name));
  }
  return axis;
}

// Keys, labels and the item count across axes.
void check_axes(const std::vector<BatchAxis>& axes, const std::string& file) {
  std::set<std::string> columns;
  for (std::size_t j = 0; j < axes.size(); ++j) {
    const BatchAxis& axis = axes[j];
    for (std::size_t i = 0; i < j; ++i) {
      const BatchAxis& earlier = axes[i];
      if (!is_prefix_of(earlier.key_path, axis.key_path) &&
          !is_prefix_of(axis.key_path, earlier.key_path))
        continue;
      ErrorContext where = axis.where;
      where.expected = "each scene key set by one axis only";
      where.got = quote_for_message(axis.key);
      throw Error(
          std::move(where),
          earlier.key_path == axis.key_path
              ? "duplicate axis key (also at " + where_text(earlier.where) + ")"
              : "axis key overlaps '" + earlier.key + "' (at " + where_text(earlier.where) + ")");
    }
    std::vector<std::string> own{axis.label};
    if (!axis.names.empty())
      own.push_back(axis.label + ".value");
    for (const auto& column : own) {
      if (!columns.insert(column).second) {
        ErrorContext where = axis.where;
        where.field = "axis[" + std::to_string(j) + "].label";
        where.expected = "a manifest column name no other axis uses";
        where.got = quote_for_message(column);
        throw Error(std::move(where), "duplicate manifest column");
      }
    }
  }

  // The product, stopped as soon as it passes the cap (no overflow however many axes).
  std::size_t count = 1;
  std::string product;
  bool too_many = false;
  for (const auto& axis : axes) {
    product += (product.empty() ? "" : " x ") + std::to_string(axis.values.size());
    if (!too_many && count > kMaxBatchItems / axis.values.size())
      too_many = true;
    if (!too_many)
      count *= axis.values.size();
  }
  if (too_many || count > kMaxBatchItems) {
    throw Error(ErrorContext{.file = file,
                             .field = "axis",
                             .expected = "at most " + std::to_string(kMaxBatchItems) + " items",
                             .got = product + " items"},
                "too many items in the batch");
  }
}

}  // namespace

std::size_t BatchFile::item_count() const noexcept {
  std::size_t count = axes.empty() ? 0 : 1;
  for (const auto& axis : axes)
    count *= axis.values.size();
  return count;
}

BatchFile read_batch_file(const std::filesystem::path& path) {
  const std::string text = read_text(path, "batch file");
  const std::string file = path.string();
  const TomlTable root = TomlTable::parse_string(text, file);
  const toml::table raw = toml::parse(text, file);  // cannot fail: the same text parsed above

  BatchFile batch;
  batch.file = path;
  const std::string scene = root.required<std::string>("scene");
  if (scene.empty())
    root.fail("scene", "empty path", "the base scene file, relative to the batch file", "''");
  batch.scene_file = (fs::path(scene).is_absolute() ? fs::path(scene) : path.parent_path() / scene)
                         .lexically_normal();
  batch.name = root.optional<std::string>("name", path.stem().string());
  if (batch.name.empty())
    root.fail("name", "empty name", "a non-empty batch name", "''");

  const std::vector<TomlTable> axis_tables = root.array_of_tables("axis");
  if (axis_tables.empty())
    root.fail("axis", "no axis", "at least one [[axis]] table with key and values", "none");
  const toml::array& raw_axes = *raw.get("axis")->as_array();
  for (std::size_t i = 0; i < axis_tables.size(); ++i)
    batch.axes.push_back(read_axis(axis_tables[i], *raw_axes.get(i)->as_table(), file));
  root.finish();

  check_axes(batch.axes, file);
  batch.base_scene = parse_base_scene(batch.scene_file, root.context("scene"));
  for (const auto& axis : batch.axes)
    (void)detail::parent_table(batch.base_scene, axis, batch.scene_file);
  return batch;
}

}  // namespace rv::batch
