#include "tiff_messages.hpp"

#include <cstdio>
#include <new>

#include "rv/core/error.hpp"

namespace rv::raw::detail {
namespace {

std::string format_message(const char* module, const char* format, va_list args) {
  char buffer[1024];
  va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(buffer, sizeof buffer, format, copy);
  va_end(copy);
  std::string text = n < 0 ? std::string("(unformattable libtiff message)") : std::string(buffer);
  if (module != nullptr && *module != '\0')
    text = std::string(module) + ": " + text;
  return text;
}

}  // namespace

TiffMessages::TiffMessages(std::filesystem::path file) : file_(std::move(file)) {
  options_ = TIFFOpenOptionsAlloc();
  if (options_ == nullptr)
    throw std::bad_alloc();
  TIFFOpenOptionsSetErrorHandlerExtR(options_, &TiffMessages::on_error, this);
  TIFFOpenOptionsSetWarningHandlerExtR(options_, &TiffMessages::on_warning, this);
}

TiffMessages::~TiffMessages() {
  TIFFOpenOptionsFree(options_);
}

int TiffMessages::on_error(TIFF* /*tif*/, void* user_data, const char* module, const char* format,
                           va_list args) {
  auto* self = static_cast<TiffMessages*>(user_data);
  try {
    self->errors_.push_back(format_message(module, format, args));
  } catch (...) {  // a C callback must not throw; the failed call still reports failure
  }
  return 1;  // handled: libtiff's global handler (stderr) is not called
}

int TiffMessages::on_warning(TIFF* /*tif*/, void* user_data, const char* module, const char* format,
                             va_list args) {
  auto* self = static_cast<TiffMessages*>(user_data);
  try {
    self->warnings_.push_back(format_message(module, format, args));
  } catch (...) {
  }
  return 1;
}

void TiffMessages::fail(const std::string& what) const {
  std::string text = what;
  std::string said;
  for (const auto& message : errors_)
    said += (said.empty() ? "" : "; ") + message;
  for (const auto& message : warnings_)
    said += (said.empty() ? "warning: " : "; warning: ") + message;
  if (!said.empty())
    text += ": libtiff: " + said;
  throw Error({.file = file_.string()}, text);
}

void TiffMessages::check(const std::string& what) const {
  if (!errors_.empty() || !warnings_.empty())
    fail(what);
}

}  // namespace rv::raw::detail
