// Dotted key paths: the subset of TOML's dotted keys (TOML v1.0.0, "Keys") that axis keys
// use — bare parts (A-Za-z0-9_-) and basic-string parts without escapes, joined by dots.
#include "key_path.hpp"

#include <algorithm>

#include "rv/core/error.hpp"
#include "rv/core/toml_reader.hpp"

namespace rv::batch {
namespace {

bool is_bare_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

bool is_bare_key(const std::string& part) {
  return !part.empty() && std::all_of(part.begin(), part.end(), is_bare_char);
}

}  // namespace

std::vector<std::string> split_key_path(const std::string& key, ErrorContext where) {
  where.expected =
      "a dotted key path of bare keys (letters, digits, '_', '-') or \"quoted\" parts, e.g. "
      "vehicle.camouflage.coatings";
  where.got = quote_for_message(key);
  std::vector<std::string> parts;
  std::size_t i = 0;
  while (true) {
    std::string part;
    if (i < key.size() && key[i] == '"') {
      const std::size_t close = key.find('"', i + 1);
      if (close == std::string::npos || close == i + 1)
        throw Error(where, "malformed key path (an unclosed or empty quoted part)");
      part = key.substr(i + 1, close - i - 1);
      if (std::any_of(part.begin(), part.end(),
                      [](char c) { return c == '\\' || static_cast<unsigned char>(c) < 0x20; }))
        throw Error(where, "malformed key path (escapes and control characters are not supported)");
      i = close + 1;
    } else {
      const std::size_t start = i;
      while (i < key.size() && is_bare_char(key[i]))
        ++i;
      if (i == start)
        throw Error(where, key.empty() ? "empty key path" : "malformed key path (an empty part)");
      part = key.substr(start, i - start);
    }
    parts.push_back(std::move(part));
    if (i == key.size())
      return parts;
    if (key[i] != '.')
      throw Error(where, "malformed key path");
    ++i;
  }
}

namespace detail {

std::string join_key_path(const std::vector<std::string>& parts, std::size_t count) {
  std::string text;
  for (std::size_t i = 0; i < count && i < parts.size(); ++i) {
    if (i > 0)
      text += '.';
    text += is_bare_key(parts[i]) ? parts[i] : "\"" + parts[i] + "\"";
  }
  return text;
}

namespace {

template <typename Table>
Table& walk_to_parent(Table& scene, const BatchAxis& axis,
                      const std::filesystem::path& scene_file) {
  Table* table = &scene;
  for (std::size_t depth = 0; depth + 1 < axis.key_path.size(); ++depth) {
    auto* node = table->get(axis.key_path[depth]);
    auto* child = node ? node->as_table() : nullptr;
    if (!child) {
      ErrorContext where = axis.where;
      where.expected = "a key whose parent table is in the base scene";
      where.got = quote_for_message(axis.key);
      const std::string parent = join_key_path(axis.key_path, depth + 1);
      throw Error(std::move(where), "the base scene '" + scene_file.string() +
                                        (node ? "' has '" + parent + "', but it is not a table"
                                              : "' has no table [" + parent + "]"));
    }
    table = child;
  }
  return *table;
}

}  // namespace

const toml::table& parent_table(const toml::table& scene, const BatchAxis& axis,
                                const std::filesystem::path& scene_file) {
  return walk_to_parent(scene, axis, scene_file);
}

toml::table& parent_table(toml::table& scene, const BatchAxis& axis,
                          const std::filesystem::path& scene_file) {
  return walk_to_parent(scene, axis, scene_file);
}

}  // namespace detail
}  // namespace rv::batch
