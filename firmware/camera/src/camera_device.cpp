#include "rv/firmware/camera_device.hpp"

namespace rv::firmware {

std::string_view to_string(ImageFormat format) noexcept {
  switch (format) {
    case ImageFormat::raw:
      return "raw";
    case ImageFormat::unchanged:
      return "unchanged";
  }
  return "?";
}

std::string_view to_string(ExposureMode mode) noexcept {
  switch (mode) {
    case ExposureMode::unchanged:
      return "unchanged";
    case ExposureMode::manual:
      return "manual";
    case ExposureMode::aperture_priority:
      return "aperture-priority";
    case ExposureMode::shutter_priority:
      return "shutter-priority";
    case ExposureMode::program:
      return "program";
  }
  return "?";
}

}  // namespace rv::firmware
