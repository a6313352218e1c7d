#include "toml_json.hpp"

#include <cmath>
#include <cstdint>

namespace rv::batch::detail {

ErrorContext node_context(const toml::node& node, const std::string& file, std::string field) {
  ErrorContext where{.file = file, .field = std::move(field)};
  const auto& begin = node.source().begin;
  if (begin.line > 0) {
    where.line = static_cast<int>(begin.line);
    if (begin.column > 0)
      where.column = static_cast<int>(begin.column);
  }
  return where;
}

nlohmann::json toml_to_json(const toml::node& node, const std::string& file,
                            const std::string& field) {
  switch (node.type()) {
    case toml::node_type::string:
      return **node.as_string();
    case toml::node_type::integer:
      return static_cast<std::int64_t>(**node.as_integer());
    case toml::node_type::floating_point: {
      const double number = **node.as_floating_point();
      if (!std::isfinite(number)) {
        ErrorContext where = node_context(node, file, field);
        where.expected = "a finite number";
        where.got = std::isnan(number) ? "nan" : (number > 0 ? "inf" : "-inf");
        throw Error(std::move(where), "non-finite number");
      }
      return number;
    }
    case toml::node_type::boolean:
      return **node.as_boolean();
    case toml::node_type::array: {
      nlohmann::json array = nlohmann::json::array();
      const toml::array& elements = *node.as_array();
      for (std::size_t i = 0; i < elements.size(); ++i)
        array.push_back(
            toml_to_json(*elements.get(i), file, field + "[" + std::to_string(i) + "]"));
      return array;
    }
    case toml::node_type::table: {
      nlohmann::json object = nlohmann::json::object();
      for (const auto& [key, value] : *node.as_table())
        object[std::string(key.str())] =
            toml_to_json(value, file, field + "." + std::string(key.str()));
      return object;
    }
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time:
    case toml::node_type::none:
      break;
  }
  ErrorContext where = node_context(node, file, field);
  where.expected = "a number, string, boolean, array or inline table";
  where.got = "a date or time";
  throw Error(std::move(where), "unsupported value type");
}

}  // namespace rv::batch::detail
