#include "rv/core/parse.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace rv {

std::string_view trim(std::string_view text) noexcept {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos)
    return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

double parse_finite_double(std::string_view text, ErrorContext context) {
  const std::string_view body = trim(text);
  double value = 0.0;
  const char* begin = body.data();
  const char* end = body.data() + body.size();
  // from_chars rejects a leading '+'; accept it as people write it.
  if (begin != end && *begin == '+')
    ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  context.got = "'" + std::string(text) + "'";
  if (body.empty() || ec != std::errc() || ptr != end) {
    context.expected = "a number";
    throw Error(std::move(context), "malformed number");
  }
  if (!std::isfinite(value)) {
    context.expected = "a finite number";
    throw Error(std::move(context), "non-finite number");
  }
  return value;
}

std::vector<double> parse_double_list(std::string_view text, std::size_t count,
                                      ErrorContext context) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    const auto item = text.substr(start, comma == std::string_view::npos ? comma : comma - start);
    values.push_back(parse_finite_double(item, context));
    if (comma == std::string_view::npos)
      break;
    start = comma + 1;
  }
  if (values.size() != count) {
    context.expected = std::to_string(count) + " comma-separated numbers";
    context.got = "'" + std::string(text) + "' (" + std::to_string(values.size()) + ")";
    throw Error(std::move(context), "wrong number of values");
  }
  return values;
}

}  // namespace rv
