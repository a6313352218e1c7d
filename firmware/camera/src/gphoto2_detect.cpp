// Finding the rig file's camera: autodetection, and choosing among bodies of one model by
// serial number (a USB port number changes when a cable is re-plugged; a serial does not).
#include <spdlog/spdlog.h>

#include "gphoto2_support.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/gphoto2_camera.hpp"

namespace rv::firmware {

std::vector<DetectedCamera> detect_gphoto2_cameras() {
  gphoto2::Context context("camera autodetection");
  gphoto2::ListPtr list = gphoto2::new_list(context);
  context.check(gp_camera_autodetect(list.get(), context.get()), "autodetect cameras");
  std::vector<DetectedCamera> cameras;
  for (int i = 0, n = gp_list_count(list.get()); i < n; ++i) {
    const char* model = nullptr;
    const char* port = nullptr;
    context.check(gp_list_get_name(list.get(), i, &model), "read the autodetected cameras");
    context.check(gp_list_get_value(list.get(), i, &port), "read the autodetected cameras");
    cameras.push_back({.model = model, .port = port});
  }
  return cameras;
}

std::unique_ptr<GphotoCamera> GphotoCamera::open(const CameraConfig& config,
                                                 GphotoOptions options) {
  const std::string label = "camera '" + config.id + "' (" + config.model + ")";
  const auto serial_matches = [&](const GphotoCamera& camera) {
    return !config.serial || camera.identity().serial == *config.serial;
  };
  if (config.port) {
    auto camera = open(config.id, config.model, *config.port, options);
    if (!serial_matches(*camera)) {
      const std::string& serial = camera->identity().serial;
      throw Error(label + ": the body on port '" + *config.port + "' " +
                  (serial.empty() ? "reports no serial number" : "has serial '" + serial + "'") +
                  ", the rig file expects '" + *config.serial + "'");
    }
    return camera;
  }
  std::vector<std::string> seen;
  for (const DetectedCamera& detected : detect_gphoto2_cameras()) {
    if (!gphoto2::model_matches(detected.model, config.model))
      continue;
    auto camera = open(config.id, detected.model, detected.port, options);
    if (serial_matches(*camera))
      return camera;
    seen.push_back("'" + camera->identity().serial + "' on " + detected.port);
  }
  std::string message = label + ": not connected: ";
  if (seen.empty()) {
    message += "no body of that model was detected";
  } else {
    message += "no detected body has serial '" + config.serial.value_or("") + "' (found ";
    for (std::size_t i = 0; i < seen.size(); ++i)
      message += (i ? ", " : "") + seen[i];
    message += ")";
  }
  throw Error(message);
}

}  // namespace rv::firmware
