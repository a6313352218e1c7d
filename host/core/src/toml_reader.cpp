#include "rv/core/toml_reader.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace rv {
namespace detail {

// What the reader knows about one table of the document: which keys were asked for (in the
// order they were first asked, which is the order messages list them in).
struct TomlTableState {
  const toml::table* table = nullptr;
  std::string path;
  std::vector<std::string> known;

  void mark_known(std::string_view key) {
    if (std::find(known.begin(), known.end(), key) == known.end())
      known.emplace_back(key);
  }
  bool is_known(std::string_view key) const {
    return std::find(known.begin(), known.end(), key) != known.end();
  }
};

struct TomlDocument {
  std::string file;
  toml::table root;
  std::map<const toml::table*, std::unique_ptr<TomlTableState>> states;

  TomlTableState* state_for(const toml::table& table, std::string path) {
    auto& slot = states[&table];
    if (!slot) {
      slot = std::make_unique<TomlTableState>();
      slot->table = &table;
      slot->path = std::move(path);
    }
    return slot.get();
  }
  const TomlTableState* find_state(const toml::table& table) const {
    const auto it = states.find(&table);
    return it == states.end() ? nullptr : it->second.get();
  }
};

}  // namespace detail

namespace {

using detail::TomlDocument;
using detail::TomlTableState;

std::string format_number(double value) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

bool is_bare_key(std::string_view key) {
  return !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

std::string join_path(const std::string& parent, std::string_view key) {
  const std::string part = is_bare_key(key) ? std::string(key) : "\"" + std::string(key) + "\"";
  return parent.empty() ? part : parent + "." + part;
}

ErrorContext context_at(const std::string& file, const toml::source_region& source,
                        std::string field) {
  ErrorContext context;
  context.file = file;
  if (source.begin.line > 0) {
    context.line = static_cast<int>(source.begin.line);
    if (source.begin.column > 0)
      context.column = static_cast<int>(source.begin.column);
  }
  context.field = std::move(field);
  return context;
}

// "a string 'five'", "a float (2.5)", "a table", ... for "got" in type errors.
std::string describe_node(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string " + quote_for_message(**node.as_string());
    case toml::node_type::integer:
      return "an integer (" + std::to_string(**node.as_integer()) + ")";
    case toml::node_type::floating_point:
      return "a float (" + format_number(**node.as_floating_point()) + ")";
    case toml::node_type::boolean:
      return std::string("a boolean (") + (**node.as_boolean() ? "true)" : "false)");
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

template <typename T>
std::string type_name() {
  if constexpr (std::is_same_v<T, bool>)
    return "a boolean";
  else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>)
    return "an integer";
  else if constexpr (std::is_same_v<T, double>)
    return "a number";
  else if constexpr (std::is_same_v<T, std::string>)
    return "a string";
  else {
    using E = typename T::value_type;
    if constexpr (std::is_same_v<E, bool>)
      return "an array of booleans";
    else if constexpr (std::is_same_v<E, int> || std::is_same_v<E, std::int64_t>)
      return "an array of integers";
    else if constexpr (std::is_same_v<E, double>)
      return "an array of numbers";
    else
      return "an array of strings";
  }
}

[[noreturn]] void throw_type_error(const std::string& file, const toml::node& node,
                                   std::string field, std::string expected) {
  ErrorContext context = context_at(file, node.source(), std::move(field));
  context.expected = std::move(expected);
  context.got = describe_node(node);
  throw Error(std::move(context), "wrong type");
}

template <typename T>
T convert_scalar(const std::string& file, const toml::node& node, const std::string& field) {
  if constexpr (std::is_same_v<T, bool>) {
    if (const auto* value = node.as_boolean())
      return **value;
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (const auto* value = node.as_string())
      return **value;
  } else if constexpr (std::is_same_v<T, std::int64_t>) {
    if (const auto* value = node.as_integer())
      return **value;
  } else if constexpr (std::is_same_v<T, int>) {
    if (const auto* value = node.as_integer()) {
      const std::int64_t number = **value;
      if (number < std::numeric_limits<int>::min() || number > std::numeric_limits<int>::max()) {
        ErrorContext context = context_at(file, node.source(), field);
        context.expected = "an integer in [" + std::to_string(std::numeric_limits<int>::min()) +
                           ", " + std::to_string(std::numeric_limits<int>::max()) + "]";
        context.got = std::to_string(number);
        throw Error(std::move(context), "out of range");
      }
      return static_cast<int>(number);
    }
  } else if constexpr (std::is_same_v<T, double>) {
    // Integers are accepted where a number is expected: "window_ms = 35" is natural.
    if (const auto* value = node.as_integer())
      return static_cast<double>(**value);
    if (const auto* value = node.as_floating_point()) {
      const double number = **value;
      if (!std::isfinite(number)) {
        ErrorContext context = context_at(file, node.source(), field);
        context.expected = "a finite number";
        context.got = format_number(number);
        throw Error(std::move(context), "non-finite number");
      }
      return number;
    }
  }
  throw_type_error(file, node, field, type_name<T>());
}

template <typename T>
T convert(const std::string& file, const toml::node& node, const std::string& field) {
  if constexpr (is_toml_scalar_v<T>) {
    return convert_scalar<T>(file, node, field);
  } else {
    using E = typename T::value_type;
    const auto* array = node.as_array();
    if (!array)
      throw_type_error(file, node, field, type_name<T>());
    T values;
    values.reserve(array->size());
    for (std::size_t i = 0; i < array->size(); ++i) {
      values.push_back(
          convert_scalar<E>(file, *array->get(i), field + "[" + std::to_string(i) + "]"));
    }
    return values;
  }
}

// Keys of a table sorted by where they appear in the file.
std::vector<std::pair<const toml::key*, const toml::node*>> in_source_order(
    const toml::table& table) {
  std::vector<std::pair<const toml::key*, const toml::node*>> entries;
  for (const auto& [key, node] : table)
    entries.emplace_back(&key, &node);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    const auto& pa = a.first->source().begin;
    const auto& pb = b.first->source().begin;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });
  return entries;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The closest of `candidates` to `key` if it is a likely misspelling (at most 2 edits, and
// fewer than half the length), else nullptr.
const std::string* closest_spelling(std::string_view key,
                                    const std::vector<std::string>& candidates) {
  const std::string* best = nullptr;
  std::size_t best_distance = 3;
  for (const auto& name : candidates) {
    const std::size_t distance = edit_distance(key, name);
    if (distance < best_distance && distance < std::max<std::size_t>(name.size() / 2, 1)) {
      best = &name;
      best_distance = distance;
    }
  }
  return best;
}

// An unread key anywhere in the document whose dotted path is a near miss of `missing_path`
// ("sensor.gnss" for "sensors.gnss": a misspelt table header puts the typo at another level
// than the missing key). The nearest, first in source order among equals.
struct NearMiss {
  std::string path;
  toml::source_position position;
};
void find_near_miss(const TomlDocument& document, const toml::table& table,
                    const TomlTableState* state, const std::string& prefix,
                    std::string_view missing_path, std::optional<NearMiss>& best,
                    std::size_t& best_distance) {
  for (const auto& [key, node] : in_source_order(table)) {
    const std::string path =
        prefix.empty() ? std::string(key->str()) : prefix + "." + std::string(key->str());
    const bool known = state != nullptr && state->is_known(key->str());
    if (!known && path != missing_path) {
      const std::size_t distance = edit_distance(path, missing_path);
      if (distance < best_distance &&
          distance < std::max<std::size_t>(missing_path.size() / 2, 1)) {
        best = NearMiss{path, key->source().begin};
        best_distance = distance;
      }
    }
    if (const auto* child = node->as_table())
      find_near_miss(document, *child, document.find_state(*child), path, missing_path, best,
                     best_distance);
  }
}

// A missing key and a present, unread key that is a near miss of it ("chipp" for "chip") is
// most likely a typo: the error then points at the typo and says so. A near miss elsewhere in
// the document (a misspelt table header, "[sensor.gnss]" for "[sensors.gnss]") is reported as
// the unknown key it is, at its own line (issue 22: it was "missing required table" at the
// next table's line).
[[noreturn]] void throw_missing(const TomlDocument& document, const TomlTableState& state,
                                ErrorContext where, std::string_view missing,
                                std::string description) {
  const std::string& file = document.file;
  const std::vector<std::string> target{std::string(missing)};
  for (const auto& [key, node] : in_source_order(*state.table)) {
    if (state.is_known(key->str()) || !closest_spelling(key->str(), target))
      continue;
    const ErrorContext at_typo = context_at(file, key->source(), {});
    where.line = at_typo.line;
    where.column = at_typo.column;
    description += " (found '" + std::string(key->str()) + "', a misspelling?)";
    throw Error(std::move(where), std::move(description));
  }
  std::optional<NearMiss> near;
  std::size_t distance = 3;
  find_near_miss(document, document.root, document.find_state(document.root), "", where.field, near,
                 distance);
  if (near) {
    ErrorContext at =
        context_at(file, toml::source_region{near->position, near->position, {}}, near->path);
    at.expected = "[" + where.field + "] (" + description + ")";
    throw Error(std::move(at), "unknown key (did you mean '" + where.field + "'?)");
  }
  throw Error(std::move(where), std::move(description));
}

struct UnknownKey {
  toml::source_position position;
  const TomlTableState* state;
  std::string key;
};

void collect_unknown(const TomlDocument& document, const TomlTableState& state,
                     std::optional<UnknownKey>& first) {
  auto consider = [&first](UnknownKey candidate) {
    const auto& p = candidate.position;
    if (!first || p.line < first->position.line ||
        (p.line == first->position.line && p.column < first->position.column)) {
      first = std::move(candidate);
    }
  };
  for (const auto& [key, node] : *state.table) {
    if (!state.is_known(key.str())) {
      consider({key.source().begin, &state, std::string(key.str())});
      continue;
    }
    if (const auto* table = node.as_table()) {
      if (const auto* child = document.find_state(*table))
        collect_unknown(document, *child, first);
    } else if (const auto* array = node.as_array()) {
      for (const auto& element : *array) {
        if (const auto* element_table = element.as_table()) {
          if (const auto* child = document.find_state(*element_table)) {
            collect_unknown(document, *child, first);
          }
        }
      }
    }
  }
}

}  // namespace

NumberRange NumberRange::closed(double min, double max, std::string unit) {
  NumberRange range;
  range.min = min;
  range.max = max;
  range.unit = std::move(unit);
  return range;
}

NumberRange NumberRange::positive(double max, std::string unit) {
  NumberRange range = closed(0.0, max, std::move(unit));
  range.min_open = true;
  return range;
}

bool NumberRange::contains(double value) const noexcept {
  const bool above_min = min_open ? value > min : value >= min;
  const bool below_max = max_open ? value < max : value <= max;
  return above_min && below_max;
}

std::string NumberRange::describe() const {
  std::string text = "a number in ";
  text += (min_open ? "(" : "[") + format_number(min) + ", " + format_number(max) +
          (max_open ? ")" : "]");
  if (!unit.empty())
    text += " " + unit;
  return text;
}

std::string quote_for_message(std::string_view text) {
  constexpr std::size_t kMaxShown = 60;
  if (text.size() > kMaxShown)
    return "'" + std::string(text.substr(0, kMaxShown)) + "...'";
  return "'" + std::string(text) + "'";
}

TomlTable::TomlTable(std::shared_ptr<TomlDocument> document, TomlTableState* state)
    : document_(std::move(document)), state_(state) {}

TomlTable TomlTable::parse_string(std::string_view text, std::string file_name) {
  auto document = std::make_shared<TomlDocument>();
  document->file = std::move(file_name);
  try {
    document->root = toml::parse(text, document->file);
  } catch (const toml::parse_error& error) {
    throw Error(context_at(document->file, error.source(), {}), std::string(error.description()));
  }
  TomlTableState* state = document->state_for(document->root, {});
  return TomlTable(std::move(document), state);
}

TomlTable TomlTable::parse_file(const std::filesystem::path& path) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) {
    throw Error("cannot read '" + path.string() + "': it is a directory");
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream)
    throw_system_error(errno, "cannot open '" + path.string() + "'");
  std::ostringstream text;
  text << stream.rdbuf();
  if (stream.bad())
    throw_system_error(errno, "cannot read '" + path.string() + "'");
  return parse_string(text.str(), path.string());
}

