// The camera's settings through libgphoto2's configuration tree: the serial number, the
// image format (RAW only) and the exposure program. Widget names and choice labels differ
// between makes; the tables below list the ones libgphoto2's PTP camlib uses for Nikon and
// Canon bodies (gphoto2 --list-config shows a body's own).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <string_view>

#include "gphoto2_camera_impl.hpp"
#include "rv/core/error.hpp"
#include "rv/core/parse.hpp"

namespace rv::firmware {

namespace gphoto2 {
namespace {

constexpr std::array<const char*, 3> kImageFormatWidgets{"imagequality", "imageformat",
                                                         "imageformatsd"};
constexpr std::array<const char*, 2> kExposureWidgets{"expprogram", "autoexposuremode"};

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// Choice labels meaning each program ("M" on a Nikon, "Manual" on a Canon EOS).
std::vector<std::string_view> exposure_labels(ExposureMode mode) {
  switch (mode) {
    case ExposureMode::manual:
      return {"m", "manual"};
    case ExposureMode::aperture_priority:
      return {"a", "av", "aperture priority"};
    case ExposureMode::shutter_priority:
      return {"s", "tv", "shutter priority"};
    case ExposureMode::program:
      return {"p", "program"};
    case ExposureMode::unchanged:
      break;
  }
  return {};
}

// RAW only: the label names raw or NEF and no JPEG ("NEF (Raw)", "RAW"; not "NEF+Fine").
bool is_raw_only(std::string_view label) {
  const std::string text = lower(label);
  const bool raw = text.find("raw") != std::string::npos || text.find("nef") != std::string::npos;
  return raw && text.find('+') == std::string::npos && text.find("jpeg") == std::string::npos &&
         text.find("fine") == std::string::npos;
}

template <std::size_t N>
CameraWidget* find_widget(CameraWidget* root, const std::array<const char*, N>& names) {
  for (const char* name : names) {
    CameraWidget* child = nullptr;
    if (gp_widget_get_child_by_name(root, name, &child) >= GP_OK)
      return child;
  }
  return nullptr;
}

template <std::size_t N>
std::string joined(const std::array<const char*, N>& names) {
  std::string text;
  for (const char* name : names)
    text += (text.empty() ? "" : ", ") + std::string(name);
  return text;
}

// Sets the first choice of `widget` that `accept` takes; returns the label set, or "".
template <typename Accept>
std::string set_choice(CameraWidget* widget, Accept accept) {
  for (int i = 0, n = gp_widget_count_choices(widget); i < n; ++i) {
    const char* choice = nullptr;
    if (gp_widget_get_choice(widget, i, &choice) < GP_OK || choice == nullptr)
      continue;
    if (accept(std::string_view(choice))) {
      if (gp_widget_set_value(widget, choice) < GP_OK)
        return "";
      return choice;
    }
  }
  return "";
}

std::string choices_of(CameraWidget* widget) {
  std::string text;
  for (int i = 0, n = gp_widget_count_choices(widget); i < n; ++i) {
    const char* choice = nullptr;
    if (gp_widget_get_choice(widget, i, &choice) >= GP_OK && choice != nullptr) {
      text += (text.empty() ? "'" : ", '") + std::string(choice) + "'";
    }
  }
  return text.empty() ? "none" : text;
}

std::string read_serial_quietly(GphotoCamera::Impl& impl) {
  CameraWidget* root = nullptr;
  if (gp_camera_get_config(impl.camera, &root, impl.context.get()) >= GP_OK) {
    WidgetPtr owned(root);
    CameraWidget* widget = nullptr;
    const char* value = nullptr;
    if (gp_widget_get_child_by_name(root, "serialnumber", &widget) >= GP_OK &&
        gp_widget_get_value(widget, &value) >= GP_OK && value != nullptr && !trim(value).empty()) {
      return std::string(trim(value));
    }
  }
  CameraText summary{};
  if (gp_camera_get_summary(impl.camera, &summary, impl.context.get()) >= GP_OK) {
    const std::string_view text(summary.text);
    constexpr std::string_view kKey = "Serial Number:";
    if (const std::size_t at = text.find(kKey); at != std::string_view::npos) {
      const std::string_view rest = text.substr(at + kKey.size());
      const std::string_view value = trim(rest.substr(0, rest.find('\n')));
      if (!value.empty())
        return std::string(value);
    }
  }
  return "";
}

}  // namespace

std::string read_serial(GphotoCamera::Impl& impl) {
  impl.context.set_quiet(true);
  std::string serial = read_serial_quietly(impl);
  impl.context.set_quiet(false);
  impl.context.take_last_error();  // a camera without a serial is not an error
  if (serial.empty())
    spdlog::debug("{}: reports no serial number", impl.context.label());
  return serial;
}

void apply_settings(GphotoCamera::Impl& impl, const CameraSettings& settings) {
  if (settings.image_format == ImageFormat::unchanged &&
      settings.exposure_mode == ExposureMode::unchanged) {
    return;
  }
  Context& context = impl.context;
  CameraWidget* root = nullptr;
  context.set_quiet(true);
  const int got = gp_camera_get_config(impl.camera, &root, context.get());
  context.set_quiet(false);
  if (got == GP_ERROR_NOT_SUPPORTED) {
    const std::string detail = context.take_last_error();
    throw Error(context.label() + ": cannot set image format '" +
                std::string(to_string(settings.image_format)) + "' and exposure mode '" +
                std::string(to_string(settings.exposure_mode)) +
                "': the camlib has no settings at all (" + detail +
                "); set them on the body and configure 'unchanged'");
  }
  context.check(got, "read the camera's settings");
  WidgetPtr owned(root);

  if (settings.image_format == ImageFormat::raw) {
    CameraWidget* widget = find_widget(root, kImageFormatWidgets);
    if (widget == nullptr) {
      throw Error(context.label() + ": cannot select RAW: no image format setting (looked for " +
                  joined(kImageFormatWidgets) + "); set RAW on the body");
    }
    const std::string label = set_choice(widget, is_raw_only);
    if (label.empty()) {
      throw Error(context.label() + ": cannot select RAW: no RAW-only image format among " +
                  choices_of(widget));
    }
    spdlog::info("{}: image format '{}'", context.label(), label);
  }
  if (settings.exposure_mode != ExposureMode::unchanged) {
    const std::string mode(to_string(settings.exposure_mode));
    CameraWidget* widget = find_widget(root, kExposureWidgets);
    if (widget == nullptr) {
      throw Error(context.label() + ": cannot select exposure mode '" + mode +
                  "': no exposure program setting (looked for " + joined(kExposureWidgets) +
                  "); set it on the body");
    }
    const std::vector<std::string_view> wanted = exposure_labels(settings.exposure_mode);
    const std::string label = set_choice(widget, [&](std::string_view choice) {
      return std::find(wanted.begin(), wanted.end(), lower(choice)) != wanted.end();
    });
    if (label.empty()) {
      throw Error(context.label() + ": cannot select exposure mode '" + mode + "': not among " +
                  choices_of(widget) + " (the mode dial may be mechanical: set it on the body)");
    }
    spdlog::info("{}: exposure program '{}'", context.label(), label);
  }
  context.check(gp_camera_set_config(impl.camera, root, context.get()),
                "apply the camera's settings");
}

}  // namespace gphoto2
}  // namespace rv::firmware
