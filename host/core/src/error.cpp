#include "rv/core/error.hpp"

#include <cstring>

namespace rv {

std::string format_error(const ErrorContext& context, const std::string& description) {
  std::string out;
  if (!context.file.empty()) {
    out += context.file;
    if (context.line) {
      out += ":" + std::to_string(*context.line);
      if (context.column)
        out += ":" + std::to_string(*context.column);
    }
    out += ": ";
  }
  if (!context.field.empty())
    out += "field '" + context.field + "': ";
  out += description;
  if (!context.expected.empty()) {
    out += (description.empty() ? "" : ": ");
    out += "expected " + context.expected;
    if (!context.got.empty())
      out += ", got " + context.got;
  } else if (!context.got.empty()) {
    out += " (got " + context.got + ")";
  }
  return out;
}

Error::Error(std::string what) : std::runtime_error(what), description_(std::move(what)) {}

Error::Error(ErrorContext context, std::string what)
    : std::runtime_error(format_error(context, what)),
      context_(std::move(context)),
      description_(std::move(what)) {}

void throw_system_error(int errno_value, const std::string& what) {
  throw Error(what + ": " + std::strerror(errno_value));
}

}  // namespace rv