const std::string& TomlTable::file() const noexcept {
  return document_->file;
}
const std::string& TomlTable::path() const noexcept {
  return state_->path;
}
std::string TomlTable::field(std::string_view key) const {
  return join_path(state_->path, key);
}

bool TomlTable::contains(std::string_view key) const {
  return state_->table->contains(key);
}

std::vector<std::string> TomlTable::keys() const {
  std::vector<std::string> names;
  for (const auto& [key, node] : in_source_order(*state_->table))
    names.emplace_back(key->str());
  return names;
}

template <TomlValue T>
std::optional<T> TomlTable::optional(std::string_view key) const {
  state_->mark_known(key);
  const toml::node* node = state_->table->get(key);
  if (!node)
    return std::nullopt;
  return convert<T>(document_->file, *node, field(key));
}

template <TomlValue T>
T TomlTable::required(std::string_view key) const {
  auto value = optional<T>(key);
  if (!value) {
    ErrorContext where = context();
    where.field = field(key);
    where.expected = type_name<T>();
    throw_missing(*document_, *state_, std::move(where), key, "missing required key");
  }
  return std::move(*value);
}

#define RV_INSTANTIATE_TOML_VALUE(T)                                        \
  template std::optional<T> TomlTable::optional<T>(std::string_view) const; \
  template T TomlTable::required<T>(std::string_view) const;
