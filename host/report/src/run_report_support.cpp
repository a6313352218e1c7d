// Reading a run folder and turning JSON values into report text (run_report_support.hpp),
// and the two number formats of rv/report/run_report.hpp.
#include "run_report_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <system_error>
#include <utility>

#include "rv/core/error.hpp"
#include "rv/report/run_report.hpp"

namespace rv::report {
namespace {

std::string printf_double(const char* format, int precision, double value) {
  char buffer[64];
  const int n = std::snprintf(buffer, sizeof buffer, format, precision, value);
  return std::string(
      buffer, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof buffer) - 1)));
}

void require_finite(double value, const char* what) {
  if (!std::isfinite(value))
    throw Error({.field = what,
                 .expected = "a finite number",
                 .got = std::isnan(value) ? "NaN" : "infinity"},
                "cannot print a non-finite number in a report");
}

}  // namespace

std::string format_report_number(double value) {
  require_finite(value, "value");
  const double magnitude = std::abs(value);
  if (value == std::floor(value) && magnitude < 1e15)
    return printf_double("%.*f", 0, value);
  if (magnitude >= 1e-3 && magnitude < 1e6) {
    // 4 significant digits: decimals = 3 - floor(log10 |v|), at least 0.
    const int exponent = static_cast<int>(std::floor(std::log10(magnitude)));
    return printf_double("%.*f", std::max(0, 3 - exponent), value);
  }
  return printf_double("%.*e", 3, value);
}

std::string format_report_value_sigma(double value, double sigma) {
  require_finite(value, "value");
  require_finite(sigma, "sigma");
  if (sigma < 0.0)
    throw Error({.field = "sigma",
                 .expected = "a standard uncertainty >= 0",
                 .got = format_report_number(sigma)},
                "negative uncertainty");
  if (sigma == 0.0)
    return format_report_number(value) + " ± 0";
  // Two significant digits of sigma fix the last decimal of both (GUM 7.2.6).
  const int decimals = 1 - static_cast<int>(std::floor(std::log10(sigma)));
  if (decimals < 0)
    return printf_double("%.*f", 0, value) + " ± " + printf_double("%.*f", 0, sigma);
  if (decimals > 9)
    return printf_double("%.*e", 3, value) + " ± " + printf_double("%.*e", 1, sigma);
  return printf_double("%.*f", decimals, value) + " ± " + printf_double("%.*f", decimals, sigma);
}

