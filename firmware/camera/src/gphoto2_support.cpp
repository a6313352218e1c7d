#include "gphoto2_support.hpp"

#include <spdlog/spdlog.h>
#include <strings.h>

#include "rv/core/error.hpp"

namespace rv::firmware::gphoto2 {

Context::Context(std::string label) : context_(gp_context_new()), label_(std::move(label)) {
  if (context_ == nullptr)
    throw Error(label_ + ": cannot create a libgphoto2 context");
  gp_context_set_error_func(context_, &Context::on_error, this);
  gp_context_set_status_func(context_, &Context::on_status, this);
  gp_context_set_message_func(context_, &Context::on_message, this);
}

Context::~Context() {
  gp_context_unref(context_);
}

void Context::on_error(GPContext*, const char* text, void* data) {
  auto* self = static_cast<Context*>(data);
  const std::string message = text != nullptr ? text : "";
  if (self->quiet_) {
    spdlog::debug("gphoto2 ({}): {}", self->label_, message);
  } else {
    spdlog::warn("gphoto2 ({}): {}", self->label_, message);
  }
  self->last_error_ = message;
}

void Context::on_status(GPContext*, const char* text, void* data) {
  spdlog::debug("gphoto2 ({}): {}", static_cast<Context*>(data)->label_, text ? text : "");
}

void Context::on_message(GPContext*, const char* text, void* data) {
  spdlog::info("gphoto2 ({}): {}", static_cast<Context*>(data)->label_, text ? text : "");
}

std::string Context::take_last_error() {
  std::string text = std::move(last_error_);
  last_error_.clear();
  return text;
}

int Context::check(int result, std::string_view action) {
  if (result < GP_OK)
    fail(result, action);
  return result;
}

void Context::fail(int result, std::string_view action) {
  std::string message = label_ + ": cannot " + std::string(action) + ": " +
                        gp_result_as_string(result) + " (gphoto2 error " + std::to_string(result) +
                        ")";
  const std::string detail = take_last_error();
  if (!detail.empty())
    message += ": " + detail;
  throw Error(message);
}

ListPtr new_list(Context& context) {
  CameraList* list = nullptr;
  context.check(gp_list_new(&list), "allocate a list");
  return ListPtr(list);
}

bool model_matches(std::string_view gphoto2_model, std::string_view wanted) {
  const auto equal = [](std::string_view a, std::string_view b) {
    return a.size() == b.size() && ::strncasecmp(a.data(), b.data(), a.size()) == 0;
  };
  if (equal(gphoto2_model, wanted))
    return true;
  const std::size_t open = gphoto2_model.rfind(" (");
  return open != std::string_view::npos && gphoto2_model.back() == ')' &&
         equal(gphoto2_model.substr(0, open), wanted);
}

std::string camera_label(std::string_view id, std::string_view model, std::string_view port) {
  return "camera '" + std::string(id) + "' (" + std::string(model) + " on " + std::string(port) +
         ")";
}

}  // namespace rv::firmware::gphoto2