RV_INSTANTIATE_TOML_VALUE(bool)
RV_INSTANTIATE_TOML_VALUE(int)
RV_INSTANTIATE_TOML_VALUE(std::int64_t)
RV_INSTANTIATE_TOML_VALUE(double)
RV_INSTANTIATE_TOML_VALUE(std::string)
RV_INSTANTIATE_TOML_VALUE(std::vector<bool>)
RV_INSTANTIATE_TOML_VALUE(std::vector<int>)
RV_INSTANTIATE_TOML_VALUE(std::vector<std::int64_t>)
RV_INSTANTIATE_TOML_VALUE(std::vector<double>)
RV_INSTANTIATE_TOML_VALUE(std::vector<std::string>)
#undef RV_INSTANTIATE_TOML_VALUE

std::optional<double> TomlTable::optional_double(std::string_view key,
                                                 const NumberRange& range) const {
  const auto value = optional<double>(key);
  if (value && !range.contains(*value))
    fail(key, "out of range", range.describe(), format_number(*value));
  return value;
}

double TomlTable::required_double(std::string_view key, const NumberRange& range) const {
  const double value = required<double>(key);
  if (!range.contains(value))
    fail(key, "out of range", range.describe(), format_number(value));
  return value;
}

double TomlTable::optional_double(std::string_view key, double default_value,
                                  const NumberRange& range) const {
  return optional_double(key, range).value_or(default_value);
}