namespace detail {
namespace {

std::string inline_array(const json& array) {
  constexpr std::size_t kShown = 6;  // longer arrays (spectra, traces) show their head
  std::string text = "[";
  for (std::size_t i = 0; i < std::min(array.size(), kShown); ++i) {
    if (i > 0)
      text += ", ";
    text += array[i].is_structured() ? std::string("…") : cell(&array[i]);
  }
  if (array.size() > kShown)
    text += ", … (" + std::to_string(array.size()) + " values)";
  return text + "]";
}

}  // namespace

RunFolder::RunFolder(std::filesystem::path run_dir, std::filesystem::path report_dir)
    : run_dir_(std::move(run_dir)), report_dir_(std::move(report_dir)) {
  if (report_dir_.empty())
    report_dir_ = run_dir_;
}

bool RunFolder::exists(const std::string& relative) const {
  std::error_code ec;
  return std::filesystem::is_regular_file(run_dir_ / relative, ec);
}

std::string RunFolder::href(const std::string& relative) const {
  const auto target = std::filesystem::absolute(run_dir_ / relative).lexically_normal();
  const auto base = std::filesystem::absolute(report_dir_).lexically_normal();
  const auto link = target.lexically_relative(base);
  return link.empty() ? std::filesystem::path(relative).generic_string() : link.generic_string();
}

std::optional<json> RunFolder::load(const std::string& relative) const {
  const auto path = run_dir_ / relative;
  if (!exists(relative))
    return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Error({.file = path.string()}, "cannot open the run artefact");
  json value;
  try {
    value = json::parse(in);
  } catch (const json::exception& error) {
    // parse_error for bad syntax, out_of_range for a number that overflows a double (1e999):
    // nlohmann::json never yields NaN or infinity, so no non-finite number reaches the page.
    throw Error({.file = path.string(), .expected = "a JSON document", .got = error.what()},
                "malformed run artefact");
  }
  return value;
}

std::vector<std::string> RunFolder::all_files() const {
  std::vector<std::string> names;
  std::error_code ec;
  if (!std::filesystem::is_directory(run_dir_, ec))
    return names;
  const auto options = std::filesystem::directory_options::skip_permission_denied;
  for (auto it = std::filesystem::recursive_directory_iterator(run_dir_, options, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_regular_file(ec))
      names.push_back(it->path().lexically_relative(run_dir_).generic_string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

const json* find(const json& root, std::initializer_list<std::string_view> keys) {
  const json* node = &root;
  for (const auto key : keys) {
    if (!node->is_object())
      return nullptr;
    const auto it = node->find(std::string(key));
    if (it == node->end())
      return nullptr;
    node = &*it;
  }
  return node;
}

std::string cell(const json* value) {
  if (value == nullptr || value->is_null())
    return std::string(kAbsent);
  if (value->is_boolean())
    return value->get<bool>() ? "yes" : "no";
  if (value->is_number_integer() || value->is_number_unsigned() || value->is_number_float())
    return format_report_number(value->get<double>());
  if (value->is_string())
    return value->get<std::string>();
  if (value->is_array())
    return inline_array(*value);
  constexpr std::size_t kLongest = 160;  // an object in a cell is a hint, not a table
  std::string text = value->dump();
  if (text.size() > kLongest)
    text = text.substr(0, kLongest) + "…";
  return text;
}

std::optional<double> number_at(const json* value) {
  if (value == nullptr || !value->is_number())
    return std::nullopt;
  return value->get<double>();
}

std::string cell_with_sigma(const json* value, const json* sigma) {
  const auto v = number_at(value);
  const auto s = number_at(sigma);
  if (v && s && *s >= 0.0)
    return format_report_value_sigma(*v, *s);
  return cell(value);
}

void add_image(HtmlSection& section, const RunFolder& run, const std::string& relative,
               std::string caption) {
  if (run.exists(relative)) {
    section.image(run.href(relative), std::move(caption));
  } else {
    mark_missing(section, relative);
  }
}

void mark_missing(HtmlSection& section, const std::string& relative) {
  section.missing.push_back(relative);
}

void add_json_tables(HtmlSection& section, const json& value, const std::string& caption) {
  if (!value.is_object()) {
    section.table({.caption = caption, .header = {"value"}, .rows = {{cell(&value)}}});
    return;
  }
  HtmlTable scalars{.caption = caption, .header = {"key", "value"}};
  std::vector<std::pair<std::string, const json*>> nested;
  for (const auto& [key, child] : value.items()) {
    const bool table_of_objects =
        child.is_array() && !child.empty() &&
        std::all_of(child.begin(), child.end(), [](const json& e) { return e.is_object(); });
    if (child.is_object() || table_of_objects) {
      nested.emplace_back(key, &child);
    } else {
      scalars.rows.push_back({key, cell(&child)});
    }
  }
  if (!scalars.rows.empty())
    section.table(std::move(scalars));
  for (const auto& [key, child] : nested) {
    const std::string title = caption.empty() ? key : caption + "." + key;
    if (child->is_object()) {
      add_json_tables(section, *child, title);
      continue;
    }
    // One column per key, in first-seen order.
    HtmlTable rows{.caption = title};
    std::set<std::string> seen;
    for (const auto& element : *child)
      for (const auto& [k, v] : element.items())
        if (seen.insert(k).second)
          rows.header.push_back(k);
    for (const auto& element : *child) {
      std::vector<std::string> row;
      for (const auto& k : rows.header)
        row.push_back(cell(find(element, {k})));
      rows.rows.push_back(std::move(row));
    }
    section.table(std::move(rows));
  }
}

}  // namespace detail
}  // namespace rv::report