std::optional<std::int64_t> TomlTable::optional_int(std::string_view key, std::int64_t min,
                                                    std::int64_t max) const {
  const auto value = optional<std::int64_t>(key);
  if (value && (*value < min || *value > max)) {
    fail(key, "out of range",
         "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]",
         std::to_string(*value));
  }
  return value;
}

std::int64_t TomlTable::required_int(std::string_view key, std::int64_t min,
                                     std::int64_t max) const {
  (void)required<std::int64_t>(key);  // "missing required key" with the expected type
  return *optional_int(key, min, max);
}

std::int64_t TomlTable::optional_int(std::string_view key, std::int64_t default_value,
                                     std::int64_t min, std::int64_t max) const {
  return optional_int(key, min, max).value_or(default_value);
}

namespace {
std::string one_of(std::initializer_list<std::string_view> allowed) {
  std::string text = "one of ";
  bool first = true;
  for (const auto name : allowed) {
    text += (first ? "" : ", ") + std::string(name);
    first = false;
  }
  return text;
}
}  // namespace

std::string TomlTable::optional_choice(std::string_view key, std::string_view default_value,
                                       std::initializer_list<std::string_view> allowed) const {
  auto value = optional<std::string>(key);
  if (!value)
    return std::string(default_value);
  if (std::find(allowed.begin(), allowed.end(), *value) == allowed.end()) {
    fail(key, "unknown value", one_of(allowed), quote_for_message(*value));
  }
  return std::move(*value);
}

std::string TomlTable::required_choice(std::string_view key,
                                       std::initializer_list<std::string_view> allowed) const {
  (void)required<std::string>(key);
  return optional_choice(key, {}, allowed);
}

std::optional<TomlTable> TomlTable::optional_table(std::string_view key) const {
  state_->mark_known(key);
  const toml::node* node = state_->table->get(key);
  if (!node)
    return std::nullopt;
  const auto* table = node->as_table();
  if (!table)
    throw_type_error(document_->file, *node, field(key), "a table");
  return TomlTable(document_, document_->state_for(*table, field(key)));
}

TomlTable TomlTable::table(std::string_view key) const {
  auto child = optional_table(key);
  if (!child) {
    ErrorContext where = context();
    where.field = field(key);
    where.expected = "a table [" + field(key) + "]";
    throw_missing(*document_, *state_, std::move(where), key, "missing required table");
  }
  return std::move(*child);
}

std::vector<TomlTable> TomlTable::array_of_tables(std::string_view key) const {
  state_->mark_known(key);
  std::vector<TomlTable> tables;
  const toml::node* node = state_->table->get(key);
  if (!node)
    return tables;
  const auto* array = node->as_array();
  if (!array)
    throw_type_error(document_->file, *node, field(key),
                     "an array of tables [[" + field(key) + "]]");
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = *array->get(i);
    const std::string element_path = field(key) + "[" + std::to_string(i) + "]";
    const auto* table = element.as_table();
    if (!table)
      throw_type_error(document_->file, element, element_path, "a table");
    tables.push_back(TomlTable(document_, document_->state_for(*table, element_path)));
  }
  return tables;
}

std::vector<std::pair<std::string, TomlTable>> TomlTable::subtables() const {
  std::vector<std::pair<std::string, TomlTable>> children;
  for (const auto& [key, node] : in_source_order(*state_->table)) {
    children.emplace_back(std::string(key->str()), table(key->str()));
  }
  return children;
}

void TomlTable::forbid(std::string_view key, std::string_view reason) const {
  if (contains(key))
    fail(key, "not allowed: " + std::string(reason));
}

ErrorContext TomlTable::context(std::string_view key) const {
  if (const toml::node* node = state_->table->get(key)) {
    return context_at(document_->file, node->source(), field(key));
  }
  ErrorContext where = context();
  where.field = field(key);
  return where;
}

ErrorContext TomlTable::context() const {
  // The root's own position (1:1) says nothing useful; name only the file.
  if (state_->path.empty())
    return context_at(document_->file, {}, {});
  return context_at(document_->file, state_->table->source(), state_->path);
}

void TomlTable::fail(std::string_view key, std::string description, std::string expected,
                     std::string got) const {
  ErrorContext where = context(key);
  where.expected = std::move(expected);
  where.got = std::move(got);
  throw Error(std::move(where), std::move(description));
}

void TomlTable::finish() const {
  std::optional<UnknownKey> first;
  collect_unknown(*document_, *state_, first);
  if (!first)
    return;

  const auto& known = first->state->known;
  std::string description = "unknown key";
  if (const std::string* best = closest_spelling(first->key, known))
    description += " (did you mean '" + *best + "'?)";

  ErrorContext where;
  where.file = document_->file;
  where.line = static_cast<int>(first->position.line);
  where.column = static_cast<int>(first->position.column);
  where.field = join_path(first->state->path, first->key);
  if (known.empty()) {
    where.expected = "no keys here";
  } else {
    where.expected = "one of";
    for (std::size_t i = 0; i < known.size(); ++i)
      where.expected += (i ? ", " : " ") + known[i];
  }
  throw Error(std::move(where), std::move(description));
}

}  // namespace rv
